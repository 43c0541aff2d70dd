"""The explorer as a person uses it, in headless Chromium: controls, views, probe, URL, faults.

Scenes are set through the real controls (sliders' number boxes, selects, checkboxes, buttons),
never by injecting the state, and the canvas is held to the golden images."""
import json
import math

import numpy as np
import pytest
from PIL import Image

from conftest import assert_matches_golden, drawer, open_all_groups
import helpers
from helpers import after_frames, leaves, open_en, set_number, set_through_controls, state
from reference import lighting
from reference.contract import SHAPES
from reference.paths import OUTPUT, SCENES
from reference.render import COVERED, render
from reference.scene import format_error, load_params, load_scene, parse_scene
from reference.tools.images import read_png

# Every light type, both shading modes, both specular models, every shape but the plane.
CONTROL_SCENES = ["light-directional", "light-point", "light-spot", "spot-cutoff-25", "attenuation-capped",
                  "specular-phong", "specular-blinn-phong", "vertex-coarse-sphere", "several-lights",
                  "material-ruby", "shape-teapot-vertex", "non-uniform-scale", "shape-torus", "term-specular-only",
                  "shape-cube"]


def check_pixels(browser, name, engine):
    actual = browser.pixels()
    assert_matches_golden(actual, SCENES / f"{name}.json", engine)
    return actual


@pytest.mark.parametrize("name", CONTROL_SCENES)
def test_controls_reproduce_the_golden(browser, kept_page, name):
    page = kept_page(reset="#step=1")       # one page for the run: each scene set from the page's opening one
    scene = load_scene(SCENES / f"{name}.json")
    set_through_controls(page, scene)
    got = state(page)
    for path, spec, value in leaves(scene, load_params()["scene"], []):
        if path[-1] in ("file", "preset"):
            continue
        v = got
        for p in path:
            v = v[p]
        assert v == value, (path, v, value)
    check_pixels(browser, name, "controls")


def test_url_round_trips_the_state(browser, page):
    scene = load_scene(SCENES / "several-lights.json")
    set_through_controls(page, scene)
    page.select_option("#view-mode", "split")
    drawer(page).select_option("#language", "en")
    page.wait_for_timeout(200)
    url = page.evaluate("location.href")
    before, pixels = state(page), browser.pixels()
    page.goto("about:blank")
    page.goto(url)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert state(page) == before
    assert page.evaluate("document.documentElement.lang") == "en"
    assert page.locator("#view-mode").input_value() == "split"
    assert np.array_equal(browser.pixels(), pixels)


def click_pixel(page, x, y):
    return helpers.click_pixel(page, x, y, until="window.lightingExplorer.probe !== undefined")


def open_scene(browser, name):
    """The golden scene `name` of web/scenes/ opened at projector size (1280x720), the console's
    errors counted from here (the test asserts none at its end)."""
    browser.console_errors.clear()
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.open(name)
    return browser.page


