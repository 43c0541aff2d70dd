"""Mesh files in the page, through its real controls: the scene import, the open-mesh button;
and flat shading's probe."""
import json

import numpy as np

from conftest import SCENES, open_all_groups
from helpers import pixels, state
from test_explorer import click_pixel
from reference.geometry import build_mesh
from reference.render import COVERED, render, world_flat
from reference.scene import load_scene

OBJ = b"v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n"   # a square: two triangles


def test_import_of_a_scene_with_a_mesh_file_keeps_the_page(page, tmp_path):
    """The defect: importing a scene with mesh.file threw an uncaught exception and broke the
    object panel. Imported with its mesh file (chosen together), the scene is the file's; the
    page fixture fails on any console error or uncaught exception."""
    (tmp_path / "square.obj").write_bytes(OBJ)
    scene = tmp_path / "with-mesh.json"
    scene.write_text(json.dumps({"mesh": {"file": "square.obj"}, "shading": "flat"}))
    page.set_input_files("#import-scene", [str(scene), str(tmp_path / "square.obj")])
    page.wait_for_function("window.lightingExplorer.scene.mesh.file === 'square.obj'")
    assert state(page)["shading"] == "flat"
    assert page.locator("#controls select").count() > 0                 # the panel is whole
    page.wait_for_timeout(200)
    assert pixels(page).shape[0] > 0


def test_import_of_a_scene_whose_mesh_file_is_missing_says_so(page, tmp_path):
    before = state(page)
    scene = tmp_path / "lonely.json"
    scene.write_text(json.dumps({"mesh": {"file": "elsewhere.obj"}}))
    page.set_input_files("#import-scene", str(scene))
    page.wait_for_function("window.lightingExplorer.messages.length > 0")
    text = page.locator("#messages").text_content()
    assert "elsewhere.obj" in text
    assert state(page) == before                                          # the scene as it was


def test_open_mesh_draws_it_and_a_bad_file_keeps_the_scene(page, tmp_path):
    (tmp_path / "square.obj").write_bytes(OBJ)
    page.set_input_files("#open-mesh", str(tmp_path / "square.obj"))
    page.wait_for_function("window.lightingExplorer.scene.mesh.file === 'square.obj'")
    good = state(page)
    (tmp_path / "nan.obj").write_bytes(b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    page.set_input_files("#open-mesh", str(tmp_path / "nan.obj"))
    page.wait_for_function("window.lightingExplorer.messages.some((m) => m.includes('nan.obj'))")
    assert "NaN" in page.locator("#messages").text_content()
    assert state(page) == good


def test_flat_is_chosen_in_the_control_panel(browser, page):
    before = browser.pixels()
    open_all_groups(page)
    page.select_option("select[data-path='shading']", "flat")
    page.wait_for_function("window.lightingExplorer.scene.shading === 'flat'")
    page.evaluate("window.lightingExplorer.draw()")
    assert not np.array_equal(browser.pixels(), before)


def test_flat_probe_shows_the_centroid_and_the_face_normal(browser):
    """The probe in flat mode reports what the triangle's one colour was computed from: its
    centroid as P and its geometric normal as N (the reference's, reference/render.py)."""
    browser.console_errors.clear()
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.open("flat-sphere.json")
    page = browser.page
    scene = load_scene(SCENES / "flat-sphere.json")
    ref = render(scene)
    centroid, face_n = world_flat(scene, build_mesh(scene["mesh"]))
    ys, xs = np.nonzero(ref["mask"] == COVERED)
    for k in (len(ys) // 3, len(ys) // 2):
        y, x = int(ys[k]), int(xs[k])
        probe = click_pixel(page, x, y)
        assert probe is not None and probe["pixel"] == [x, y] and probe["scene"] == "flat"
        t = ref["triangle"][y, x]
        np.testing.assert_allclose(probe["P"], centroid[t], atol=1e-4)
        np.testing.assert_allclose(probe["N"], face_n[t], atol=1e-4)
        np.testing.assert_allclose(probe["colour"], ref["colour"][y, x], atol=1e-3)
    assert browser.console_errors == []


def serve(page, routes):
    """Answer the page's requests for `routes` {path under scenes/: (status, bytes)}."""
    def answer(status, body):
        return lambda route: route.fulfill(status=status, body=body)
    for path, (status, body) in routes.items():
        page.route(f"**/scenes/{path}", answer(status, body))


def test_scene_from_a_url_fetches_its_mesh_beside_it_and_a_link_reproduces_it(browser):
    """?scene= of a scene naming mesh.file: the mesh comes from beside the scene file, is drawn,
    and the URL the page writes names it, so that the hash alone (no ?scene=) reopens the view."""
    browser.console_errors.clear()
    page = browser.page
    serve(page, {"sub/with-square.json": (200, json.dumps({"mesh": {"file": "meshes/square.obj"}}).encode()),
                 "sub/meshes/square.obj": (200, OBJ)})
    try:
        assert browser.open("scenes/sub/with-square.json") is None
        assert state(page)["mesh"]["file"] == "meshes/square.obj"
        drawn = browser.pixels()
        assert drawn[..., :3].max() > 0
        page.wait_for_function("location.hash.includes('mesh=')")
        link = page.evaluate("location.hash")
        assert "mesh=scenes%2Fsub%2Fmeshes%2Fsquare.obj" in link
        page.goto("about:blank")
        page.goto(browser.url + "index.html" + link)
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        assert page.evaluate("window.lightingExplorer.error") is None
        assert state(page)["mesh"]["file"] == "meshes/square.obj"
        page.evaluate("window.lightingExplorer.draw()")
        assert np.array_equal(browser.pixels(), drawn)
    finally:
        page.unroute("**/scenes/**")
    assert browser.console_errors == []


def test_scene_from_a_url_with_a_bad_or_missing_mesh_says_so_once_and_opens_the_default(browser):
    browser.console_errors.clear()
    page = browser.page
    serve(page, {"bad.json": (200, json.dumps({"mesh": {"file": "nan.obj"}, "shading": "flat"}).encode()),
                 "nan.obj": (200, b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                 "lost.json": (200, json.dumps({"mesh": {"file": "lost.obj"}}).encode()),
                 "lost.obj": (404, b"")})
    try:
        page.goto(browser.url + "index.html?scene=scenes/bad.json#lang=en")
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        texts = page.evaluate("window.lightingExplorer.messages")
        said = [t for t in texts if "nan.obj" in t]
        assert len(said) == 1 and "NaN" in said[0] and "default scene" in said[0]
        assert state(page)["mesh"]["file"] is None and state(page)["shading"] != "flat"
        page.goto(browser.url + "index.html?scene=scenes/lost.json")          # Italian, the default
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        said = [t for t in page.evaluate("window.lightingExplorer.messages") if "lost.obj" in t]
        assert len(said) == 1 and "404" in said[0] and "scena predefinita" in said[0]
        assert state(page)["mesh"]["file"] is None
    finally:
        page.unroute("**/scenes/**")
    browser.console_errors[:] = [e for e in browser.console_errors if "404" not in e]
    assert browser.console_errors == []
