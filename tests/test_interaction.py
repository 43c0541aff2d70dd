"""Ready for a real class (issue 8), the interaction: undo / redo, the animation of the light or
the object, touch (orbit, pinch, tap), reset scene, and each shape opening with a camera and a
light that show it (defect 5). Everything through the page's real controls: keys, buttons, the
mouse, touch events sent as a touch screen sends them."""
import json
import math
from pathlib import Path

import numpy as np
import pytest

from conftest import drawer, open_all_groups
from helpers import clicker_next, next_step, open_at, pixels, state

DEFAULT = "#s=%7B%7D&lang=en"     # the default scene (validate({})), outside the lesson


def open_blurred(page, hash_=DEFAULT):
    """open_at (tests/helpers.py), with nothing focused: a key goes to the page's shortcuts."""
    open_at(page, hash_.lstrip("#"))
    page.evaluate("document.activeElement && document.activeElement.blur()")
    return page


def steps(page):
    return page.evaluate("window.lightingExplorer.history")


def drag_view(page, dx, dy, moves=8):
    box = page.locator("#view").bounding_box()     # beside the object and the light's handle
    x, y = box["x"] + box["width"] * 0.2, box["y"] + box["height"] * 0.8
    page.mouse.move(x, y)
    page.mouse.down()
    for i in range(1, moves + 1):
        page.mouse.move(x + dx * i / moves, y + dy * i / moves)
    page.mouse.up()


# ---------------------------------------------------------------------------------------------
# Undo / redo

@pytest.mark.opens_page
def test_one_drag_of_the_camera_is_one_step_undone_and_redone_by_keys_and_buttons(browser, page):
    open_blurred(page)
    before = state(page)
    drag_view(page, 120, 40)
    after = state(page)
    assert after["camera"]["eye"] != before["camera"]["eye"]
    assert steps(page) == {"undo": 1, "redo": 0}          # eight moves of the pointer, one step
    page.keyboard.press("Control+z")
    assert state(page) == before
    page.keyboard.press("Control+Shift+z")
    assert state(page) == after
    page.keyboard.press("Control+z")
    page.keyboard.press("Control+y")
    assert state(page) == after
    assert page.locator("#redo").is_disabled()
    drawer(page).click("#undo")
    assert state(page) == before and page.locator("#undo").is_disabled()
    page.click("#redo")
    assert state(page) == after


@pytest.mark.opens_page
def test_one_slider_movement_is_one_step_and_a_new_edit_drops_the_redo(browser, page):
    open_blurred(page)
    open_all_groups(page)
    before = state(page)
    slider = page.locator('[data-path="camera.fov_y"][data-role="slider"]')
    slider.scroll_into_view_if_needed()
    box = slider.bounding_box()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + box["width"] * 0.2, y)
    page.mouse.down()
    for i in range(1, 9):
        page.mouse.move(box["x"] + box["width"] * (0.2 + 0.07 * i), y)
    page.mouse.up()
    moved = state(page)
    assert moved["camera"]["fov_y"] != before["camera"]["fov_y"]
    assert steps(page)["undo"] == 1
    page.keyboard.press("Control+z")
    assert state(page) == before
    page.locator('input[data-path="terms.ambient"]').uncheck()    # a new edit: nothing left to redo
    assert steps(page) == {"undo": 1, "redo": 0}
    assert page.locator("#redo").is_disabled()


@pytest.mark.opens_page
def test_ctrl_z_in_a_number_box_is_the_box_s_own(browser, page):
    open_blurred(page)
    page.keyboard.press("a")
    assert state(page)["terms"]["ambient"] is False
    open_all_groups(page)
    page.locator('[data-path="camera.fov_y"][data-role="number"]').focus()
    page.keyboard.press("Control+z")
    assert state(page)["terms"]["ambient"] is False and steps(page)["undo"] == 1
    page.locator('[data-path="camera.fov_y"][data-role="number"]').blur()
    page.keyboard.press("Escape")                                  # the drawer closed; the focus on its button
    page.keyboard.press("Control+z")
    assert state(page)["terms"]["ambient"] is True


