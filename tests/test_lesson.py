"""The lesson (web/lesson/), as a lecturer runs it in headless Chromium: stepped with PageDown
(what a presentation clicker sends), the arrows and the on-screen buttons; each step's scene,
view, caption and first controls; the step in the URL; and the page served from a copy of web/
by a plain static server (no route of the project's own)."""
import json
import shutil
import socket
import subprocess
import sys
import time
import urllib.request

import numpy as np
import pytest

from conftest import drawer, assert_matches_golden
from helpers import click_pixel, open_at, pixels, state
from reference.paths import LESSON, LESSON_FILE, OUTPUT, SCENES, WEB
from reference.scene import load_scene

STEPS = json.loads(LESSON_FILE.read_text("utf-8"))["steps"]
SCREENSHOTS = OUTPUT / "screenshots"


def lesson_scene(name):
    """A lesson scene as the page holds it (load_scene adds the file's name)."""
    scene = load_scene(LESSON / name)
    scene.pop("name", None)
    return scene


def hook(page, name):
    return page.evaluate(f"JSON.parse(JSON.stringify(window.lightingExplorer.{name}))")


def wait_url(page, text):
    page.wait_for_function(f"location.href.includes({json.dumps(text)})", timeout=5000)


def test_the_lesson_follows_the_lecture():
    """Twelve steps, each a scene file of web/lesson/ with words in both languages."""
    assert len(STEPS) == 12
    for s in STEPS:
        assert (LESSON / s["scene"]).exists()
        load_scene(LESSON / s["scene"])           # valid, as a golden scene (test_goldens draws it)
        for words in (s["title"], s["caption"]):
            assert set(words) == {"it", "en"} and all(words.values())
        assert s["caption"]["it"] != s["caption"]["en"]
    views = [s["ui"].get("view") for s in STEPS]
    assert views[4] == "shininess" and views[6] == "terms"                  # n = 1, 5, 10, 100; the terms
    assert STEPS[5]["ui"] == {"view": "split", "compare": "phong-blinn"}    # Phong | Blinn-Phong
    assert STEPS[11]["ui"]["compare"] == "vertex-fragment"
    assert STEPS[0]["panel"] == "tennis" and STEPS[9]["panel"] == "attenuation"


