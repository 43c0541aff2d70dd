"""The lesson (web/lesson/), as a lecturer runs it in headless Chromium: stepped with PageDown
(what a presentation clicker sends), the arrows and the on-screen buttons; each step's scene,
view, caption and first controls; the step in the URL; and the page served from a copy of web/
by a plain static server (no route of the project's own)."""
import json
import math
import re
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
# Step 1, Lambert's question: the tennis balls tied to the sphere

THETA_SHOWN = re.compile(r"θ = (-?[\d.]+)°")
DOT_SHOWN = re.compile(r"N·L[^=]*= (-?[\d.]+)")


def inside(mask, r=3):
    """(h, w) bool: the pixels of `mask` whose every neighbour within r pixels is in it too."""
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out &= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


def sphere_pixels(page):
    """(lit, dark): (x, y) of a pixel of the sphere the light reaches (about halfway in brightness)
    and one beyond the terminator (at the object's darkest colour, the ambient alone), each well
    inside its region, found in the canvas as drawn."""
    px = pixels(page)
    covered = px[..., 3] == 255
    level = px[..., :3].astype(int).sum(-1)
    floor = level[covered].min()
    dark = inside(covered & (level == floor))
    lit = inside(covered & (level > floor + 60))
    assert dark.any() and lit.any()
    ys, xs = np.nonzero(dark)
    k = len(ys) // 2
    dark_at = (int(xs[k]), int(ys[k]))
    ys, xs = np.nonzero(lit)
    k = int(np.argmin(np.abs(level[ys, xs] - np.median(level[ys, xs]))))
    return (int(xs[k]), int(ys[k])), dark_at


def drawn_angle(figure):
    """The angle in degrees between the figure's drawn N and L arrows (their shafts' directions)."""
    def direction(name):
        line = figure.locator(f'[data-vector="{name}"] line')
        x1, y1, x2, y2 = (float(line.get_attribute(a)) for a in ("x1", "y1", "x2", "y2"))
        return np.array([x2 - x1, y2 - y1]) / math.hypot(x2 - x1, y2 - y1)
    return math.degrees(math.acos(float(np.clip(direction("N") @ direction("L"), -1, 1))))


def probe_readout_dot(page):
    """N·L of light 1 as the probe's own readout (#probe-values) writes it."""
    text = page.locator("#probe-values").text_content().replace("\u2062", "")
    return float(re.search(r"N·L=(-?[\d.]+)", text.replace(" ", "")).group(1))


def test_step_1_the_tennis_figure_takes_the_probed_pixels_angle(page):
    """Step 1's figure drew neither N nor θ, was not tied to the sphere, and stopped at 90°: it
    draws N, L and θ; a click on the sphere tilts it to that pixel's θ (the arccos of the probe's own
    N·L) and shows its count beside that N·L; a pixel beyond the terminator, or the tilt slider past
    90°, receives 0 balls, said in the lecture's words (oggetto in ombra di se stesso)."""
    assert hook(page, "step") == 1
    figure = page.locator("#lesson-figure #tennis-figure svg")
    readout = lambda: figure.locator("text").first.text_content()
    for name in ("N", "L"):                                     # the normal and the light, drawn and named
        assert figure.locator(f'[data-vector="{name}"] line').count() == 1
        assert figure.locator(f'text[data-label="{name}"]').text_content() == name
    assert figure.locator('[data-arc="theta"]').count() == 1
    assert figure.locator('text[data-angle="theta"]').text_content() == "θ"
    assert drawn_angle(figure) == pytest.approx(30, abs=0.01)  # the tilt it opens with
    rays = int(page.locator("#tennis-n").input_value())
    lit, dark = sphere_pixels(page)

    probe = click_pixel(page, *lit)
    n_dot_l = probe["lights"][0]["NdotL"]
    assert 0.05 < n_dot_l < 0.95
    assert probe_readout_dot(page) == pytest.approx(n_dot_l, abs=5e-5)   # the probe's readout says it too
    theta = math.degrees(math.acos(n_dot_l))
    shown = float(THETA_SHOWN.search(readout()).group(1))
    assert abs(shown - theta) <= 0.05 + 1e-6                    # the figure's θ, written to 0.1°
    assert abs(drawn_angle(figure) - theta) <= 0.05 + 1e-3     # and drawn between N and L
    assert page.locator("#tennis-tilt-value").inner_text() == f"{shown:g}°"
    assert abs(float(DOT_SHOWN.search(readout()).group(1)) - n_dot_l) <= 5e-4   # the pixel's N·L beside the count
    got = hook(page, "tennis")
    assert got["expected"] == pytest.approx(rays * n_dot_l, abs=1e-6)          # N cos θ with the pixel's N·L
    assert abs(got["received"] - rays * n_dot_l) <= 1
    assert f"riceve: {got['received']} / {rays};" in readout()
    assert "in ombra di se stesso" not in readout()

    probe = click_pixel(page, *dark)                            # beyond the terminator
    n_dot_l = probe["lights"][0]["NdotL"]
    assert n_dot_l < -0.02
    theta = math.degrees(math.acos(n_dot_l))
    assert abs(float(THETA_SHOWN.search(readout()).group(1)) - theta) <= 0.05 + 1e-6
    assert abs(drawn_angle(figure) - theta) <= 0.05 + 1e-3
    assert hook(page, "tennis")["received"] == 0 and hook(page, "tennis")["expected"] == 0
    assert f"riceve: 0 / {rays};" in readout() and "in ombra di se stesso" in readout()

    page.locator("#tennis-tilt").fill("40")                    # the figure's own tilt: the pixel's N·L no longer its
    assert "in ombra di se stesso" not in readout() and DOT_SHOWN.search(readout()) is None
    page.locator("#tennis-tilt").fill("120")                   # the slider past 90°
    assert page.locator("#tennis-tilt-value").inner_text() == "120°"
    assert "θ = 120°" in readout() and drawn_angle(figure) == pytest.approx(120, abs=0.01)
    assert hook(page, "tennis")["received"] == 0
    assert f"riceve: 0 / {rays};" in readout() and "in ombra di se stesso" in readout()
    assert figure.locator("circle.ball.hit").count() == 0


def test_the_last_step_names_the_way_on(open_page):
    """The lesson just stopped at step 12: its caption names what comes next, the free explorer,
    by the page's own button that leaves the lesson, and says the exercises are still to come."""
    page = open_page("#step=12")
    for lang, words in (("it", ("esploratore libero", "esercizi")), ("en", ("free explorer", "exercises"))):
        if lang != "it":
            page.click("#drawer-button")
            page.select_option("#language", lang)
            page.keyboard.press("Escape")
        caption = page.locator("#lesson-caption").inner_text()
        assert caption == STEPS[11]["caption"][lang]
        button = page.locator("#lesson-exit").inner_text()
        assert f"«{button}»" in caption or f"“{button}”" in caption, (button, caption)
        for word in words:
            assert word in caption, (word, caption)
    page.click("#lesson-exit")                                 # the button the caption names leaves the lesson
    assert hook(page, "step") is None and page.locator("#lesson").is_hidden()