@pytest.mark.opens_page
def test_the_history_is_bounded(browser, page):
    open_blurred(page)
    for i in range(110):
        page.keyboard.press("a" if i % 2 else "d")    # two paths in turn: each press is a step
    assert steps(page)["undo"] == 100
    for _ in range(100):
        page.keyboard.press("Control+z")
    assert steps(page) == {"undo": 0, "redo": 100}
    # 110 toggles, the last 100 undone: the first 10 remain, 5 of each term: both off
    assert state(page)["terms"]["ambient"] is False and state(page)["terms"]["diffuse"] is False
    page.keyboard.press("Control+z")                   # the oldest 10 were dropped: nothing further back
    assert state(page)["terms"]["ambient"] is False


# ---------------------------------------------------------------------------------------------
# Animation

# The light's direction and the object's turn, sampled in animation frames just after the
# animation's own tick (its callback was registered first for each frame, so it has already run), with
# that frame's timestamp: the same clock the animation turns by. A busy machine gives fewer, longer
# frames, not a wrong rate (view/animation.js turns by speed times each frame's interval, up to 1 s).
ANGLE_IN_FRAMES = """(frames) => new Promise((done) => {
  const out = [];
  const sample = (time) => {
    const s = window.lightingExplorer.scene, d = s.lights[0].direction;
    out.push([time, Math.atan2(d[0], d[2]) * 180 / Math.PI, s.transform.rotate[1]]);
    if (out.length > frames) done(out); else requestAnimationFrame(sample);
  };
  requestAnimationFrame(() => requestAnimationFrame(sample));
})"""


def angle_rate(page, which, frames=20):
    """Degrees per second of the light's direction (which=1) or the object's rotate[1] (which=2),
    over `frames` animation frames, by the frames' own timestamps."""
    samples = page.evaluate(ANGLE_IN_FRAMES, frames)
    turned = sum((b[which] - a[which] + 540) % 360 - 180 for a, b in zip(samples, samples[1:]))
    # A frame longer than the animation's cap turns by the cap (MAX_STEP_S, view/animation.js: a
    # hidden tab's pause); on a busy machine SwiftShader's frames can reach it.
    cap = page.evaluate("import('./js/view/animation.js').then((m) => m.MAX_STEP_S)")
    seconds = sum(min((b[0] - a[0]) / 1000, cap) for a, b in zip(samples, samples[1:]))
    return turned / seconds


def test_p_turns_the_light_and_p_again_stops_it_in_one_step_and_the_url_waits(browser, page):
    open_blurred(page)
    page.wait_for_timeout(100)                  # the URL of the opening written
    url, before, first = page.evaluate("window.lightingExplorer.url"), state(page), pixels(page)
    page.keyboard.press("p")
    page.wait_for_function("window.lightingExplorer.scene.lights[0].direction[0] < -0.2")
    assert page.evaluate("window.lightingExplorer.ui.playing") is True
    assert page.evaluate("window.lightingExplorer.url") == url          # no URL written while it plays
    assert not np.array_equal(pixels(page), first)
    page.keyboard.press("p")
    still = state(page)
    page.wait_for_timeout(300)
    assert state(page) == still and still["lights"][0]["direction"] != before["lights"][0]["direction"]
    assert still["lights"][0]["direction"][1] == before["lights"][0]["direction"][1]    # about the vertical
    page.wait_for_function(f"window.lightingExplorer.url !== {json.dumps(url)}")    # written once paused
    assert json.dumps(still["lights"][0]["direction"][0])[:6] in page.evaluate("decodeURIComponent(location.hash)")
    assert steps(page)["undo"] == 1
    page.keyboard.press("Control+z")
    assert state(page) == before


@pytest.mark.opens_page
def test_the_speed_control_sets_the_rate_and_the_object_can_turn_instead(browser, page):
    open_blurred(page)
    drawer(page)
    page.locator("#turn-speed").fill("20")
    page.click("#play")
    page.wait_for_function("window.lightingExplorer.scene.lights[0].direction[0] !== 0")
    slow = angle_rate(page, 1)
    page.locator("#turn-speed").fill("80")
    fast = angle_rate(page, 1)
    print(f"light: {slow:.2f} and {fast:.2f} degrees/s at speeds 20 and 80")
    assert abs(abs(slow) - 20) < 0.2 and abs(abs(fast) - 80) < 0.8      # the setting's degrees per second, within 1 %
    page.select_option("#turn", "object")
    lights = state(page)["lights"]
    turned = angle_rate(page, 2)
    assert state(page)["lights"] == lights and turned != 0
    page.click("#play")
    assert page.get_attribute("#play", "aria-pressed") == "false"


