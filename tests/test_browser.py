"""The page's own JavaScript against the Python reference: meshes, validation, faults."""
import json

import numpy as np
import pytest

from reference import geometry
from reference.scene import SceneError, load_scene
from reference.tolerance import TOL

SHAPES = [("sphere", 0), ("sphere", 3), ("plane", 2), ("cube", 1), ("torus", 2), ("teapot", 3), ("teapot", 10)]


@pytest.mark.parametrize("shape, detail", SHAPES, ids=[f"{s}-{d}" for s, d in SHAPES])
def test_javascript_meshes_equal_python_meshes(browser, shape, detail):
    browser.open()
    js = browser.page.evaluate("""async ([shape, detail]) => {
        const g = await import('./js/geometry.js');
        const teapot = g.parseTeapot(await (await fetch('data/utah-teapot.txt')).text());
        const m = g.buildMesh({shape, detail}, teapot);
        return {p: Array.from(m.positions), n: Array.from(m.normals), f: Array.from(m.faces)};
    }""", [shape, detail])
    py = geometry.BUILDERS[shape](detail)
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
]


@pytest.mark.parametrize("raw", BAD, ids=[json.dumps(r)[:40] for r in BAD])
def test_page_rejects_bad_scenes_as_the_reference_does(browser, tmp_path, raw):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(raw))
    with pytest.raises(SceneError) as e:
        load_scene(path)
    python_message = str(e.value).split(": ", 1)[1]
    page_message = browser.page.evaluate("""async (raw) => {
        const s = await import('./js/scene.js');
        const ctx = await s.loadContext();
        try { s.parseScene(raw, ctx, 'bad.json'); return null; } catch (e) { return e.message; }
    }""", raw)
    assert page_message == "bad.json: " + python_message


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
