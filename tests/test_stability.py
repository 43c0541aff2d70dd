"""Where methods fail. Each case: the project's output is finite and within the core tolerance of
the float64 reference, and the naive variant's failure is measured, not assumed."""

import pytest

from reference.tools import stability
from reference.tolerance import TOL


@pytest.fixture(scope="module")
def cases(app_renderer):
    return {c["case"]: c for c in stability.all_cases(app_renderer, quick=True)}


def correct_within_tolerance(c):
    fig = c["correct"]
    assert c["correct_finite"]
    assert fig["max_error"] <= TOL.max_steps and fig["share_within"] >= TOL.min_share_within, fig
    assert fig["compared"] > 100


@pytest.mark.parametrize("name", ["no-gate", "pow-zero", "model-normals", "unnormalized", "attenuation-cap"])
def test_pitfall_fails_where_the_project_holds(cases, name):
    c = cases[name]
    correct_within_tolerance(c)
    print(name, "naive:", c["naive"], "project:", c["correct"])
    assert c["naive"]["max_error"] > 10 and c["naive"]["share_within"] < 0.99


def test_pow_zero_gives_black_speckles_naively(cases):
    assert cases["pow-zero"]["naive_black_pixels"] > 50


def test_light_at_the_point(cases):
    c = cases["light-at-point"]
    correct_within_tolerance(c)
    print("d = 0, naive:", c["naive_on_covered"])
    assert c["naive_on_covered"]["max_error"] > 50 and c["naive_on_covered"]["pixels_over_2"] > 0


def test_halfway_undefined(cases):
    c = cases["halfway-undefined"]
    correct_within_tolerance(c)
    assert c["L_plus_V_at_centre"] == 0.0 and c["naive_halfway_is_nan"]
    print("L = -V: naive on llvmpipe:", c["naive_on_covered"])


def test_gouraud_error_falls_with_detail_and_fragment_needs_none(cases):
    st = cases["gouraud"]["studies"]
    sphere = st["shiny-sphere"]
    assert sphere[0]["vertex"]["max_error"] > sphere[-1]["vertex"]["max_error"] > 0
    assert sphere[0]["vertex"]["rmse"] > 2 * sphere[0]["fragment"]["rmse"]
    plane = st["narrow-spot-plane"]
    assert plane[0]["vertex"]["max_error"] > 50            # the pool falls between the vertices
    assert plane[0]["fragment"]["meets"] and plane[-1]["fragment"]["meets"]


def test_blinn_factor_is_about_four(cases):
    c = cases["phong-blinn-fit"]
    print("best Blinn-Phong factor:", c["best_factor"], [p["best_k"] for p in c["per_setting"]])
    assert 3.0 <= c["best_factor"] <= 5.0
    assert max(g["max_difference_steps"] for g in c["same_n_difference"]) > 50    # same n: they part


def test_mediump_thresholds(cases):
    c = cases["mediump"]
    print("mediump thresholds:", c["shininess_threshold"], c["distance_threshold"], c["light_distance_threshold"])
    assert c["by_shininess"][0]["max_error"] <= 1 and c["shininess_threshold"] is not None
    assert c["by_distance"][0]["max_error"] <= 1 and c["distance_threshold"] is not None
    assert c["light_distance_threshold"] is not None


def test_cone_edge_aliasing_sits_on_the_edge(cases):
    c = cases["cone-edge"]
    correct_within_tolerance(c)          # at the pixel centres the project is right ...
    assert c["edge_pixels"] > 50 and c["edge_max_error"] > 50   # ... and one sample per pixel aliases
    assert c["off_edge_max_error"] <= TOL.within_steps


def test_teapot_apex(cases):
    c = cases["teapot-apex"]
    correct_within_tolerance(c)
    assert c["project_nan_normals"] == 0 and c["naive_nan_normals"] > 0
    assert c["naive"]["max_error"] > 50


def test_capped_and_uncapped_differ_only_where_the_denominator_is_below_one(cases):
    c = cases["attenuation-cap"]
    assert c["pixels_that_differ"] > 0 and c["differ_only_where_denominator_below_1"]


def test_shaders_ask_for_highp():
    from reference.tools.egl_app import shader_source
    for name in ("shade.vert", "shade.frag"):
        assert "precision highp float;" in shader_source(name)