@pytest.mark.opens_page
def test_a_lesson_step_stops_the_animation(browser, page):
    open_blurred(page, "#step=1&lang=en")
    page.keyboard.press("p")
    page.wait_for_function("window.lightingExplorer.ui.playing && window.lightingExplorer.history.undo === 1")
    next_step(page)
    assert page.evaluate("window.lightingExplorer.ui.playing") is False
    still = state(page)
    page.wait_for_timeout(300)
    assert state(page) == still


# ---------------------------------------------------------------------------------------------
# Touch

def touch(cdp, kind, points):
    cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": [
        {"x": x, "y": y, "id": i, "radiusX": 4, "radiusY": 4, "force": 1} for i, (x, y) in enumerate(points)]})


def distance(page):
    c = state(page)["camera"]
    return math.dist(c["eye"], c["target"])


def test_one_finger_orbits_two_fingers_pinch_a_tap_probes(browser):
    context = browser.new_context(has_touch=True, viewport={"width": 1280, "height": 720})
    try:
        page = context.new_page()
        errors = []
        page.on("console", lambda m: m.type == "error" and errors.append(m.text))
        page.on("pageerror", lambda e: errors.append(str(e)))
        open_blurred(page)
        cdp = context.new_cdp_session(page)
        box = page.locator("#view").bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] * 0.8
        eye = state(page)["camera"]["eye"]
        ox, oy = box["x"] + box["width"] * 0.2, box["y"] + box["height"] * 0.8     # beside the light's handle
        touch(cdp, "touchStart", [(ox, oy)])
        for i in range(1, 9):
            touch(cdp, "touchMove", [(ox + 15 * i, oy)])
        touch(cdp, "touchEnd", [])
        assert state(page)["camera"]["eye"] != eye and page.evaluate("window.lightingExplorer.probe") is None
        assert steps(page)["undo"] == 1                          # one drag, one step
        r = distance(page)
        touch(cdp, "touchStart", [(cx - 30, cy), (cx + 30, cy)])
        for i in range(1, 9):
            touch(cdp, "touchMove", [(cx - 30 - 2.5 * i, cy), (cx + 30 + 2.5 * i, cy)])
        touch(cdp, "touchEnd", [])
        closer = distance(page)
        assert closer < r * 0.8, (r, closer)                      # fingers 60 -> 100 px apart: closer
        for _ in range(3):                                        # and never into the object
            touch(cdp, "touchStart", [(cx - 10, cy), (cx + 10, cy)])
            for i in range(1, 9):
                touch(cdp, "touchMove", [(cx - 10 - 40 * i, cy), (cx + 10 + 40 * i, cy)])
            touch(cdp, "touchEnd", [])
        assert 1.0 < distance(page) < closer
        tx, ty = box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.55    # on the sphere, now close
        touch(cdp, "touchStart", [(tx, ty)])
        touch(cdp, "touchEnd", [])
        page.wait_for_function("window.lightingExplorer.probe !== null")
        assert errors == []
    finally:
        context.close()


# ---------------------------------------------------------------------------------------------
# Reset scene

@pytest.mark.opens_page
def test_reset_scene_goes_back_to_the_scene_opened_and_is_undoable(browser, page):
    open_blurred(page, "#step=1&lang=en")
    next_step(page)
    opened = state(page)
    page.keyboard.press("d")
    drag_view(page, 80, 0)
    edited = state(page)
    assert edited != opened
    drawer(page).click("#reset-scene")
    assert state(page) == opened
    page.keyboard.press("Control+z")
    assert state(page) == edited


