"""The lighting equation in float64 NumPy, term by term, as web/shaders/lighting.glsl has it.

Every function is vectorized over k surface points: vectors are (k, 3) float64 in world space,
scalars per point (k,) float64. The functions that make arrays from the scene's numbers take a
`dtype` (default float64): with np.float16 the same routine is evaluated as a mediump GPU would,
every operation rounded to half precision (numpy rounds each result; reference/tools/stability.py
measures where that breaks). The float64 results do not depend on this.

    colour = k_e + I_ga * k_a
           + sum_i att_i * spot_i * (I_a,i * k_a + I_d,i * k_d * max(N.L, 0) + I_s,i * k_s * max(R.V, 0)^n)
    clamped to [0, 1]          (Blinn-Phong: max(N.H, 0)^n in place of max(R.V, 0)^n)

One name per quantity, as in the shader: I_a, I_d, I_s are what a light emits (the scene's
intensities); L, att and spot what arrives at P (the shader's incidentLight); the parts
"ambient", "diffuse", "specular" of shade() what P reflects, att * spot * I * k (reflectedLight);
diffuse() and specular() the factors max(N.L, 0) and max(R.V, 0)^n, already raised to n.
"""
import numpy as np

from .contract import TERMS

F64 = np.float64


def dot(a, b):
    """Row-wise dot product: (k, 3) with (k, 3) or with one (3,) vector -> (k,); (3,), (3,) -> ().
    In float64 one einsum or matmul; in a narrower dtype a0 b0 + a1 b1 + a2 b2, each product and
    sum rounded to it (einsum and matmul would carry float16 in single precision)."""
    if np.result_type(a, b) == F64:
        return a @ b if np.ndim(b) == 1 else np.einsum("ij,ij->i", a, b)
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def normalize(v):
    """(k, 3) -> (k, 3) unit rows, in v's dtype; zero rows stay zero."""
    n = np.sqrt(dot(v, v))
    return v / np.where(n > 0, n, 1.0)[:, None]


def pow_safe(x, n, dtype=F64):
    """x^n with 0^0 = 1 and 0 for x <= 0 (n > 0): (k,) -> (k,)."""
    x = np.asarray(x, dtype=dtype)
    if n == 0:
        return np.ones_like(x)
    return np.where(x > 0, np.power(np.maximum(x, 0.0), n), 0.0)


def attenuation(d, c, dtype=F64):
    """min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1. d (k,), c (c1, c2, c3)."""
    c = np.asarray(c, dtype=dtype)
    denominator = c[0] + c[1] * d + c[2] * d * d
    return np.where(denominator <= 1.0, 1.0, 1.0 / np.maximum(denominator, 1.0))


def spot_cosine(L, direction, dtype=F64):
    """s = dot(-L, normalize(direction)): the cosine of the angle from the spot axis, (k,)."""
    D = np.asarray(direction, dtype=dtype)
    D = D / np.sqrt(dot(D, D))
    return -dot(L, D)


def spot(L, direction, cos_cutoff, exponent, dtype=F64):
    """Spot factor, (k,): 1 with no cone (cos_cutoff -1, cutoff 180), 0 outside the cone,
    s^exponent inside."""
    if cos_cutoff <= -1.0:
        return np.ones(len(L), dtype)
    s = spot_cosine(L, direction, dtype)
    return np.where(s < cos_cutoff, 0.0, pow_safe(s, exponent, dtype))


def diffuse(NdotL):
    """Lambert's cosine law: max(N.L, 0), (k,)."""
    return np.maximum(NdotL, 0.0)


def specular(N, L, V, NdotL, shininess, model, dtype=F64):
    """Blinn-Phong max(N.H, 0)^n or Phong max(R.V, 0)^n; 0 where N.L <= 0, (k,)."""
    if model == "phong":
        R = 2.0 * NdotL[:, None] * N - L          # L mirrored about N
        factor = pow_safe(np.maximum(dot(R, V), 0.0), shininess, dtype)
    else:
        LplusV = L + V
        length = np.sqrt(dot(LplusV, LplusV))
        H = LplusV / np.where(length > 0, length, 1.0)[:, None]
        factor = np.where(length > 0, pow_safe(np.maximum(dot(N, H), 0.0), shininess, dtype), 0.0)
    return np.where(NdotL > 0, factor, 0.0)


def ambient(k_a, I_a, dtype=F64):
    """The ambient term's colour, I_a * k_a (a light's or the global ambient intensity): (3,)."""
    return np.asarray(I_a, dtype) * np.asarray(k_a, dtype)