@pytest.mark.parametrize("name", ["several-lights", "light-spot", "specular-phong", "attenuation-capped"])
def test_probe_shows_the_reference_values(browser, name):
    page = open_scene(browser, f"{name}.json")
    scene = load_scene(SCENES / f"{name}.json")
    ref = render(scene)
    ys, xs = np.nonzero(ref["mask"] == COVERED)
    picks = [len(ys) // 3, len(ys) // 2, (2 * len(ys)) // 3]
    for k in picks:
        y, x = int(ys[k]), int(xs[k])
        probe = click_pixel(page, x, y)
        assert probe is not None and probe["pixel"] == [x, y]
        P, N = ref["point"][y, x][None], ref["normal"][y, x][None]
        V = lighting.normalize(np.asarray(scene["camera"]["eye"]) - P)
        np.testing.assert_allclose(probe["P"], P[0], atol=1e-3)
        np.testing.assert_allclose(probe["N"], N[0], atol=1e-3)
        np.testing.assert_allclose(probe["V"], V[0], atol=1e-3)
        np.testing.assert_allclose(probe["colour"], ref["colour"][y, x], atol=1e-3)
        for i, light in enumerate(scene["lights"]):
            alone = parse_scene({"lights": [{k: v for k, v in light.items()}],
                                 "material": {k: v for k, v in scene["material"].items() if k != "preset"},
                                 "specular_model": scene["specular_model"], "terms": scene["terms"]})
            alone["terms"] = dict(scene["terms"], emission=False)
            parts = {}
            lighting.shade(alone, P, N, V, parts)
            L, d = lighting.light_vector(light, P, N)
            got = probe["lights"][i]
            np.testing.assert_allclose(got["L"], L[0], atol=1e-3)
            assert got["NdotL"] == pytest.approx(lighting.dot(N, L)[0], abs=1e-3)
            att = 1.0 if light["type"] == "directional" else lighting.attenuation(d, light["attenuation"])[0]
            assert got["att"] == pytest.approx(att, abs=1e-3)
            if light["type"] == "spot":
                s = lighting.spot(L, light["direction"], lighting.cos_cutoff(light), light["exponent"])[0]
                assert got["spot"] == pytest.approx(s, abs=1e-3)
            assert got["diffuse"] == pytest.approx(lighting.diffuse(lighting.dot(N, L))[0], abs=1e-3)
            spec = lighting.specular(N, L, V, lighting.dot(N, L), scene["material"]["shininess"], scene["specular_model"])
            assert got["specular"] == pytest.approx(spec[0], abs=1e-3)
            for term in ("ambient", "diffuse", "specular"):
                np.testing.assert_allclose(got[f"I_{term}"], parts[term][0], atol=1e-3, err_msg=term)
        # the equation panel shows these numbers, and the final 8-bit colour: the framebuffer's
        text = page.locator("#probe-values").text_content()
        assert f"{probe['P'][0]:.4f}".rstrip("0").rstrip(".") in text
        dot = "R·V=" if scene["specular_model"] == "phong" else "N·H="
        assert text.count(dot) == len(scene["lights"]) and text.count(f"({dot[:3]})n=") == len(scene["lights"])
        assert "(" + ", ".join(str(v) for v in probe["pixel8"]) + ")" in text
        assert np.abs(np.array(probe["pixel8"]) - ref["image"][y, x]).max() <= 1
    assert browser.console_errors == []


def test_probe_draws_the_vectors(browser):
    browser.console_errors.clear()
    browser.open("light-point.json")
    page = browser.page
    before = page.locator(".view-wrap").screenshot()
    probe = click_pixel(page, 128, 128)
    assert probe is not None
    labels = page.locator(".vector-label").all_text_contents()
    assert sorted(labels) == ["H", "L", "N", "R", "V"]
    # the arrows lie over the canvas (an SVG layer: tests/test_view_visuals.py), not in it
    assert page.locator(".vector-arrows g[data-vector]").count() == 5
    after = page.locator(".view-wrap").screenshot()
    assert before != after
    page.keyboard.press("Escape")
    page.wait_for_timeout(100)
    assert page.locator(".vector-label").count() == 0
    assert browser.console_errors == []




# ---------------------------------------------------------------------------------------------
# The probe keeps its pixel while the scene changes, and gives n, d and the spot's angle

def fmt(x):
    """A number as the readout writes it (four decimals, no trailing zeros)."""
    return f"{x:.4f}".rstrip("0").rstrip(".")


def probe_holds_the_canvas_pixel(page, x, y):
    """The probe still at (x, y): its 8-bit colour (from the shader's float colour) is the canvas's
    pixel there, and the readout shows it. Returns the probe."""
    after_frames(page)
    probe = helpers.hook(page, "probe")
    assert probe is not None and probe["pixel"] == [x, y]
    eight = np.round(255 * np.clip(probe["colour"], 0, 1)).astype(int)
    canvas = helpers.pixels(page)[y, x, :3].astype(int)
    assert np.abs(eight - canvas).max() <= 1, (eight, canvas)
    assert "(" + ", ".join(str(v) for v in eight) + ")" in page.locator("#probe-values").text_content()
    return probe


def mid_tone_pixel(name):
    """A pixel of scene NAME lit but not saturated (so each change below shows in its colour)."""
    ref = render(load_scene(SCENES / f"{name}.json"))
    c = ref["colour"]
    ok = (ref["mask"] == COVERED) & (c.max(axis=2) < 0.8) & (c[..., 0] > 0.3)
    ys, xs = np.nonzero(ok)
    k = len(ys) // 2
    return int(xs[k]), int(ys[k])


def test_the_probe_keeps_its_pixel_through_keys_a_slider_and_the_material(browser):
    page = open_scene(browser, "light-spot.json")
    x, y = mid_tone_pixel("light-spot")
    before = click_pixel(page, x, y)
    assert before is not None
    probe_holds_the_canvas_pixel(page, x, y)
    page.keyboard.press("a")                                         # the ambient term off
    page.keyboard.press("d")                                         # the diffuse term off
    after = probe_holds_the_canvas_pixel(page, x, y)
    assert after["colour"] != before["colour"]
    page.keyboard.press("d")                                         # and on again
    drawer(page)                                                     # the diffuse colour's intensity slider at 30 %
    slider = page.locator('[data-path="material.diffuse"][data-role="intensity"]')
    slider.scroll_into_view_if_needed()
    box = slider.bounding_box()
    slider.click(position={"x": box["width"] * 0.3, "y": box["height"] / 2})
    assert state(page)["material"]["diffuse"][0] < 0.5
    moved = probe_holds_the_canvas_pixel(page, x, y)
    assert moved["colour"] != after["colour"] and moved["colour"] != before["colour"]
    page.select_option('[data-path="material.preset"]', "Ruby")      # another material
    assert state(page)["material"]["shininess"] != load_scene(SCENES / "light-spot.json")["material"]["shininess"]
    ruby = probe_holds_the_canvas_pixel(page, x, y)
    assert ruby["colour"] != moved["colour"]
    assert browser.console_errors == []


def test_the_probe_gives_n_d_att_and_the_spot_angle_with_their_factors(browser):
    page = open_scene(browser, "attenuation-quadratic.json")
    ref = render(load_scene(SCENES / "attenuation-quadratic.json"))
    ys, xs = np.nonzero(ref["mask"] == COVERED)
    x, y = int(xs[len(xs) // 2]), int(ys[len(ys) // 2])
    click_pixel(page, x, y)
    for round_ in ("point", "spot"):
        probe = probe_holds_the_canvas_pixel(page, x, y)
        scene, light, got = state(page), state(page)["lights"][0], probe["lights"][0]
        readout, text = probe["readout"]["lights"][0], page.locator("#probe-values").text_content()
        n = scene["material"]["shininess"]
        dot = got["RdotV"] if scene["specular_model"] == "phong" else got["NdotH"]
        name = "R·V" if scene["specular_model"] == "phong" else "N·H"
        # n with the factor it makes: (R·V)^n = (value)^n = factor
        assert probe["readout"]["n"] == n and f"n={fmt(n)}" in text
        assert readout["factor"] == pytest.approx(max(dot, 0) ** n, abs=1e-4)
        assert f"({name})n=({fmt(dot)}){fmt(n)}={fmt(readout['factor'])}" in text
        # d, from the probed point to the light, with att = min(1/(c1 + c2 d + c3 d²), 1)
        d = float(np.linalg.norm(np.asarray(light["position"]) - np.asarray(probe["P"])))
        assert readout["d"] == pytest.approx(d, abs=1e-4) and f"d={fmt(readout['d'])}" in text
        c1, c2, c3 = light["attenuation"]
        assert readout["att"] == pytest.approx(min(1 / (c1 + c2 * d + c3 * d * d), 1), abs=1e-4)
        assert f"att1={fmt(readout['att'])}" in text
        if round_ == "point":
            assert "γ" not in text and readout.get("angle") is None
            drawer(page)                                             # the controls: the light made a spot with a cone
            page.select_option('[data-path="lights.0.type"]', "spot")
            set_number(page, "lights.0.cutoff", 60)
            set_number(page, "lights.0.exponent", 8)
            click_pixel(page, x, y)
        else:
            axis = np.asarray(light["direction"]) / np.linalg.norm(light["direction"])
            angle = math.degrees(math.acos(float(np.clip(-np.dot(got["L"], axis), -1, 1))))
            assert readout["angle"] == pytest.approx(angle, abs=0.05)
            cos_s = math.cos(math.radians(angle))
            spot = cos_s ** light["exponent"] if angle <= light["cutoff"] else 0.0
            assert readout["spot"] == pytest.approx(spot, abs=1e-3) and 0 < spot < 1
            assert f"γ={readout['angle']:.1f}°" in text and f"spot1={fmt(readout['spot'])}" in text
    assert browser.console_errors == []


def boxes_overlap(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def segment_hits_box(p, q, box):
    """Whether segment p-q passes through box (x0, y0, x1, y1): Liang-Barsky clipping."""
    t0, t1 = 0.0, 1.0
    dx, dy = q[0] - p[0], q[1] - p[1]
    for edge_p, edge_q in ((-dx, p[0] - box[0]), (dx, box[2] - p[0]), (-dy, p[1] - box[1]), (dy, box[3] - p[1])):
        if edge_p == 0:
            if edge_q < 0:
                return False
            continue
        t = edge_q / edge_p
        if edge_p < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return False
    return True


# The arrows (from the line's start to the head's tip) and the labels' boxes, in one frame: the
# diagram's in its SVG units, the view's in CSS pixels.
DIAGRAM_MARKS = """() => {
  const svg = document.querySelector('#probe-diagram-figure svg');
  const box = (e) => { const b = e.getBBox(); return [b.x, b.y, b.x + b.width, b.y + b.height]; };
  const arrows = [...svg.querySelectorAll('g[data-vector]')].map((g) => {
    const l = g.querySelector('line'), tip = g.querySelector('polygon').points[0];
    return { name: g.dataset.vector, from: [+l.getAttribute('x1'), +l.getAttribute('y1')], to: [tip.x, tip.y] };
  });
  const labels = [...svg.querySelectorAll('text[data-angle], text[data-label]')].map((t) => ({ name: t.dataset.angle || t.dataset.label, box: box(t) }));
  return { arrows, labels };
}"""
VIEW_MARKS = """() => {
  const svg = document.querySelector('.vector-arrows'), o = svg.getBoundingClientRect();
  const arrows = [...svg.querySelectorAll('g[data-vector]')].map((g) => {
    const l = g.querySelector('line'), tip = g.querySelector('polygon').points[0];
    return { name: g.dataset.vector, from: [o.x + +l.getAttribute('x1'), o.y + +l.getAttribute('y1')], to: [o.x + tip.x, o.y + tip.y] };
  });
  const labels = [...document.querySelectorAll('.vector-label')].map((e) => {
    const b = e.getBoundingClientRect();
    return { name: e.textContent, box: [b.left, b.top, b.right, b.bottom] };
  });
  return { arrows, labels };
}"""


def assert_labels_clear(marks, where):
    labels, arrows = marks["labels"], marks["arrows"]
    assert len(arrows) == 5 and len(labels) >= 5, (where, marks)
    for i, a in enumerate(labels):
        for b in labels[i + 1:]:
            assert not boxes_overlap(a["box"], b["box"]), (where, a, b)
        for arrow in arrows:
            assert not segment_hits_box(arrow["from"], arrow["to"], a["box"]), (where, a, arrow)


def test_the_labels_stay_off_the_arrows_in_the_diagram_and_in_the_view_even_at_grazing_angles(browser):
    page = open_scene(browser, "light-point.json")
    ref = render(load_scene(SCENES / "light-point.json"))
    covered = ref["mask"] == COVERED
    row = covered.shape[0] // 2
    cols = np.nonzero(covered[row])[0]
    picks = {"grazing, left": (int(cols[0]) + 1, row), "grazing, right": (int(cols[-1]) - 1, row),
             "middle": (int(cols[len(cols) // 2]), row)}
    for where, (x, y) in picks.items():
        assert click_pixel(page, x, y) is not None
        after_frames(page)
        assert_labels_clear(page.evaluate(DIAGRAM_MARKS), f"diagram, {where}")
        assert_labels_clear(page.evaluate(VIEW_MARKS), f"view, {where}")
    assert browser.console_errors == []


def test_term_panels_and_shininess_row(browser, page):
    drawer(page).select_option("#resolution", "scene")
    set_through_controls(page, load_scene(SCENES / "all-terms.json"))
    page.select_option("#view-mode", "terms")
    labels = page.locator(".panel-label").all_text_contents()
    assert labels == ["ambiente", "riflessione diffusa", "riflessione speculare", "emissione", "somma"]
    px = browser.pixels()
    cw, ch = 256 // 3, 128
    panels = [px[(i // 3) * ch:(i // 3 + 1) * ch, (i % 3) * cw:(i % 3 + 1) * cw] for i in range(5)]
    panels[4] = px[ch:2 * ch, cw:2 * cw]
    means = [p[..., :3][p[..., 3] > 0].astype(float).mean(0) for p in panels]
    assert all((p[..., 3] > 0).sum() > 500 for p in panels)
    assert np.all(means[4] + 1 >= np.max(means[:4], 0))   # the sum outshines each term
    page.select_option("#view-mode", "shininess")
    assert page.locator(".panel-label").all_text_contents() == ["n = 1", "n = 5", "n = 10", "n = 100"]
    px = browser.pixels()
    row = [px[(i // 2) * 128:(i // 2 + 1) * 128, (i % 2) * 128:(i % 2 + 1) * 128] for i in range(4)]   # 2 x 2 in a square view
    bright = [(p[..., :3].max(-1) > 200).sum() for p in row]
    assert bright[0] > bright[1] > bright[2] > bright[3] > 0   # the highlight narrows as n grows


def test_every_control_changes_the_picture_live(browser, page):
    """A sample of controls, each moved as a user would: the canvas changes at once."""
    drawer(page).select_option("#resolution", "scene")
    open_all_groups(page)
    drawer(page).locator('[data-path="material.specular.0"][data-role="number"]').fill("0.9")
    drawer(page).locator('[data-path="material.specular.0"][data-role="number"]').blur()
    drawer(page).select_option('select[data-path="lights.0.type"]', "point")
    set_number(page, "lights.0.position.0", 2)
    moves = [
        ("slider", "material.shininess", "600"), ("slider", "lights.0.attenuation.1", "0.5"),
        ("intensity", "lights.0.diffuse", "0.3"), ("intensity", "material.emission", "0.5"),
        ("slider", "transform.rotate.1", "40"), ("slider", "lights.0.position.1", "1.5"),
        ("slider", "camera.fov_y", "700"), ("intensity", "global_ambient", "0.8"),
    ]
    for role, key, value in moves:
        before = browser.pixels()
        page.locator(f'[data-path="{key}"][data-role="{role}"]').fill(value)
        after = browser.pixels()
        assert not np.array_equal(before, after), key
    for key in ("terms.ambient", "terms.diffuse", "terms.specular", "terms.emission"):
        before = browser.pixels()
        page.locator(f'input[data-path="{key}"]').uncheck()
        assert not np.array_equal(before, browser.pixels()), key
        page.locator(f'input[data-path="{key}"]').check()
        assert np.array_equal(before, browser.pixels()), key
    for key, value in (("shading", "vertex"), ("specular_model", "phong"), ("mesh.shape", "teapot"),
                       ("material.preset", "Emerald")):
        before = browser.pixels()
        page.select_option(f'select[data-path="{key}"]', value)
        assert not np.array_equal(before, browser.pixels()), key
    # a spot with cutoff 180 is a point light (no cone); a cutoff makes the cone
    before = browser.pixels()
    drawer(page).select_option('select[data-path="lights.0.type"]', "spot")
    assert np.array_equal(before, browser.pixels())
    set_number(page, "lights.0.direction.0", 0.5)     # the teapot's light aimed at it (scene/shape-view.js): turned away
    set_number(page, "lights.0.cutoff", 15)
    assert not np.array_equal(before, browser.pixels())
    # the shininess slider is fine-grained near 0 and reaches 1000; the exact value is editable
    drawer(page).locator('[data-path="material.shininess"][data-role="slider"]').fill("100")
    assert state(page)["material"]["shininess"] == pytest.approx(1.0)
    drawer(page).locator('[data-path="material.shininess"][data-role="slider"]').fill("1000")
    assert state(page)["material"]["shininess"] == pytest.approx(1000.0)
    set_number(page, "material.shininess", 12.5)
    assert state(page)["material"]["shininess"] == 12.5


def test_lights_are_added_removed_and_dragged(browser, page):
    drawer(page).select_option("#resolution", "scene")
    open_all_groups(page)
    for _ in range(7):
        drawer(page).click('[data-action="add-light"]')
    assert len(state(page)["lights"]) == 8
    assert drawer(page).locator('[data-action="add-light"]').is_disabled()
    for _ in range(7):
        open_all_groups(page)
        drawer(page).click('[data-action="remove-light-1"]')
    assert len(state(page)["lights"]) == 1
    open_all_groups(page)
    drawer(page).select_option('select[data-path="lights.0.type"]', "point")
    set_number(page, "lights.0.position.0", 0.5)
    set_number(page, "lights.0.position.2", 2.0)
    page.locator("#view").scroll_into_view_if_needed()
    gizmo = page.locator('.gizmo[data-light="0"][data-role="main"]').bounding_box()
    cx, cy = gizmo["x"] + gizmo["width"] / 2, gizmo["y"] + gizmo["height"] / 2
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx - 60, cy - 40, steps=5)
    page.mouse.up()
    moved = state(page)["lights"][0]["position"]
    assert moved[0] < 0.5 and moved[1] > 0.0 and moved[2] == pytest.approx(2.0)   # in the view plane
    assert float(drawer(page).locator('[data-path="lights.0.position.0"][data-role="number"]').input_value()) == \
        pytest.approx(moved[0], abs=1e-4)
    # a spot's aim handle turns its direction
    drawer(page).select_option('select[data-path="lights.0.type"]', "spot")
    page.locator("#view").scroll_into_view_if_needed()
    aim = page.locator('.gizmo[data-light="0"][data-role="aim"]').bounding_box()
    before = state(page)["lights"][0]["direction"]
    page.mouse.move(aim["x"] + aim["width"] / 2, aim["y"] + aim["height"] / 2)
    page.mouse.down()
    page.mouse.move(aim["x"] + 50, aim["y"] + 30, steps=5)
    page.mouse.up()
    assert state(page)["lights"][0]["direction"] != before


def test_camera_orbits_zooms_and_resets(browser, page):
    box = page.locator("#view").bounding_box()
    eye0 = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + 100, box["y"] + 100)
    page.mouse.down()
    page.mouse.move(box["x"] + 200, box["y"] + 140, steps=5)
    page.mouse.up()
    eye1 = state(page)["camera"]["eye"]
    assert eye1 != eye0 and math.dist(eye1, [0, 0, 0]) == pytest.approx(math.dist(eye0, [0, 0, 0]))
    page.mouse.move(box["x"] + 300, box["y"] + 200)
    page.mouse.wheel(0, 400)
    page.wait_for_timeout(100)
    assert math.dist(state(page)["camera"]["eye"], [0, 0, 0]) > math.dist(eye1, [0, 0, 0])
    page.click("#reset-camera")
    assert state(page)["camera"]["eye"] == eye0


def test_plots_follow_the_controls(browser, page):
    open_all_groups(page)
    drawer(page).select_option('select[data-path="lights.0.type"]', "spot")
    paths = lambda: page.locator("#plots-figures path.series.main").evaluate_all("ps => ps.map(p => p.getAttribute('d'))")
    before = paths()
    set_number(page, "lights.0.attenuation.2", 0.5)
    after = paths()
    assert after[0] != before[0] and after[1:] == before[1:]
    set_number(page, "lights.0.cutoff", 30)
    assert paths()[1] != after[1]
    set_number(page, "material.shininess", 50)
    assert paths()[2] != after[2]
    assert page.locator("#plots-figures path.series.physical").count() == 1     # 1/d^2 beside it



def test_the_plots_show_only_what_the_light_has(page):
    """A directional light showed an attenuation curve and a spot curve, which it has neither of:
    its plots say so instead; a point light has the attenuation curve and no spot curve; a spot both."""
    plot = lambda name: page.locator(f"#plots-figures [data-plot={name}] svg").count()
    note = lambda name: page.locator(f"#plots-figures [data-plot={name}].plot-note")
    for kind, att, spot in [("directional", 0, 0), ("point", 1, 0), ("spot", 1, 1), ("directional", 0, 0)]:
        drawer(page).select_option('select[data-path="lights.0.type"]', kind)
        assert (plot("attenuation"), plot("spot"), plot("lobe")) == (att, spot, 1), kind
        assert note("attenuation").count() == 1 - att and note("spot").count() == 1 - spot, kind
    assert "direzionale" in note("attenuation").inner_text() and "spot" in note("spot").inner_text()


def test_the_plots_are_redrawn_only_when_what_they_show_changes(page):
    """While the animation turns the default directional light nothing the plots show changes (no
    distance, no cone, the same lobe), yet they were built anew ten times a second: each a repaint of
    the side column that a software renderer's frames wait for. What they show changed, they follow."""
    assert state(page)["lights"][0]["type"] == "directional"
    page.evaluate("""() => { window.plotsBuilt = 0;
      new MutationObserver(() => window.plotsBuilt++).observe(document.querySelector('#plots-figures'), { childList: true }); }""")
    page.locator("#view").focus()
    page.keyboard.press("p")                              # the light turns about the object
    page.wait_for_function("window.lightingExplorer.scene.lights[0].direction.join() !== "
                           f"{json.dumps(','.join(map(str, state(page)['lights'][0]['direction'])))}")
    page.wait_for_timeout(1200)                           # a dozen paced updates of the panels
    page.keyboard.press("p")
    page.wait_for_timeout(300)                            # the catch-up at the stop
    assert page.evaluate("window.plotsBuilt") == 0
    lobe = page.locator("#plots-figures [data-plot=lobe] path.series.main").get_attribute("d")
    open_all_groups(page)
    set_number(page, "material.shininess", 50)
    page.wait_for_function("window.plotsBuilt > 0")
    assert page.locator("#plots-figures [data-plot=lobe] path.series.main").get_attribute("d") != lobe


def test_the_status_line_is_written_only_when_its_words_change(page):
    """The animation's turning light changes the scene at every frame and the status line's words
    not at all (the shape, the shading, the lights' types): it was written anew ten times a second,
    each a repaint over the view."""
    page.evaluate("""() => { window.statusWritten = 0;
      new MutationObserver(() => window.statusWritten++).observe(document.querySelector('#status'), { childList: true, characterData: true, subtree: true }); }""")
    words = page.locator("#status").text_content()
    page.locator("#view").focus()
    page.keyboard.press("p")
    page.wait_for_timeout(1200)
    page.keyboard.press("p")
    page.wait_for_timeout(300)
    assert page.locator("#status").text_content() == words
    assert page.evaluate("window.statusWritten") == 0

@pytest.mark.parametrize("rays, tilt", [(12, 0), (12, 60), (20, 45), (40, 80)])
def test_tennis_balls_follow_the_cosine_law(browser, kept_page, rays, tilt):
    page = kept_page()                       # one page for the run: each case sets both inputs it reads
    page.locator("#tennis-n").fill(str(rays))
    page.locator("#tennis-tilt").fill(str(tilt))
    got = page.evaluate("window.lightingExplorer.tennis")
    x = (np.arange(rays) + 0.5) / rays - 0.5
    expected_hits = int((np.abs(x) <= 0.5 * math.cos(math.radians(tilt)) + 1e-12).sum())
    assert got["received"] == expected_hits
    assert abs(got["received"] - rays * math.cos(math.radians(tilt))) <= 1
    assert got["expected"] == pytest.approx(rays * math.cos(math.radians(tilt)))


def test_export_import_and_save_image(browser, page, tmp_path):
    set_through_controls(page, load_scene(SCENES / "light-spot.json"))
    with page.expect_download() as d:
        drawer(page).click("#export-scene")
    exported = tmp_path / "exported.json"
    d.value.save_as(exported)
    again = load_scene(exported)          # the same format as web/scenes/, valid for build.py
    original = load_scene(SCENES / "light-spot.json")
    for key in ("camera", "mesh", "transform", "lights", "shading", "specular_model", "terms", "global_ambient"):
        assert again[key] == original[key], key
    with page.expect_download() as d:
        drawer(page).click("#save-image")
    png = tmp_path / "image.png"
    d.value.save_as(png)
    assert read_png(png).shape[:2] == (256, 256)
    # import a scene file with one mistake: the message names it, the rest is taken
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"material": {"preset": "Gold"}, "lights": [{"type": "spot", "cutoff": 95}]}))
    drawer(page).set_input_files("#import-scene", str(bad))
    page.wait_for_function("window.lightingExplorer.messages.length > 0")
    # in the page's language (Italian): the words the reference gives the same structured error
    error = {"path": ["lights", 0, "cutoff"], "code": "out_of_range", "value": 95,
             "allowed": {"kind": "number", "min": 0, "max": 90, "also": [180]}}
    assert f"bad.json: {format_error(error, 'it')}" in page.locator("#messages").text_content()
    s = state(page)
    assert s["material"]["preset"] == "Gold" and s["lights"][0]["type"] == "spot" and s["lights"][0]["cutoff"] == 180


BAD_STATES = [   # the messages are in the page's language (Italian unless the link says lang=en)
    ("#s={not json&lang=en", "URL: not valid JSON ("),
    ("#s={not json", "URL: JSON non valido ("),
    ('#s={"lights":[{"cutoff":95,"diffuse":[1,0,0]}]}&lang=en', "URL: lights[0].cutoff: 95 is out of range"),
    ('#s={"lights":[{"cutoff":95,"diffuse":[1,0,0]}]}', "URL: lights[0].cutoff: 95 è fuori dall'intervallo; ammesso: un numero in [0, 90], oppure esattamente 180"),
    ('#s={"material":{"shininess":-3}}&view=sideways&lang=en', "URL: material.shininess: -3 is out of range"),
    ('#s={"<img src=x onerror=window.hacked=1>":1}&lang=en', "URL: <img src=x onerror=window.hacked=1>: unknown key"),
    ("#view=sideways&lang=en", "URL: view=sideways is not allowed; allowed: single, split, terms, shininess"),
    ("#view=sideways", "URL: view=sideways non è ammesso; ammessi: single, split, terms, shininess"),
]


@pytest.mark.parametrize("fragment, message", BAD_STATES, ids=[m for _, m in BAD_STATES])
def test_bad_url_state_says_what_and_keeps_the_rest(browser, fragment, message):
    browser.console_errors.clear()
    page = browser.page
    page.goto("about:blank")
    page.goto(browser.url + "index.html" + fragment)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    shown = page.locator("#messages .msg.error").all_text_contents()
    assert any(message in m for m in shown), shown
    assert page.locator("[onerror], img[src=x]").count() == 0 and page.evaluate("window.hacked") is None
    assert (browser.pixels()[..., 3] == 255).mean() > 0.05          # never a blank canvas
    if "diffuse" in fragment:
        assert state(page)["lights"][0]["diffuse"] == [1, 0, 0]    # what was valid is kept
    assert browser.console_errors == []


def test_no_webgl2_gives_a_clear_message(browser):
    context = browser.new_context()
    context.add_init_script("""(() => { const get = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (kind, ...a) { return kind === 'webgl2' ? null : get.call(this, kind, ...a); }; })()""")
    page = context.new_page()
    page.goto(browser.url + "index.html")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert page.locator("#fatal").is_visible()
    assert "WebGL2" in page.locator("#fatal").text_content()
    assert not page.locator("main.layout").is_visible()
    context.close()


def test_context_lost_and_restored_keeps_the_state(browser):
    browser.console_errors.clear()
    browser.open("several-lights.json")
    page = browser.page
    before, scene = browser.pixels(), state(page)
    page.evaluate("window.__lose = window.lightingExplorer.renderer.gl.getExtension('WEBGL_lose_context'); window.__lose.loseContext()")
    page.wait_for_timeout(200)
    page.evaluate("window.__lose.restoreContext()")
    page.wait_for_function("window.lightingExplorer.restored === 1")
    page.wait_for_timeout(200)
    assert state(page) == scene
    assert np.array_equal(browser.pixels(), before)
    assert browser.console_errors == []


def test_keyboard_shortcuts_and_help(browser, page):
    page.keyboard.press("s")
    assert state(page)["terms"]["specular"] is False
    page.keyboard.press("v")
    assert state(page)["shading"] == "vertex"
    page.keyboard.press("n")
    assert state(page)["specular_model"] == "phong"
    page.keyboard.press("m")
    assert state(page)["mesh"]["shape"] == "plane"
    if page.evaluate("window.lightingExplorer.step"):      # in a lesson the digits are a step's number (ui/keys.js)
        page.click("#lesson-exit")
        page.evaluate("document.activeElement && document.activeElement.blur()")
    page.keyboard.press("2")
    assert page.locator("#view-mode").input_value() == "split"
    page.keyboard.press("g")
    assert page.evaluate("document.body.classList.contains('large')")
    page.keyboard.press("h")
    assert page.locator("#help").is_visible()
    assert page.locator("#shortcut-list dt").count() >= 15
    page.keyboard.press("Escape")
    assert not page.locator("#help").is_visible()
    page.keyboard.press("l")
    assert page.locator("#controls").text_content().count("diffuse reflection") >= 1


def test_languages_use_the_lecture_words(browser, page):
    text = page.locator("body").text_content()
    for word in ("ambiente", "riflessione diffusa", "riflessione speculare", "emissione"):
        assert word in text
    drawer(page).select_option("#language", "en")
    text = page.locator("body").text_content()
    for word in ("ambient", "diffuse reflection", "specular reflection", "emission", "Lighting Explorer"):
        assert word in text
    assert page.evaluate("document.documentElement.lang") == "en"


def test_frame_time_and_presenting(browser, page):
    # a GPU timer's answer arrives a frame or more later: the readout shows it within a second
    page.wait_for_function("document.querySelector('#frame-time').dataset.ms > 0", timeout=5000)
    assert page.locator("#frame-time").text_content().split(":")[1].strip().split(" ")[0].replace(".", "").isdigit()
    page.click("#large-text")
    assert page.evaluate("document.body.classList.contains('large')")
    page.click("#fullscreen")
    page.wait_for_timeout(200)
    page.click("#help-button")
    assert page.locator("#help").is_visible()
    page.click("#help-close")


@pytest.mark.parametrize("width, height", [(1280, 720), (390, 844)])
def test_layout_from_projector_to_phone(browser, width, height):
    browser.console_errors.clear()
    page = browser.page
    page.set_viewport_size({"width": width, "height": height})
    browser.open()
    page.wait_for_timeout(200)
    assert page.evaluate("document.documentElement.scrollWidth") <= width
    view = page.locator("#view").bounding_box()
    assert view["width"] > 0.6 * min(width, 900) and view["x"] >= 0 and view["x"] + view["width"] <= width
    controls = drawer(page).locator("#controls").bounding_box()        # the controls, in their drawer
    # on a phone the drawer is a sheet as wide as the screen; from 1280 px it is a third column beside
    # the step's card (layout.css: at least 13rem), as narrow as leaves the view 55 % of the screen (issue 18)
    assert controls["width"] > (180 if width >= 1280 else 250) and controls["x"] + controls["width"] <= width
    if width >= 1280:
        view = page.locator("#view").bounding_box()
        assert view["width"] * view["height"] >= 0.55 * width * height, view
    shots = OUTPUT / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(shots / f"explorer-{width}x{height}.png"), full_page=True)
    assert browser.console_errors == []


def test_screenshot_for_a_person(browser):
    """The whole page, controls and view, with a probed pixel: output/screenshots/explorer.png."""
    browser.console_errors.clear()
    page = browser.page
    page.set_viewport_size({"width": 1440, "height": 1100})
    page.goto(browser.url + "index.html?scene=scenes/shape-teapot.json#lang=en&res=fit")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.42, box["y"] + box["height"] * 0.5)
    page.wait_for_timeout(200)
    shots = OUTPUT / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(shots / "explorer.png"), full_page=True)
    shot = np.asarray(Image.open(shots / "explorer.png").convert("RGB")).astype(int)
    # the whole page: as wide as the window, as tall as the document
    assert shot.shape[:2] == (page.evaluate("document.documentElement.scrollHeight"), 1440)
    # the probed pixel is on the teapot, and its numbers are on the page, the pixel's colour among them
    probe = page.evaluate("window.lightingExplorer.probe")
    assert probe is not None and page.locator("#probe-values").is_visible()
    assert "(" + ", ".join(str(v) for v in probe["pixel8"]) + ")" in page.locator("#probe-values").text_content()
    # the view in the picture is the page's own drawing of the teapot: where the canvas covers a
    # pixel, the screenshot shows its colour there (but for the probe's arrows and labels over it)
    canvas = browser.pixels()
    x, y = round(box["x"]), round(box["y"])
    assert canvas.shape[:2] == (round(box["height"]), round(box["width"]))
    covered = canvas[..., 3] == 255
    assert covered.mean() > 0.1                                   # the teapot fills part of the view
    seen = shot[y:y + canvas.shape[0], x:x + canvas.shape[1]]
    same = np.abs(seen - canvas[..., :3].astype(int)).max(axis=2) <= 2
    assert same[covered].mean() > 0.9, same[covered].mean()
    # and the drawn picture is not all one colour: a lit, shaded teapot
    assert len(np.unique(canvas[covered][:, :3] // 16, axis=0)) > 20
    assert browser.console_errors == []


def test_auto_measures_here_and_chooses(browser, page):
    drawer(page).select_option("#resolution", "scene")
    page.click("#drawer-close")                      # the drawer lies over the speed panel
    page.click("#auto")
    page.wait_for_function("window.lightingExplorer.auto !== undefined", timeout=120000)
    auto = page.evaluate("window.lightingExplorer.auto")
    text = page.locator("#speed-result").text_content()
    assert auto["best"] is not None and auto["best"]["meets"]
    method = {"fragment": "per fragment", "vertex": "per vertice (Gouraud)",
              "flat": "piatta (una volta per triangolo)"}[auto["best"]["shading"]]   # in Italian
    assert f"{method} al dettaglio {auto['best']['detail']}:" in text and " ms" in text
    s = state(page)
    assert s["shading"] == auto["best"]["shading"] and s["mesh"]["detail"] == auto["best"]["detail"]
    assert page.locator("#speed-table tr").count() == 1 + len(SHAPES[s["mesh"]["shape"]]["study_details"])


def test_pitfall_menu_switches_the_naive_variant(browser):
    browser.console_errors.clear()
    browser.open("non-uniform-scale.json")
    page = browser.page
    correct = browser.pixels()
    drawer(page).select_option("#pitfall", "model-normals")     # its own scene, pitfall | correct
    page.wait_for_function("document.querySelector('#pitfall-line').dataset.changed !== undefined")
    naive = browser.pixels().astype(int)
    half = naive.shape[1] // 2
    assert (np.abs(naive[:, :half] - naive[:, half:2 * half]).max(-1) > 10).sum() > 500
    assert "pit=model-normals" in page.evaluate("location.hash")
    drawer(page).select_option("#pitfall", "")
    assert np.array_equal(browser.pixels(), correct)
    assert browser.console_errors == []


def test_a_device_without_highp_is_warned(browser):
    context = browser.new_context()
    context.add_init_script("""(() => { const f = WebGL2RenderingContext.prototype.getShaderPrecisionFormat;
        WebGL2RenderingContext.prototype.getShaderPrecisionFormat = function (shader, kind) {
            const r = f.call(this, shader, kind);
            return kind === this.HIGH_FLOAT && shader === this.FRAGMENT_SHADER ? { precision: 0, rangeMin: 0, rangeMax: 0 } : r; }; })()""")
    page = context.new_page()
    page.goto(browser.url + "index.html#lang=en")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert "no highp precision" in page.locator("#messages").text_content()
    context.close()


def test_a_typed_hash_wins_over_the_pages_own_write_due_at_that_moment(browser, page):
    """The page writes its state into the URL 50 ms after a change. A hash typed just then, with
    that write landing between the typing and the hashchange event, was lost (the address bar
    already held the page's state again; found by tests/test_fuzz.py on a clean clone). The write
    is made here as the page makes it, right after the typing."""
    page.keyboard.press("s")                                  # a change: the page's write is due
    stale = page.evaluate("location.href")
    typed = {"material": {"shininess": 77}}
    page.evaluate("""([h, stale]) => { location.hash = h; history.replaceState(null, '', stale); }""",
                  ["#s=" + json.dumps(typed).replace(" ", "") + "&lang=en", stale])
    page.wait_for_function("window.lightingExplorer.scene.material.shininess === 77", timeout=5000)
    assert page.evaluate("window.lightingExplorer.ui.lang") == "en"


@pytest.mark.parametrize("tilt", [0, 45, 90, 150])
def test_the_tennis_patch_stays_in_its_figure_and_the_tilt_shows_its_angle(browser, kept_page, tilt):
    """Defect 8: at a steep tilt the patch ran out of the figure over its caption."""
    page = kept_page("?scene=scenes/all-terms.json#lang=en")     # open_en's page, one for the run of tilts
    open_all_groups(page)
    page.locator("#tennis-tilt").fill(str(tilt))
    assert page.locator("#tennis-tilt-value").inner_text() == f"{tilt}°"
    fig = page.locator("#tennis-figure svg")
    inside = fig.evaluate("""svg => {
        const box = svg.viewBox.baseVal;   // the readout under the figure, as the page's text
        return [...svg.querySelectorAll('line.patch, circle, line.ray, [data-vector] *, [data-label], [data-arc]')].every((e) => {
          const b = e.getBBox();
          return b.x >= box.x && b.y >= box.y && b.x + b.width <= box.x + box.width
            && b.y + b.height <= box.y + box.height;
        });
    }""")
    assert inside
    assert f"θ = {tilt}°" in page.locator("#tennis-figure .tennis-readout").inner_text()