@pytest.mark.opens_page
def test_undo_stays_inside_a_lesson_step(browser, page):
    """Undo gave back the step before's scene under the next step's card (the caption of one step
    over another's scene). A step change is the clicker's, not an edit: undo and redo work within
    a step, and a new step starts with nothing to undo (PageUp goes back)."""
    open_blurred(page, "#step=4&lang=en")
    page.keyboard.press("s")                     # an edit in step 4
    assert steps(page)["undo"] == 1
    clicker_next(page)
    assert page.evaluate("window.lightingExplorer.step") == 5
    opened = state(page)
    assert steps(page) == {"undo": 0, "redo": 0} and page.locator("#undo").is_disabled()
    page.keyboard.press("Control+z")             # nothing of step 4 comes back under step 5's card
    assert state(page) == opened and page.evaluate("window.lightingExplorer.step") == 5
    page.keyboard.press("d")                     # an edit in step 5, undone and redone within it
    edited = state(page)
    page.keyboard.press("Control+z")
    assert state(page) == opened
    page.keyboard.press("Control+Shift+z")
    assert state(page) == edited
    page.click("#lesson-prev")                   # the buttons step as the clicker does
    assert page.evaluate("window.lightingExplorer.step") == 4 and steps(page) == {"undo": 0, "redo": 0}


# ---------------------------------------------------------------------------------------------
# Defect 5: a shape picked opens with a camera and a light that show it

