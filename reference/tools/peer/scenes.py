"""The peer benchmark's points: each a scene file (the page's own format) and an image size.

Blinn-Phong per fragment with a specular highlight; point lights on a ring in front of the mesh,
spot lights at the same places aimed at the origin. No attenuation, so that both renderers do the
same arithmetic per light (three.js's lights with decay 0).
"""
import math

from ...contract import SHAPES

SPHERE_DETAILS = (3, 5, 7)            # 1,280 / 20,480 / 327,680 triangles
TEAPOT_DETAIL = SHAPES["teapot"]["default_detail"]
SIZES = (512, 1024)
LIGHTINGS = ("1 point", "8 point", "8 spot")
MATERIAL = {"ambient": [0.2, 0.2, 0.2], "diffuse": [0.7, 0.5, 0.3], "specular": [0.5, 0.5, 0.5],
            "emission": [0.0, 0.0, 0.0], "shininess": 32}
GLOBAL_AMBIENT = [0.1, 0.1, 0.1]


def ring(k, count, radius=3.0, z=3.0):
    """Position [x, y, z] of light k of `count` on a ring in front of the origin."""
    a = 2.0 * math.pi * (k + 0.5) / count
    return [radius * math.cos(a), radius * math.sin(a), z]


def lights(lighting):
    """The scene's "lights" list for '1 point', '8 point' or '8 spot'."""
    if lighting == "1 point":
        return [{"type": "point", "position": [2.0, 2.0, 4.0], "diffuse": [1, 1, 1], "specular": [1, 1, 1]}]
    count = int(lighting.split()[0])
    kind = lighting.split()[1]
    out = []
    for k in range(count):
        p = ring(k, count)
        n = math.sqrt(sum(c * c for c in p))
        light = {"type": kind, "position": p, "diffuse": [0.25] * 3, "specular": [0.25] * 3}
        if kind == "spot":
            light.update(direction=[-c / n for c in p], cutoff=25, exponent=4)
        out.append(light)
    return out


def scene(shape, detail, lighting, size):
    return {"image": {"width": size, "height": size, "background": [0, 0, 0]},
            "mesh": {"shape": shape, "detail": detail},
            "material": dict(MATERIAL), "global_ambient": list(GLOBAL_AMBIENT),
            "shading": "fragment", "specular_model": "blinn-phong",
            "lights": lights(lighting)}


def points(quick=False):
    """[{shape, detail, lighting, size, scene, three_side}], the order they are measured in. The open
    teapot twice: three.js's default FrontSide culls its back faces, which this page shades (so the
    pictures differ where the inside shows), and "double", three.js drawing both sides with the
    page's normals unflipped: the same picture as this page's."""
    if quick:
        combos, sizes = [("sphere", 3, "1 point")], (96,)
    else:
        combos = [("sphere", d, li) for d in SPHERE_DETAILS for li in LIGHTINGS] + \
                 [("teapot", TEAPOT_DETAIL, li) for li in LIGHTINGS]
        sizes = SIZES
    out = []
    for size in sizes:
        for (s, d, li) in combos:
            for three_side in (("front", "double") if s == "teapot" else ("front",)):
                out.append({"shape": s, "detail": d, "lighting": li, "size": size, "scene": scene(s, d, li, size),
                            "three_side": three_side})
    return out