def test_pagedown_walks_the_whole_lesson(browser, page):
    """The page opens on step 1; PageDown goes through every step, each with its scene, view,
    caption, controls first and step in the URL; one screenshot per step in output/screenshots/."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.locator("body").click(position={"x": 5, "y": 5})   # a clicker's key goes to the page
    for n, step in enumerate(STEPS, 1):
        assert hook(page, "step") == n
        assert hook(page, "scene") == lesson_scene(step["scene"])
        ui = hook(page, "ui")
        assert ui["view"] == step["ui"].get("view", "single")
        if "compare" in step["ui"]:
            assert ui["compare"] == step["ui"]["compare"]
        assert page.locator("#lesson-caption").inner_text() == step["caption"]["it"]
        assert page.locator("#lesson-title").inner_text().startswith(f"{n}. ")
        first = page.locator("#lesson-controls [data-path]").evaluate_all("es => es.map((e) => e.dataset.path)")
        for path in step["controls"]:
            assert any(p == path or p.startswith(path + ".") for p in first), (n, path, first)
        if step["panel"]:                                 # its figure beside the caption
            assert page.locator("#lesson-figure").is_visible()
            assert page.locator("#lesson-figure svg, #lesson-figure math").count() > 0
        view = page.locator("#view").bounding_box()
        assert 0 <= view["y"] < 720 - 200, view          # the view stays in sight
        if step.get("probe"):
            assert hook(page, "probe") is not None         # the step probed its pixel
        wait_url(page, f"step={n}")
        page.screenshot(path=str(SCREENSHOTS / f"lesson-{n:02d}.png"))
        page.keyboard.press("PageDown")
    assert hook(page, "step") == len(STEPS)               # the last step stays the last
    page.keyboard.press("PageUp")
    assert hook(page, "step") == len(STEPS) - 1
    page.keyboard.press("ArrowLeft")
    assert hook(page, "step") == len(STEPS) - 2
    page.keyboard.press("ArrowRight")
    assert hook(page, "step") == len(STEPS) - 1
    page.click("#lesson-prev")
    assert hook(page, "step") == len(STEPS) - 2
    page.click("#lesson-next")
    assert hook(page, "step") == len(STEPS) - 1


def test_arrows_leave_a_slider_alone_but_a_clicker_always_steps(open_page):
    page = open_page("#step=2&lang=en")
    assert hook(page, "step") == 2
    assert page.locator("#lesson-caption").inner_text() == STEPS[1]["caption"]["en"]
    slider = drawer(page).locator('#controls [data-path="material.shininess"][data-role="slider"]')
    slider.focus()
    page.keyboard.press("ArrowRight")                    # the slider's own key
    assert hook(page, "step") == 2
    page.keyboard.press("PageDown")                      # the clicker's
    assert hook(page, "step") == 3


def test_a_link_reopens_the_step_and_its_probe(browser, page):
    """A shared link carries the step, the view, the split position and the probed pixel."""
    page.keyboard.press("PageDown")
    for _ in range(5):
        page.keyboard.press("PageDown")                  # step 7: the terms, a probed pixel
    assert hook(page, "step") == 7
    probed = hook(page, "ui")["probe"]
    assert probed and hook(page, "probe") is not None
    wait_url(page, "probe=" + probed.replace(",", "%2C"))
    url = page.evaluate("location.href")
    before = hook(page, "probe")
    page.goto("about:blank")
    page.goto(url)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert hook(page, "step") == 7 and hook(page, "ui")["view"] == "terms"
    assert hook(page, "probe") == before
    assert page.locator("#lesson-caption").is_visible()


def test_a_bad_step_in_the_url_is_said_and_the_rest_kept(browser):
    browser.console_errors.clear()
    error = browser.open("all-terms.json#step=99&lang=en")
    assert error == "URL: step=99 is out of range; allowed: a number in [1, 12]"
    assert hook(browser.page, "step") is None
    scene = load_scene(SCENES / "all-terms.json")
    scene.pop("name")
    assert hook(browser.page, "scene") == scene


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def static_copy(tmp_path_factory):
    """A copy of web/ served by `python3 -m http.server`, nothing else."""
    root = tmp_path_factory.mktemp("static") / "web"
    shutil.copytree(WEB, root)
    port = free_port()
    server = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"],
                              cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/"
    for _ in range(100):
        try:
            urllib.request.urlopen(url, timeout=1).close()
            break
        except OSError:
            time.sleep(0.1)
    yield url
    server.terminate()
    server.wait()


def test_a_plain_static_server_gives_the_lesson_and_the_golden_scenes(browser, static_copy):
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    browser.console_errors.clear()
    page.goto(static_copy + "index.html")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    assert hook(page, "error") is None and hook(page, "step") == 1
    assert hook(page, "scene") == lesson_scene(STEPS[0]["scene"])
    page.keyboard.press("PageDown")
    assert hook(page, "scene") == lesson_scene(STEPS[1]["scene"])
    for name in ("scenes/all-terms.json", "lesson/10-attenuation.json"):
        page.goto(f"{static_copy}index.html?scene={name}")
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
        assert hook(page, "error") is None
        assert_matches_golden(browser.pixels(), WEB / name, "static")
    assert browser.console_errors == []


def test_leaving_the_lesson_keeps_the_step_for_the_clicker_and_the_button(page):
    """After "leave the lesson" PageDown did nothing and the drawer's "lesson" button began again
    at step 1: the clicker and the button bring the lesson back at the step it was left at."""
    page.keyboard.press("PageDown")
    page.keyboard.press("PageDown")
    page.keyboard.press("PageDown")
    page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 5
    page.click("#lesson-exit")
    assert page.evaluate("window.lightingExplorer.step") is None
    page.keyboard.press("PageDown")                      # the clicker: back at step 5, not 6
    assert page.evaluate("window.lightingExplorer.step") == 5
    page.click("#lesson-exit")
    page.click("#drawer-button")
    button = page.locator("#lesson-start")
    assert "5" in button.inner_text() and button.inner_text() != ""
    button.click()
    assert page.evaluate("window.lightingExplorer.step") == 5


@pytest.mark.opens_page
def test_a_light_turned_directional_still_lights_the_plane_and_stays_in_the_step(page):
    """Step 9 asks to change the light's type and compare: the directional light came in along
    the plane (D = (0, 0, -1)), leaving it black, and its type menu left the step's controls. A
    light whose type now uses a direction is aimed at the object from where it was."""
    open_at(page, "step=9")
    lit_point = pixels(page)[..., :3].astype(float)
    drawer(page)
    step_box = page.locator("#lesson-controls")
    step_box.locator('select[data-path="lights.0.type"]').select_option("directional")
    light = state(page)["lights"][0]
    assert light["type"] == "directional"
    position = np.array(light["position"], float)
    assert np.allclose(light["direction"], -position / np.linalg.norm(position), atol=1e-4)   # to the plane's centre
    page.keyboard.press("Escape")
    lit = pixels(page)
    covered = lit[..., 3] == 255
    assert lit[covered][:, :3].mean() > 0.5 * lit_point[covered].mean()      # lit, as under the bulb
    assert step_box.locator('select[data-path="lights.0.type"]').count() == 1  # still among the step's controls
    assert step_box.locator('[data-path="lights.0.position.0"]').count() >= 1


@pytest.mark.opens_page
def test_step_6_is_blinn_phong_in_its_equation_and_its_controls_all_act(page):
    """Step 6 is titled Blinn-Phong while its scene was Phong (the equation said (R·V)^n), and it
    offered the specular model's menu, which a Phong | Blinn-Phong split ignores; step 12 offered
    the shading's beside vertex | fragment. Each step's controls change its picture."""
    open_at(page, "step=6")
    assert state(page)["specular_model"] == "blinn-phong"
    equation = page.locator("#equation").inner_text()
    assert "\N{MATHEMATICAL ITALIC CAPITAL H}" in equation and "\N{MATHEMATICAL ITALIC CAPITAL R}" not in equation
    lesson = json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))
    for n, s in enumerate(lesson["steps"], 1):
        forced = {"vertex-fragment": "shading", "flat-vertex": "shading", "flat-fragment": "shading",
                  "phong-blinn": "specular_model"}.get((s.get("ui") or {}).get("compare"))
        assert forced not in s["controls"], (n, forced)


# ---------------------------------------------------------------------------------------------
# Every step's own controls act on what the step shows

def move(page, ctl):
    """One control of the step moved as a person moves it: a slider to its far end (by its Home or
    End key), a menu to its first other option (not a "none", which keeps what is there), a
    checkbox flipped. Returns what was moved, for a message."""
    for sel in ("input[type=range]", "select", "input[type=checkbox]"):
        found = ctl.locator(sel)
        if found.count():
            e = found.first
            break
    else:
        raise AssertionError("a step's control with nothing to move")
    if sel == "select":
        options = e.evaluate("(e) => [...e.options].map((o) => o.value)")
        e.select_option([o for o in options if o not in (e.input_value(), "")][0])
    elif sel == "input[type=checkbox]":
        e.click()
    else:
        value, lo, hi = e.evaluate("(e) => [Number(e.value), Number(e.min), Number(e.max)]")
        e.focus()
        page.keyboard.press("Home" if value - lo > hi - value else "End")
    return e.get_attribute("data-path") or e.get_attribute("id")


def test_every_control_of_a_step_changes_what_the_step_shows(open_page):
    """Step 5 put "shininess n" first while its four spheres each have their own n: the slider left
    the view pixel-identical. Each control "In questo passo", moved through the control itself,
    changes the step's view, at every step."""
    page = open_page("#step=1")
    drawer(page)
    still = []
    for n in range(1, len(STEPS) + 1):
        assert hook(page, "step") == n
        count = page.locator("#lesson-controls .ctl").count()
        assert count > 0 or not STEPS[n - 1]["controls"], n
        for i in range(count):
            before = pixels(page)
            moved = move(page, page.locator("#lesson-controls .ctl").nth(i))
            if np.array_equal(pixels(page), before):
                still.append((n, moved))
            # the step afresh: away and back, by the clicker's keys (the drawer covers the buttons)
            page.keyboard.press("PageDown" if n == 1 else "PageUp")
            page.keyboard.press("PageUp" if n == 1 else "PageDown")
        page.keyboard.press("PageDown")
    assert still == [], f"controls that leave their step's view unchanged: {still}"