def brightness_levels(rgb, background):
    """The object's pixels (those not the background), their share of the view, their luminance,
    and how many bands of 24 levels hold at least 3 % of them."""
    obj = np.any(rgb[..., :3] != np.array(background) * 255, axis=-1)
    lum = (rgb[..., :3][obj] @ np.array([0.2126, 0.7152, 0.0722]))
    hist = np.bincount((lum // 24).astype(int), minlength=11)
    return obj.mean(), lum, int((hist >= 0.03 * obj.sum()).sum())


@pytest.mark.parametrize("shape", ["plane", "cube", "torus", "teapot", "sphere"])
@pytest.mark.opens_page
def test_each_shape_picked_shows_its_faces_lit(browser, page, shape):
    open_blurred(page)
    drawer(page).select_option('select[data-path="mesh.shape"]', "teapot" if shape == "sphere" else shape)
    if shape == "sphere":
        page.select_option('select[data-path="mesh.shape"]', "sphere")
    rgb = pixels(page)
    share, lum, levels = brightness_levels(rgb, state(page)["image"]["background"])
    print(f"{shape}: {100 * share:.1f} % of the view, {levels} brightness bands, mean {lum.mean():.0f}/255")
    assert share > 0.08, share
    if shape == "plane":     # flat under a directional light: one level by Lambert's law, and lit
        assert lum.mean() > 60
    else:                    # the faces turned to the light differ
        assert levels >= 3, levels


def test_n_switches_phong_and_blinn_phong(page):
    model = state(page)["specular_model"]
    page.keyboard.press("n")
    assert state(page)["specular_model"] == ({"phong": "blinn-phong", "blinn-phong": "phong"}[model])
    page.keyboard.press("n")
    assert state(page)["specular_model"] == model


def test_the_help_lists_the_new_keys_in_both_languages(page):
    page.keyboard.press("h")
    def entries():
        """{keys: their meanings joined}: the same keys may act in two places (the lesson, its overview)."""
        out = {}
        for k, v in zip(page.locator("#shortcut-list dt").all_inner_texts(), page.locator("#shortcut-list dd").all_inner_texts()):
            out[k] = f"{out[k]} | {v}" if k in out else v
        return out
    it = entries()
    assert "Phong" in it["n"] and "b" not in it
    assert "nero" in it["b, ."]
    assert "lezione" in it["PageDown / PageUp"]
    assert it["clic sull'oggetto"] == "ispeziona il pixel"
    assert it["v"] == "per fragment / per vertice / piatta"
    page.keyboard.press("l")
    en = entries()
    assert "black" in en["b, ."] and "lesson step" in en["PageDown / PageUp"]
    assert en["click the object"] == "probe the pixel"


def open_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") != "true":
        page.click("#drawer-button")
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def close_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-close")


def set_number(page, key, value):
    box = page.locator(f'[data-path="{key}"][data-role="number"]')
    box.fill(str(value))
    box.blur()


def test_handles_stay_inside_the_view_and_a_click_on_one_probes(browser, page):
    view = page.locator("#view").bounding_box()
    open_drawer(page)
    page.select_option('select[data-path="lights.0.type"]', "point")
    for position in ([0, 0, 3.5], [6, 6, 1], [-20, 0, 0]):       # in front, off the top right, far off
        for axis, v in enumerate(position):
            set_number(page, f"lights.0.position.{axis}", v)
        for g in page.locator(".gizmo").all():
            b = g.bounding_box()
            cx, cy = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
            assert view["x"] <= cx <= view["x"] + view["width"] and view["y"] <= cy <= view["y"] + view["height"]
    close_drawer(page)
    page.select_option("#view-mode", "single")
    open_drawer(page)
    for axis, v in enumerate([0.2, 0.1, 3.0]):                     # the handle over the sphere
        set_number(page, f"lights.0.position.{axis}", v)
    close_drawer(page)
    main = page.locator('.gizmo[data-light="0"][data-role="main"]')
    main.wait_for(state="visible")                                       # drawn anew after the edits (a busy machine: a frame later)
    handle = main.bounding_box()
    before = state(page)["lights"][0]["position"]
    page.mouse.click(handle["x"] + handle["width"] / 2, handle["y"] + handle["height"] / 2)
    page.wait_for_function("window.lightingExplorer.probe !== null", timeout=10000)   # the click probed (a busy machine: not within 100 ms)
    assert page.locator(".vector-label").count() >= 3
    assert state(page)["lights"][0]["position"] == before                 # and moved nothing
    page.keyboard.press("k")                                               # the switch hides them
    assert page.locator(".gizmo").count() == 0
    open_drawer(page)
    page.check("#show-handles")
    assert page.locator(".gizmo").count() >= 1


def test_the_wheel_scrolls_the_page_and_zooms_only_when_asked(browser):
    browser.console_errors.clear()
    page = browser.page
    page.set_viewport_size({"width": 390, "height": 844})              # a page that scrolls
    page.goto("about:blank")
    page.goto(browser.url + "index.html")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    box = page.locator("#view").bounding_box()
    eye = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, 300)
    page.wait_for_timeout(200)
    assert page.evaluate("scrollY") > 0                                 # the page scrolled
    assert state(page)["camera"]["eye"] == eye                          # and the camera stayed
    assert browser.console_errors == []


def test_where_the_page_does_not_scroll_the_wheel_zooms_and_a_click_draws_no_focus_ring(page):
    """At 1280x720 (nothing to scroll) the wheel over the view did nothing until the view had the
    focus, and clicking it to focus it set a probe and framed it in a thick outline (shown again at
    the clicker's next key). The wheel zooms there; the outline is the keyboard's alone (Tab)."""
    assert page.evaluate("document.scrollingElement.scrollHeight <= innerHeight")   # nothing to scroll
    box = page.locator("#view").bounding_box()
    eye0 = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, 400)
    page.wait_for_timeout(200)
    assert page.evaluate("document.activeElement.id") != "view"
    assert math.dist(state(page)["camera"]["eye"], [0, 0, 0]) > math.dist(eye0, [0, 0, 0])
    ring = lambda: page.evaluate("getComputedStyle(document.querySelector('#view')).outlineWidth")
    thin = ring()
    page.mouse.click(box["x"] + 10, box["y"] + 10)
    assert page.evaluate("document.activeElement.id") == "view" and ring() == thin
    page.keyboard.press("PageDown")                                     # the clicker, the view still focused
    assert page.evaluate("document.activeElement.id") == "view" and ring() == thin
    page.keyboard.press("Shift+Tab")
    page.keyboard.press("Tab")                                          # the keyboard's focus is shown
    assert page.evaluate("document.activeElement.id") == "view" and ring() != thin

def test_zooming_in_never_enters_the_object(browser, page):
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + 10, box["y"] + 10)                      # the view takes the focus
    assert page.evaluate("document.activeElement.id") == "view"
    eye0 = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    for _ in range(40):
        page.mouse.wheel(0, -600)
    page.wait_for_timeout(200)
    eye = state(page)["camera"]["eye"]
    assert math.dist(eye, [0, 0, 0]) < math.dist(eye0, [0, 0, 0])      # it did zoom
    assert math.dist(eye, [0, 0, 0]) > 1.0                              # the unit sphere's outside
    px = browser.pixels()
    assert (px[..., :3].max(-1) > 30).mean() > 0.5                      # a lit surface, not black
    page.keyboard.down("Control")                                       # Ctrl+wheel (a pinch) zooms too
    page.locator("#drawer-button").focus()
    page.mouse.wheel(0, 600)
    page.keyboard.up("Control")
    page.wait_for_timeout(100)
    assert math.dist(state(page)["camera"]["eye"], [0, 0, 0]) > math.dist(eye, [0, 0, 0])


