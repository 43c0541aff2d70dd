"""The reference's lighting terms against closed forms (after mitsuba's BSDF tests)."""
import math

import numpy as np
import pytest

from reference import lighting
from reference.scene import parse_scene
from reference.tolerance import TOL


def unit(*v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def rows(*vectors):
    return np.array([unit(*v) for v in vectors])


def single_light_scene(**light):
    """One light; only the diffuse term on, so each test isolates what it checks."""
    return parse_scene({"material": {"ambient": [0.2, 0.3, 0.4], "diffuse": [0.5, 0.6, 0.7],
                                     "specular": [0.9, 0.8, 0.7], "shininess": 10},
                        "lights": [dict({"type": "directional", "direction": [0, 0, -1]}, **light)]})


def test_normal_incidence_gives_k_diffuse_times_I_diffuse():
    scene = single_light_scene(diffuse=[0.8, 0.5, 0.25])
    scene["terms"].update(ambient=False, specular=False, emission=False)
    P, N, V = np.zeros((1, 3)), rows([0, 0, 1]), rows([0, 0, 1])
    np.testing.assert_allclose(lighting.shade(scene, P, N, V)[0], [0.5 * 0.8, 0.6 * 0.5, 0.7 * 0.25],
                               atol=TOL.closed_form)


@pytest.mark.parametrize("degrees", [0, 30, 60, 89])
def test_diffuse_follows_the_cosine_law(degrees):
    t = math.radians(degrees)
    N, L = rows([0, 0, 1]), rows([math.sin(t), 0, math.cos(t)])
    assert lighting.diffuse(lighting.dot(N, L))[0] == pytest.approx(math.cos(t), abs=TOL.closed_form)


def test_nothing_lit_when_N_dot_L_is_negative():
    scene = single_light_scene(direction=[0, 0, 1], ambient=[0, 0, 0])   # light from behind
    scene["material"]["shininess"] = 0     # even 0^0 = 1 must not light the unlit side
    P, N, V = np.zeros((1, 3)), rows([0, 0, 1]), rows([0, 0, 1])
    parts = {}
    colour = lighting.shade(scene, P, N, V, parts)
    assert parts["diffuse"][0].tolist() == [0, 0, 0]
    assert parts["specular"][0].tolist() == [0, 0, 0]
    np.testing.assert_array_equal(colour[0], [0, 0, 0])


def test_specular_gate_even_when_R_dot_V_is_positive():
    N = rows([0, 0, 1])
    L = rows([1, 0, -0.2])          # below the horizon: N.L < 0
    V = rows([-1, 0, -0.2])
    assert lighting.specular(N, L, V, lighting.dot(N, L), 5, "phong")[0] == 0
    assert lighting.specular(N, L, V, lighting.dot(N, L), 5, "blinn-phong")[0] == 0


@pytest.mark.parametrize("n", [0, 1, 10, 1000])
def test_blinn_peak_at_H_equal_N(n):
    N, L, V = rows([0, 0, 1]), rows([1, 0, 1]), rows([-1, 0, 1])     # H = N exactly
    assert lighting.specular(N, L, V, lighting.dot(N, L), n, "blinn-phong")[0] == pytest.approx(1.0)


@pytest.mark.parametrize("n", [1, 7.5, 100])
def test_phong_peak_at_R_equal_V(n):
    N, L = rows([0, 0, 1]), rows([0.3, 0.2, 1])
    R = 2 * lighting.dot(N, L)[:, None] * N - L
    assert lighting.specular(N, L, R, lighting.dot(N, L), n, "phong")[0] == pytest.approx(1.0)


@pytest.mark.parametrize("alpha", [5, 20, 40])
def test_phong_and_blinn_in_the_plane_of_incidence(alpha):
    """With N, L, V coplanar and V at angle alpha from the mirror direction R, R.V = cos(alpha)
    and N.H = cos(alpha / 2)."""
    theta = math.radians(30)
    a = math.radians(alpha)
    N = rows([0, 0, 1])
    L = rows([-math.sin(theta), 0, math.cos(theta)])
    V = rows([math.sin(theta + a), 0, math.cos(theta + a)])
    NdotL = lighting.dot(N, L)
    assert lighting.specular(N, L, V, NdotL, 3, "phong")[0] == pytest.approx(math.cos(a) ** 3)
    assert lighting.specular(N, L, V, NdotL, 3, "blinn-phong")[0] == pytest.approx(math.cos(a / 2) ** 3)


def test_zero_to_the_zero_is_one():
    assert lighting.pow_safe(np.array([0.0]), 0)[0] == 1.0
    assert lighting.pow_safe(np.array([-0.5]), 0)[0] == 1.0
    assert lighting.pow_safe(np.array([-0.5]), 2.5)[0] == 0.0      # never pow of a negative base
    N, L, V = rows([0, 0, 1]), rows([1, 0, 1]), rows([1, 0, -0.5])  # R.V < 0 but lit
    assert lighting.specular(N, L, V, lighting.dot(N, L), 0, "phong")[0] == 1.0


def test_halfway_vector_undefined_gives_no_highlight():
    N, L = rows([0, 0, 1]), rows([0.5, 0, 1])
    assert lighting.specular(N, L, -L, lighting.dot(N, L), 10, "blinn-phong")[0] == 0.0


@pytest.mark.parametrize("c, d, expected", [
    ((1, 0, 0), 5.0, 1.0),
    ((1, 0.5, 0.25), 2.0, 1 / 3),
    ((0, 0, 1), 4.0, 1 / 16),
    ((0, 1, 0), 0.5, 1.0),            # 1/0.5 = 2, capped at 1
    ((0.1, 0, 0), 3.0, 1.0),          # the cap min(..., 1)
    ((0, 0, 0), 2.0, 1.0),            # zero denominator
    ((0, 2, 0), 0.0, 1.0),            # light at the point
])
def test_attenuation(c, d, expected):
    assert lighting.attenuation(np.array([d]), c)[0] == pytest.approx(expected, abs=TOL.closed_form)


@pytest.mark.parametrize("angle, cutoff, exponent, expected", [
    (20, 30, 0, 1.0),
    (20, 30, 2, math.cos(math.radians(20)) ** 2),
    (40, 30, 2, 0.0),
    (0, 30, 50, 1.0),
    (100, 180, 5, 1.0),               # cutoff 180: no cone at all, exponent ignored
    (89, 90, 0, 1.0),
])
def test_spot_factor(angle, cutoff, exponent, expected):
    t = math.radians(angle)
    L = -rows([math.sin(t), 0, -math.cos(t)])      # the ray makes `angle` with the axis (0, 0, -1)
    light = {"type": "spot", "cutoff": cutoff}
    got = lighting.spot(L, [0, 0, -1], lighting.cos_cutoff(light), exponent)[0]
    assert got == pytest.approx(expected, abs=TOL.closed_form)


def test_the_whole_equation_at_one_point():
    """k_e + I_ga k_a + att * spot * (I_a k_a + I_d k_d N.L + I_s k_s (N.H)^n), by hand."""
    scene = parse_scene({
        "material": {"ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6], "specular": [0.3, 0.3, 0.3],
                     "emission": [0.05, 0, 0], "shininess": 4},
        "global_ambient": [0.2, 0.2, 0.2],
        "lights": [{"type": "spot", "position": [0, 0, 2], "direction": [0, 0, -1], "cutoff": 45, "exponent": 2,
                    "ambient": [0.5, 0.5, 0.5], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
                    "attenuation": [1, 0.25, 0]}]})
    P = np.array([[0.5, 0.0, 0.0]])
    N = rows([0, 0, 1])
    eye = np.array([0.0, 0.0, 4.0])
    V = lighting.normalize(eye - P)
    to_light = np.array([-0.5, 0, 2.0])
    d = np.linalg.norm(to_light)
    L = to_light / d
    att = 1 / (1 + 0.25 * d)
    s = L[2] ** 2                       # (dot(-L, (0, 0, -1)))^2
    H = unit(*(L + V[0]))
    k_a, k_d, k_s = np.array([0.1, 0.2, 0.3]), np.array([0.4, 0.5, 0.6]), np.array([0.3, 0.3, 0.3])
    expected = [0.05, 0, 0] + 0.2 * k_a + att * s * (0.5 * k_a + k_d * L[2] + k_s * H[2] ** 4)
    np.testing.assert_allclose(lighting.shade(scene, P, N, V)[0], expected, atol=TOL.closed_form)


def test_terms_switched_off_remove_the_global_ambient_too():
    scene = parse_scene({"global_ambient": [1, 1, 1], "terms": {"ambient": False},
                         "lights": [{"diffuse": [0, 0, 0], "specular": [0, 0, 0], "ambient": [1, 1, 1]}]})
    out = lighting.shade(scene, np.zeros((1, 3)), rows([0, 0, 1]), rows([0, 0, 1]))
    np.testing.assert_array_equal(out, [[0, 0, 0]])


def test_clamp_and_8_bit_rounding():
    assert lighting.to_8bit(np.array([0.0, 0.5, 1.0, 1.7, -0.2, 0.5 / 255, 1.49 / 255])).tolist() == \
        [0, 128, 255, 255, 0, 1, 1]


def test_float16_evaluates_the_same_routine_rounded_at_every_step():
    """shade(..., dtype=np.float16) is the float64 equation in half precision (the stability
    suite's mediump case): close to float64 where float16 has the range, and its d^2 overflows
    (65504 is float16's largest) where a GPU's mediump would."""
    scene = parse_scene({"material": {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.6, 0.5, 0.4],
                                      "specular": [0.8, 0.8, 0.8], "shininess": 5},
                         "lights": [{"type": "point", "position": [2, 2, 3], "ambient": [0.1, 0.1, 0.1]}]})
    P = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.6, 0.8]])
    N = P.copy()
    V = lighting.normalize(np.array([0.0, 0.0, 4.0]) - P)
    exact = lighting.shade(scene, P, N, V)
    half = lighting.shade(scene, P.astype(np.float16), N.astype(np.float16), V.astype(np.float16), dtype=np.float16)
    assert half.dtype == np.float16 and exact.dtype == np.float64
    assert np.abs(half.astype(float) - exact).max() < 4e-3      # a few float16 ulps near 1
    assert not np.array_equal(half.astype(float), exact)        # ... and rounded, not float64
    far = np.full((1, 3), 200.0, np.float16)                    # |to_light|^2 = 3 * 198^2 > 65504
    with np.errstate(over="ignore"):
        L, d = lighting.light_vector(scene["lights"][0], -far, far, np.float16)
    assert L.dtype == np.float16 and np.isinf(d[0])
    L64, d64 = lighting.light_vector(scene["lights"][0], -far.astype(float), far.astype(float))
    assert np.isfinite(d64[0])


def test_dot_in_float16_rounds_each_product_and_sum():
    a = np.array([[1.0, 2.0 ** -11, 2.0 ** -11]], np.float16)
    b = np.ones((1, 3), np.float16)
    # 1 + 2^-11 rounds back to 1 in float16 (ties to even), twice: a sum carried in single precision would not
    assert lighting.dot(a, b)[0] == 1.0
    assert lighting.dot(a.astype(float), b.astype(float))[0] == 1.0 + 2.0 ** -10