def light_vector(light, P, N, dtype=F64):
    """L (k, 3) unit, towards the light, and the distance d (k,) (inf for a directional light).
    A point light exactly at P is taken as lighting along N (the shader does the same)."""
    if light["type"] == "directional":
        D = np.asarray(light["direction"], dtype)
        L = np.broadcast_to(-D / np.sqrt(dot(D, D)), P.shape).copy()
        return L, np.full(len(P), np.inf, dtype)
    to_light = np.asarray(light["position"], dtype) - P
    d = np.sqrt(dot(to_light, to_light))
    L = np.where((d > 0)[:, None], to_light / np.where(d > 0, d, 1.0)[:, None], N)
    return L, d


def cos_cutoff(light):
    """cos(cutoff) as the shader receives it; exactly -1 for 180 (no cone)."""
    if light["type"] != "spot" or light["cutoff"] == 180:
        return -1.0
    return float(np.cos(np.radians(light["cutoff"])))


def shade(scene, P, N, V, terms_out=None, dtype=F64):
    """The clamped colour (k, 3) at world points P with unit normals N seen along unit V, in
    dtype (P, N and V are taken in it; the scene's numbers are rounded to it).

    With terms_out (a dict), also fills it per point with the unclamped parts, what P emits and
    reflects summed over the lights: "emission", "ambient", "diffuse", "specular" (k, 3) each,
    and per light "NdotL", "spot_s" and "halfway" (|L + V|, Blinn-Phong) for the discontinuity
    marks (lists of (k,) arrays)."""
    mat, terms = scene["material"], scene["terms"]
    P, N, V = (np.asarray(a, dtype) for a in (P, N, V))
    on = {t: 1.0 if terms[t] else 0.0 for t in TERMS}
    k_a, k_d = np.asarray(mat["ambient"], dtype), np.asarray(mat["diffuse"], dtype)
    k_s, k_e = np.asarray(mat["specular"], dtype), np.asarray(mat["emission"], dtype)
    k = len(P)
    parts = {"emission": np.broadcast_to(on["emission"] * k_e, (k, 3)).copy(),
             "ambient": np.broadcast_to(on["ambient"] * ambient(k_a, scene["global_ambient"], dtype), (k, 3)).copy(),
             "diffuse": np.zeros((k, 3), dtype), "specular": np.zeros((k, 3), dtype)}
    NdotLs, spot_ss, halfway = [], [], []
    # Only the terms in use are computed (as the specialized shader compiles only those).
    use_diffuse = on["diffuse"] and k_d.any()
    use_specular = on["specular"] and k_s.any()
    use_ambient = on["ambient"] and k_a.any()
    for light in scene["lights"]:
        L, d = light_vector(light, P, N, dtype)
        att = np.ones(k, dtype) if light["type"] == "directional" else attenuation(d, light["attenuation"], dtype)
        spot_f = np.ones(k, dtype)
        if light["type"] == "spot":
            spot_f = spot(L, light["direction"], cos_cutoff(light), light["exponent"], dtype)
            spot_ss.append(spot_cosine(L, light["direction"], dtype) if cos_cutoff(light) > -1 else None)
        else:
            spot_ss.append(None)
        NdotL = dot(N, L)
        NdotLs.append(NdotL)
        w = (att * spot_f)[:, None]
        if use_ambient and any(light["ambient"]):
            parts["ambient"] += w * ambient(k_a, light["ambient"], dtype)
        if use_diffuse and any(light["diffuse"]):
            parts["diffuse"] += w * np.asarray(light["diffuse"], dtype) * k_d * diffuse(NdotL)[:, None]
        if use_specular and any(light["specular"]):
            spec = specular(N, L, V, NdotL, mat["shininess"], scene["specular_model"], dtype)   # raised to n
            parts["specular"] += w * np.asarray(light["specular"], dtype) * k_s * spec[:, None]
        LV = L + V
        halfway.append(np.sqrt(dot(LV, LV)) if use_specular and any(light["specular"])
                       and scene["specular_model"] == "blinn-phong" else None)
    if terms_out is not None:
        terms_out.update(parts)
        terms_out["NdotL"], terms_out["spot_s"], terms_out["halfway"] = NdotLs, spot_ss, halfway
    total = parts["emission"] + parts["ambient"] + parts["diffuse"] + parts["specular"]
    return np.clip(total, 0.0, 1.0)


def to_8bit(colour):
    """[0, 1] float -> uint8 as round(255 c), halves rounded up."""
    return np.floor(np.clip(colour, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