def test_shortcuts_work_after_a_menu_or_a_slider_but_not_in_a_text_box(browser, page):
    page.locator("#view-mode").focus()                                   # a menu used by keyboard
    page.keyboard.press("ArrowDown")
    assert page.locator("#view-mode").input_value() == "split"
    assert page.evaluate("document.activeElement.id") == "view-mode"
    ambient = state(page)["terms"]["ambient"]
    page.keyboard.press("a")
    assert state(page)["terms"]["ambient"] != ambient
    assert page.locator("#view-mode").input_value() == "split"           # the menu did not jump
    open_drawer(page)
    slider = page.locator('[data-path="material.shininess"][data-role="slider"]')
    slider.focus()
    slider.press("ArrowRight")
    page.keyboard.press("v")
    assert state(page)["shading"] == "vertex"
    box = page.locator('[data-path="material.shininess"][data-role="number"]')
    box.focus()
    page.keyboard.press("v")                                             # a letter typed in a box
    assert state(page)["shading"] == "vertex"


# ---------------------------------------------------------------------------------------------
# The light's handle under the hand (issue 18): by mouse and by touch, along several paths, the
# handle's centre stays within 10 px of the pointer at every move, inside the view, 44x44 to touch

NEAR = 10          # px: the most the handle's centre may be from the pointer or the finger
HIT = 44           # px: the least the handle's hit box is wide and high (WCAG 2.5.5)
LIGHTS = {
    "directional": {"type": "directional", "direction": [-0.4, -0.5, -0.8]},
    "point": {"type": "point", "position": [0.8, 0.6, 2.0]},
}
MAIN = '.gizmo[data-light="0"][data-role="main"]'
# The handle's box once the page has drawn what the last event changed: [cx, cy, w, h] or None.
HANDLE_BOX = """(sel) => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(() => {
  const e = document.querySelector(sel); const b = e && e.getBoundingClientRect();
  done(b ? [b.x + b.width / 2, b.y + b.height / 2, b.width, b.height] : null);
})))"""


@pytest.fixture(scope="module")
def touch_page(browser):
    """One page of a touch screen (it takes the mouse too), at 1280x720, for the handle's drags."""
    context = browser.new_context(has_touch=True, viewport={"width": 1280, "height": 720})
    page = context.new_page()
    errors = []
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.on("pageerror", lambda e: errors.append(str(e)))
    yield page, context.new_cdp_session(page), errors
    context.close()


def handle_paths(view, start):
    """Three paths from the handle's centre `start`, [(x, y)] per move, inside the view: left and
    down, straight to the view's centre, and a circle from the handle towards the centre."""
    x0, y0, x1, y1 = view["x"] + 30, view["y"] + 30, view["x"] + view["width"] - 30, view["y"] + view["height"] - 30
    cx, cy = view["x"] + view["width"] / 2, view["y"] + view["height"] / 2
    sx, sy = start
    end = (min(max(sx - 160, x0), x1), min(max(sy + 130, y0), y1))
    left_down = [(sx + (end[0] - sx) * i / 16, sy + (end[1] - sy) * i / 16) for i in range(1, 17)]
    d = math.dist((sx, sy), (cx, cy))
    r, ux, uy = max(d / 2, 60), *(((cx - sx) / d, (cy - sy) / d) if d > 1 else (-1, 0))
    mx, my = sx + r * ux, sy + r * uy                           # a circle of at least 60 px, inwards
    a0 = math.atan2(sy - my, sx - mx)
    circle = [(mx + r * math.cos(a0 + 2 * math.pi * i / 32), my + r * math.sin(a0 + 2 * math.pi * i / 32)) for i in range(1, 33)]
    return {"left-down": left_down, "to-centre": [(sx + (cx - sx) * i / 16, sy + (cy - sy) * i / 16) for i in range(1, 17)],
            "circle": circle}


