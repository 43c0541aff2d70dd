"""Model, view and projection matrices (float64, column vectors, OpenGL conventions) and the
uniforms the page sets from a scene (web/js/uniforms.js computes the same ones)."""
import numpy as np

from .contract import LIGHT_TYPES, MAX_LIGHTS, SPECULAR_MODELS, TERMS, glsl_name
from .lighting import cos_cutoff, normalize


def rotation(axis, degrees):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(4)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


def model_matrix(transform):
    """object -> world: translate * Rz * Ry * Rx * scale (rotation about x first)."""
    t = np.eye(4)
    t[:3, 3] = transform["translate"]
    rx, ry, rz = (rotation(a, transform["rotate"][a]) for a in range(3))
    return t @ rz @ ry @ rx @ np.diag(list(transform["scale"]) + [1.0])


def normal_matrix(model):
    """The inverse transpose of the model matrix's 3x3: normals object -> world."""
    return np.linalg.inv(model[:3, :3]).T


def view_matrix(camera):
    """world -> eye space (the camera looks down -z)."""
    eye, target, up = (np.asarray(camera[k], np.float64) for k in ("eye", "target", "up"))
    f = target - eye
    f /= np.sqrt(f @ f)
    s = np.cross(f, up)
    s /= np.sqrt(s @ s)
    u = np.cross(s, f)
    v = np.eye(4)
    v[0, :3], v[1, :3], v[2, :3] = s, u, -f
    v[:3, 3] = -v[:3, :3] @ eye
    return v


def projection_matrix(camera, width, height):
    """eye -> clip space: the OpenGL perspective frustum."""
    f = 1.0 / np.tan(np.radians(camera["fov_y"]) / 2.0)
    n, far = camera["near"], camera["far"]
    p = np.zeros((4, 4))
    p[0, 0] = f * height / width
    p[1, 1] = f
    p[2, 2] = (far + n) / (n - far)
    p[2, 3] = 2.0 * far * n / (n - far)
    p[3, 2] = -1.0
    return p


def camera_rays(camera, width, height):
    """Rays through the pixel centres: origin (3,), unit directions (height, width, 3), world
    space; row 0 is the top of the image."""
    eye = np.asarray(camera["eye"], np.float64)
    inv_view = np.linalg.inv(view_matrix(camera))
    tan_half = np.tan(np.radians(camera["fov_y"]) / 2.0)
    x_ndc = (2.0 * (np.arange(width) + 0.5) / width - 1.0) * tan_half * width / height
    y_ndc = (1.0 - 2.0 * (np.arange(height) + 0.5) / height) * tan_half
    d_eye = np.stack(np.broadcast_arrays(x_ndc[None, :], y_ndc[:, None], -1.0), -1)  # eye space
    d = d_eye @ inv_view[:3, :3].T
    return eye, d / np.sqrt((d * d).sum(-1))[..., None]


def uniforms(scene):
    """Every uniform the page sets, by name: numbers, lists, or (n, k) lists for arrays.
    This is the contract that web/js/uniforms.js fulfils too (tests compare the two)."""
    w, h = scene["image"]["width"], scene["image"]["height"]
    model = model_matrix(scene["transform"])
    view_projection = projection_matrix(scene["camera"], w, h) @ view_matrix(scene["camera"])
    lights = scene["lights"]
    mat, terms = scene["material"], scene["terms"]

    def per_light(fn, pad):
        return [fn(l) for l in lights] + [pad] * (MAX_LIGHTS - len(lights))

    # A term's switch times a light's intensity times the material's coefficient, per channel:
    # the same for every pixel, so multiplied here once rather than in the shader for each.
    def product(term, intensity, k):
        return (float(terms[term]) * np.asarray(intensity, float) * np.asarray(k, float)).tolist()

    return {
        "u_model": model.T.ravel().tolist(),                   # column-major, as GL takes it
        "u_normalMatrix": normal_matrix(model).T.ravel().tolist(),
        "u_viewProjection": view_projection.T.ravel().tolist(),
        "u_eyeWorldPosition": list(scene["camera"]["eye"]),
        "u_shininess": mat["shininess"],
        "u_emission": (float(terms["emission"]) * np.asarray(mat["emission"], float)).tolist(),
        "u_globalAmbientProduct": product("ambient", scene["global_ambient"], mat["ambient"]),
        "u_specularModel": SPECULAR_MODELS[scene["specular_model"]],
        "u_lightCount": len(lights),
        "u_lightType": per_light(lambda l: LIGHT_TYPES[l["type"]], 0),
        "u_lightWorldPosition": per_light(lambda l: list(l["position"]), [0.0, 0.0, 0.0]),
        "u_lightWorldDirection": per_light(lambda l: normalize(np.asarray([l["direction"]], float))[0].tolist(), [0.0, 0.0, -1.0]),
        "u_ambientProduct": per_light(lambda l: product("ambient", l["ambient"], mat["ambient"]), [0.0, 0.0, 0.0]),
        "u_diffuseProduct": per_light(lambda l: product("diffuse", l["diffuse"], mat["diffuse"]), [0.0, 0.0, 0.0]),
        "u_specularProduct": per_light(lambda l: product("specular", l["specular"], mat["specular"]), [0.0, 0.0, 0.0]),
        "u_attenuation": per_light(lambda l: list(l["attenuation"]), [1.0, 0.0, 0.0]),
        "u_spotCosCutoff": per_light(cos_cutoff, -1.0),
        "u_spotExponent": per_light(lambda l: l["exponent"], 0.0),
    }


def shader_defines(scene, specialized=False):
    """The #defines the shaders are compiled with for this scene (web/js/gl/uniforms.js agrees).
    Specialized: only the terms in use, the specular model fixed, and ADD_EACH_LIGHT, which
    expands to `colour += lightColour(i, LIGHT_<TYPE>, P, N, V);` once per light, its index and
    type as constants (the loop unrolled, no branch on the type, no uniform array indexed by a
    variable)."""
    defines = [] if scene["shading"] == "fragment" else [glsl_name("SHADING", scene["shading"])]
    if not specialized:
        return defines
    defines.append("SPECIALIZED")
    defines += [glsl_name("TERM", t) for t in TERMS if scene["terms"][t]]
    defines.append(f"SPECULAR_MODEL {glsl_name('SPECULAR', scene['specular_model'])}")
    calls = "".join(f" colour += lightColour({i}, {glsl_name('LIGHT', l['type'])}, P, N, V);"
                    for i, l in enumerate(scene["lights"]))
    defines.append(f"ADD_EACH_LIGHT(colour, P, N, V){calls}")
    return defines
