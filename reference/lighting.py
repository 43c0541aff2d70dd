"""The lighting equation in float64 NumPy, term by term, as web/shaders/lighting.glsl has it.

Every function is vectorized over k surface points: vectors are (k, 3) float64 in world space,
scalars per point (k,) float64.

    colour = k_e + I_ga * k_a
           + sum_i att_i * spot_i * (I_a,i * k_a + I_d,i * k_d * max(N.L, 0) + I_s,i * k_s * spec^n)
    clamped to [0, 1]
"""
import numpy as np

from .contract import TERMS


def dot(a, b):
    """Row-wise dot product: (k, 3), (k, 3) -> (k,)."""
    return np.einsum("ij,ij->i", a, b)


def normalize(v):
    """(k, 3) -> (k, 3) unit rows; zero rows stay zero."""
    n = np.sqrt(dot(v, v))
    return v / np.where(n > 0, n, 1.0)[:, None]


def pow_safe(x, n):
    """x^n with 0^0 = 1 and 0 for x <= 0 (n > 0): (k,) -> (k,)."""
    x = np.asarray(x, dtype=np.float64)
    if n == 0:
        return np.ones_like(x)
    return np.where(x > 0, np.power(np.maximum(x, 0.0), n), 0.0)


def attenuation(d, c):
    """min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1. d (k,), c (c1, c2, c3)."""
    denominator = c[0] + c[1] * d + c[2] * d * d
    return np.where(denominator <= 1.0, 1.0, 1.0 / np.maximum(denominator, 1.0))


def spot_cosine(L, direction):
    """s = dot(-L, normalize(direction)): the cosine of the angle from the spot axis, (k,)."""
    D = np.asarray(direction, dtype=np.float64)
    D = D / np.sqrt(D @ D)
    return -(L @ D)


def spot(L, direction, cos_cutoff, exponent):
    """Spot factor, (k,): 1 with no cone (cos_cutoff -1, cutoff 180), 0 outside the cone,
    s^exponent inside."""
    if cos_cutoff <= -1.0:
        return np.ones(len(L))
    s = spot_cosine(L, direction)
    return np.where(s < cos_cutoff, 0.0, pow_safe(s, exponent))


def diffuse(NdotL):
    """Lambert's cosine law: max(N.L, 0), (k,)."""
    return np.maximum(NdotL, 0.0)


def specular(N, L, V, NdotL, shininess, model):
    """Blinn-Phong max(N.H, 0)^n or Phong max(R.V, 0)^n; 0 where N.L <= 0, (k,)."""
    if model == "phong":
        R = 2.0 * NdotL[:, None] * N - L          # L mirrored about N
        factor = pow_safe(np.maximum(dot(R, V), 0.0), shininess)
    else:
        LplusV = L + V
        length = np.sqrt(dot(LplusV, LplusV))
        H = LplusV / np.where(length > 0, length, 1.0)[:, None]
        factor = np.where(length > 0, pow_safe(np.maximum(dot(N, H), 0.0), shininess), 0.0)
    return np.where(NdotL > 0, factor, 0.0)


def ambient(k_ambient, I_ambient):
    """The ambient term's colour, I_a * k_a: (3,)."""
    return np.asarray(I_ambient, np.float64) * np.asarray(k_ambient, np.float64)


def light_vector(light, P, N):
    """L (k, 3) unit, towards the light, and the distance d (k,) (inf for a directional light).
    A point light exactly at P is taken as lighting along N (the shader does the same)."""
    if light["type"] == "directional":
        D = np.asarray(light["direction"], np.float64)
        L = np.broadcast_to(-D / np.sqrt(D @ D), P.shape).copy()
        return L, np.full(len(P), np.inf)
    to_light = np.asarray(light["position"], np.float64) - P
    d = np.sqrt(dot(to_light, to_light))
    L = np.where((d > 0)[:, None], to_light / np.where(d > 0, d, 1.0)[:, None], N)
    return L, d


def cos_cutoff(light):
    """cos(cutoff) as the shader receives it; exactly -1 for 180 (no cone)."""
    if light["type"] != "spot" or light["cutoff"] == 180:
        return -1.0
    return float(np.cos(np.radians(light["cutoff"])))


def shade(scene, P, N, V, terms_out=None):
    """The clamped colour (k, 3) at world points P with unit normals N seen along unit V.

    With terms_out (a dict), also fills it per point with the unclamped parts:
    "emission", "ambient", "diffuse", "specular" (k, 3) each, and per light "NdotL", "spot_s"
    and "halfway" (|L + V|, Blinn-Phong) for the discontinuity marks (lists of (k,) arrays)."""
    mat, terms = scene["material"], scene["terms"]
    on = {t: 1.0 if terms[t] else 0.0 for t in TERMS}
    k_a, k_d = np.asarray(mat["ambient"]), np.asarray(mat["diffuse"])
    k_s, k_e = np.asarray(mat["specular"]), np.asarray(mat["emission"])
    k = len(P)
    parts = {"emission": np.broadcast_to(on["emission"] * k_e, (k, 3)).copy(),
             "ambient": np.broadcast_to(on["ambient"] * ambient(k_a, scene["global_ambient"]), (k, 3)).copy(),
             "diffuse": np.zeros((k, 3)), "specular": np.zeros((k, 3))}
    NdotLs, spot_ss, halfway = [], [], []
    # Only the terms in use are computed (as the specialized shader compiles only those).
    use_diffuse = on["diffuse"] and k_d.any()
    use_specular = on["specular"] and k_s.any()
    use_ambient = on["ambient"] and k_a.any()
    for light in scene["lights"]:
        L, d = light_vector(light, P, N)
        att = np.ones(k) if light["type"] == "directional" else attenuation(d, light["attenuation"])
        spot_f = np.ones(k)
        if light["type"] == "spot":
            spot_f = spot(L, light["direction"], cos_cutoff(light), light["exponent"])
            spot_ss.append(spot_cosine(L, light["direction"]) if cos_cutoff(light) > -1 else None)
        else:
            spot_ss.append(None)
        NdotL = dot(N, L)
        NdotLs.append(NdotL)
        w = (att * spot_f)[:, None]
        if use_ambient and any(light["ambient"]):
            parts["ambient"] += w * ambient(k_a, light["ambient"])
        if use_diffuse and any(light["diffuse"]):
            parts["diffuse"] += w * np.asarray(light["diffuse"]) * k_d * diffuse(NdotL)[:, None]
        if use_specular and any(light["specular"]):
            spec = specular(N, L, V, NdotL, mat["shininess"], scene["specular_model"])
            parts["specular"] += w * np.asarray(light["specular"]) * k_s * spec[:, None]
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