def drag_along(page, cdp, by, path_name):
    """Press the light's handle at its centre, move along the named path, let go; each move's
    [pointer, handle's centre, handle's box]."""
    view = page.locator("#view").bounding_box()
    b = page.evaluate(HANDLE_BOX, MAIN)
    assert b is not None, "no handle to grab"
    start = (b[0], b[1])
    path = handle_paths(view, start)[path_name]
    if by == "mouse":
        page.mouse.move(*start)
        page.mouse.down()
    else:
        touch(cdp, "touchStart", [start])
    seen = []
    for p in path:
        if by == "mouse":
            page.mouse.move(*p)
        else:
            touch(cdp, "touchMove", [p])
        seen.append((p, page.evaluate(HANDLE_BOX, MAIN)))
    if by == "mouse":
        page.mouse.up()
    else:
        touch(cdp, "touchEnd", [])
    return view, seen


@pytest.mark.parametrize("by", ["mouse", "touch"])
@pytest.mark.parametrize("kind", ["directional", "point"])
def test_the_handle_stays_under_the_pointer_along_every_path(browser, touch_page, by, kind):
    page, cdp, errors = touch_page
    scene = json.dumps({"lights": [LIGHTS[kind]]}, separators=(",", ":"))
    open_blurred(page, "#s=" + scene.replace('"', "%22") + "&lang=en")
    errors.clear()
    before = state(page)["lights"][0]
    for name in ("left-down", "circle", "to-centre"):
        view, seen = drag_along(page, cdp, by, name)
        for i, (pointer, box) in enumerate(seen):
            assert box is not None, f"{name}, move {i}: the handle left the view"
            assert box[2] >= HIT and box[3] >= HIT, f"the handle's hit box is {box[2]:.0f}x{box[3]:.0f} px"
            assert view["x"] <= box[0] <= view["x"] + view["width"] and view["y"] <= box[1] <= view["y"] + view["height"]
            miss = math.dist(pointer, box[:2])
            assert miss <= NEAR, f"{by}, {name}, move {i}: the handle is {miss:.0f} px from the pointer"
    after = state(page)["lights"][0]
    assert after != before                                                 # the light moved with it
    assert after["type"] == kind and page.evaluate("window.lightingExplorer.probe") is None
    assert errors == []


def test_a_press_just_beside_the_handle_grabs_it_and_lambert_s_step_shows_one(browser, touch_page):
    page, cdp, _ = touch_page
    open_blurred(page, "#step=1&lang=it")
    view = page.locator("#view").bounding_box()
    b = page.evaluate(HANDLE_BOX, MAIN)
    assert b is not None, "Lambert's step shows no handle"
    assert view["x"] <= b[0] <= view["x"] + view["width"] and view["y"] <= b[1] <= view["y"] + view["height"]
    eye, light = state(page)["camera"]["eye"], state(page)["lights"][0]["direction"]
    x, y = b[0] + 14, b[1] + 14                                            # a finger 14 px off its centre
    touch(cdp, "touchStart", [(x, y)])
    for i in range(1, 9):
        touch(cdp, "touchMove", [(x - 8 * i, y + 6 * i)])
    touch(cdp, "touchEnd", [])
    assert state(page)["camera"]["eye"] == eye                             # no orbit
    assert state(page)["lights"][0]["direction"] != light                  # the light turned


def test_every_step_where_the_light_is_a_control_shows_its_handle(browser, touch_page):
    page, _, _ = touch_page
    lesson = json.loads((Path(__file__).parent.parent / "web/lesson/lesson.json").read_text())
    lit = [n for n, s in enumerate(lesson["steps"], 1) if any(c.startswith("lights.") for c in s.get("controls", []))]
    assert 1 in lit
    open_blurred(page, "#step=1&lang=it")
    missing = []
    for n in range(1, len(lesson["steps"]) + 1):
        if n > 1:
            clicker_next(page)
            page.wait_for_function(f"window.lightingExplorer.ui.step === {n}")
        if n in lit and page.evaluate(HANDLE_BOX, MAIN) is None:
            missing.append(n)
    assert missing == []