ROW = [1, 5, 10, 100]           # the lecture's slide: n = 1, 5, 10, 100 (params.json shininess_row)


def test_step_5_draws_the_four_lobes_and_the_vectors_at_each_highlight(open_page):
    """Step 5's lobe plot drew one lobe, "n = 10", beside four spheres of n = 1, 5, 10, 100, and
    its caption named L, N, R, V while nothing drew them. Now: the four lobes, each labelled and
    each narrower than the one before; at each sphere's highlight the arrows N, L, R, V, at its
    edge (where the probe reads half the peak: (R·V)^n about 1/2), the angle α between R and V
    smaller as n grows; and at each highlight's brightest pixel the probe reads the specular term
    k_s·I_s (within 5 %) at every n: the peak stays, the spot shrinks."""
    page = open_page("#step=5")
    lobe = page.locator("#lesson-figure [data-plot=lobe]")
    curves = lobe.locator("path.series")
    assert curves.count() == len(ROW)
    widths = [curves.nth(i).bounding_box()["width"] for i in range(len(ROW))]
    assert all(a > b + 2 for a, b in zip(widths, widths[1:])), widths
    texts = lobe.locator("text").all_text_contents()
    assert all(f"n = {n}" in texts for n in ROW), texts
    caption = page.locator("#lesson-caption").inner_text()
    assert "k_s·I_s" in caption and "R" in caption and "V" in caption
    groups = page.locator(".vector-arrows")
    assert groups.count() == len(ROW)                              # one set per sphere, no click needed
    scene = state(page)
    peak = np.array(scene["material"]["specular"]) * np.array(scene["lights"][0]["specular"])
    px = pixels(page)
    w = px.shape[1]
    angles = []
    for i, n in enumerate(ROW):
        svg = groups.nth(i)
        assert sorted(svg.locator("g[data-vector]").evaluate_all("gs => gs.map((g) => g.dataset.vector)")) == ["L", "N", "R", "V"]
        x0, y0 = svg.locator("g[data-vector=R] line").first.evaluate("(l) => [Number(l.getAttribute('x1')), Number(l.getAttribute('y1'))]")
        box, sbox = page.locator("#view").bounding_box(), svg.bounding_box()
        page.mouse.click(sbox["x"] + x0, sbox["y"] + y0)          # a real click where the arrows start
        page.wait_for_function("window.lightingExplorer.probe !== null")
        probe = hook(page, "probe")
        assert int((sbox["x"] + x0 - box["x"]) / box["width"] * 4) == i   # on this sphere
        assert 0.25 < probe["lights"][0]["specular"] < 0.75, (n, probe["lights"][0])
        angles.append(np.degrees(np.arccos(probe["lights"][0]["RdotV"])))
        # the highlight's peak: from the brightest pixels' centre (at n = 1 a wide white blob,
        # diffuse and specular clamped together), uphill in what the probe reads
        band = px[:, i * w // 4:(i + 1) * w // 4, :3].astype(int).sum(axis=2)
        ys, xs = np.nonzero(band >= band.max() - 3)
        at = (i * w // 4 + int(xs.mean()), int(ys.mean()))
        read = lambda x, y: (click_pixel(page, x, y, until=f"window.lightingExplorer.ui.probe === '{x},{y}'") or
                             {"lights": [{"I_specular": [0]}]})["lights"][0]["I_specular"][0]
        best = read(*at)
        for step in (8, 4, 2, 1, 1):
            for dx, dy in ((step, 0), (-step, 0), (0, step), (0, -step)):
                value = read(at[0] + dx, at[1] + dy)
                if value > best:
                    best, at = value, (at[0] + dx, at[1] + dy)
        assert abs(best - peak[0]) < 0.05 * peak[0], (n, best, peak)
    assert all(a > b for a, b in zip(angles, angles[1:])), angles


def highlight_sizes(px, threshold=160):
    """The pixels of each half of a side-by-side split brighter than `threshold` in red: the
    sphere's red is 0.2 k_d, so these are the highlight's. Returns [left, right]."""
    w = px.shape[1]
    red = px[..., 0]
    return [int((red[:, :w // 2] > threshold).sum()), int((red[:, w // 2:] > threshold).sum())]


def test_step_6_each_half_has_its_formula_and_n_times_4_matches_the_highlights(open_page):
    """Step 6's Phong half showed (N·H)^n when probed, and its caption said "similar results"
    while Blinn-Phong's highlight was clearly larger at the same n. Probed, each half shows its own
    formula; the caption says why (N·H's angle about half R·V's) and that n about 4 times larger
    matches; the view bar's "n × 4" box sets the Blinn half's n to 4 n, and the two highlights'
    sizes (pixels over a threshold) come within 25 % of each other, from over 2 times apart. (The
    step's light came from behind, grazing: there 4 n halved the Phong highlight; it is in front now,
    where the bench's best factor is near 4.)"""
    page = open_page("#step=6")
    italic = {"R": "\N{MATHEMATICAL ITALIC CAPITAL R}", "H": "\N{MATHEMATICAL ITALIC CAPITAL H}"}
    px = pixels(page)
    w = px.shape[1]
    for half, own, other in ((0, "R", "H"), (1, "H", "R")):
        band = px[:, half * w // 2:(half + 1) * w // 2, :3].astype(int).sum(axis=2)
        y, x = np.unravel_index(np.argmax(band), band.shape)
        x += half * w // 2
        click_pixel(page, x, y, until=f"window.lightingExplorer.ui.probe === '{x},{y}'")
        equation = page.locator("#equation").inner_text()
        values = page.locator("#probe-values").inner_text()
        assert italic[own] in equation and italic[other] not in equation, (half, equation)
        assert italic[own] in values and italic[other] not in values, (half, values)
    caption = page.locator("#lesson-caption").inner_text()
    assert "risultati simili" in caption and "metà" in caption and "3,55" in caption and "4" in caption
    left, right = highlight_sizes(pixels(page))
    assert right > 2 * left, (left, right)
    page.locator("#blinn-match").check()                           # the view bar's "n × 4"
    assert hook(page, "ui")["blinnMatch"] is True
    left, right = highlight_sizes(pixels(page))
    assert abs(right - left) < 0.25 * left, (left, right)
    assert page.locator(".panel-label").all_text_contents()[1].endswith("n × 4 = 120")
