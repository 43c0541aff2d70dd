"""The page's own JavaScript against the Python reference: meshes, validation, faults."""
import json

import numpy as np
import pytest

from helpers import explorer_document
from reference import geometry
from reference.scene import format_error, validate
from reference.tolerance import TOL

SHAPES = [("sphere", 0), ("sphere", 3), ("plane", 2), ("cube", 1), ("torus", 2), ("teapot", 3), ("teapot", 10)]


@pytest.mark.parametrize("shape, detail", SHAPES, ids=[f"{s}-{d}" for s, d in SHAPES])
def test_javascript_meshes_equal_python_meshes(browser, shape, detail):
    explorer_document(browser)        # one page for the tests that only import its modules
    js = browser.page.evaluate("""async ([shape, detail]) => {
        const g = await import('./js/mesh/shapes.js');
        const teapot = g.parseTeapot(await (await fetch('data/utah-teapot.txt')).text());
        const m = g.buildMesh({shape, detail}, teapot);
        return {p: Array.from(m.positions), n: Array.from(m.normals), f: Array.from(m.faces), closed: m.closed};
    }""", [shape, detail])
    py = geometry.BUILDERS[shape](detail)
    assert js["closed"] is (shape in geometry.CLOSED_SHAPES)      # the page culls only these
    np.testing.assert_array_equal(np.array(js["f"]).reshape(-1, 3), py["faces"])
    for key, k in (("p", "positions"), ("n", "normals")):
        ours = py[k].astype(np.float32)
        theirs = np.array(js[key]).reshape(-1, 3).astype(np.float32)
        np.testing.assert_allclose(theirs, ours, rtol=0, atol=TOL.geometry_atol)


BAD = [
    {"lights": [{"type": "spot", "cutoff": 95}]},
    {"lights": [{"attenuation": [0, -1, 0]}]},
    {"material": {"preset": "Gold", "shine": 3}},
    {"camera": {"eye": [0, 0]}},
    {"mesh": {"shape": "sphere", "detail": 12}},
    {"lights": [{"direction": [0, 0, 0]}]},
    {"terms": {"ambient": 1}},
    # several mistakes at once: every one is reported, the rest kept
    {"lights": [{"type": "laser", "diffuse": [1, 0, 0]}, 7, {"cutoff": 95}], "image": {"width": 0}, "colour": 1},
    {"camera": {"eye": [1e308, 0, 0]}, "transform": {"scale": [1, 1e-9, 1]}},
    {"camera": {"eye": [0, 5, 0], "up": [0, 1, 0], "near": 5, "far": 1}},
    {"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}, "mesh": {"shape": "cube", "file": "a.obj"}},
    {"material": {"ambient": [[[[[[[[[[0]]]]]]]]]]}, "lights": [{}] * 9},
    {"mesh": {"file": "x" * 2000}},
    [1, 2],
]


@pytest.mark.parametrize("raw", BAD, ids=[json.dumps(r)[:40] for r in BAD])
def test_page_rejects_bad_scenes_as_the_reference_does(browser, tmp_path, raw):
    """Both validators give the same structured errors (path, code, value, allowed) and keep the
    same valid rest; the page words each error in Italian and English as the reference does."""
    scene, errors = validate(raw)
    assert errors
    explorer_document(browser)        # one page for the tests that only import its modules
    page = browser.page.evaluate("""async (raw) => {
        const s = await import('./js/scene/scene.js');
        const ctx = await s.loadContext();
        const { scene, errors } = s.validate(raw, ctx);
        return { scene, errors, it: errors.map((e) => s.formatError(e, 'it')), en: errors.map((e) => s.formatError(e, 'en')) };
    }""", raw)
    assert page["errors"] == errors
    assert page["scene"] == scene
    for lang in ("it", "en"):
        assert page[lang] == [format_error(e, lang) for e in errors]
    assert page["it"] != page["en"]


def test_page_shows_a_bad_scene_as_text_and_still_draws(browser):
    browser.console_errors.clear()
    error = browser.open("no-such-scene.json#lang=en")      # the message in the page's language
    assert "cannot load the scene file (HTTP 404)" in error
    assert browser.page.locator("#messages .msg.error").first.text_content().startswith(error)
    alpha = browser.pixels()[..., 3]
    assert (alpha == 255).mean() > 0.1          # the default scene, never a blank canvas
    # a 404 is logged by Chromium itself; nothing else may be
    assert all("404" in m for m in browser.console_errors)


def test_page_never_inserts_scene_text_as_html(browser):
    browser.console_errors.clear()
    error = browser.open("<img src=x onerror=window.hacked=1>.json")
    assert "<img src=x" in error
    assert browser.page.locator("#messages .msg").first.text_content().startswith(error)
    assert browser.page.locator("[onerror], img[src=x]").count() == 0
    assert browser.page.evaluate("window.hacked") is None


def test_page_reports_the_renderer(browser):
    browser.open("all-terms.json")
    info = browser.renderer_info()
    print(f"browser renderer: {info}")
    assert "SwiftShader" in info
