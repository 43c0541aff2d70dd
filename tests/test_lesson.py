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
from helpers import open_at, pixels, state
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


# The lighting equation as the lecture builds it up (issue 17, step 2): what each step shows, in the
# lecture's words and symbols. msub "base_sub" of the equation, its words, its sums over the lights.
EQUATION_PARTS = """() => {
  const eq = document.querySelector("#equation");
  return { subs: [...eq.querySelectorAll("msub")].map((e) => e.children[0].textContent + "_" + e.children[1].textContent),
           words: [...eq.querySelectorAll("mtext")].map((e) => e.textContent),
           sums: eq.querySelectorAll("munder").length,
           notes: [...eq.querySelectorAll(".note")].map((e) => e.textContent) };
}"""
AMBIENT, DIFFUSE, SPECULAR = {"I_a", "k_a"}, {"I_d", "k_d"}, {"I_s", "k_s"}
TOTAL = AMBIENT | DIFFUSE | SPECULAR | {"k_e", "I_ga"}      # the page's sum: OpenGL's I_ga k_a too
# step: (the symbols, the words, whether the sum over the lights is shown), as the lecture teaches them
TAUGHT = {
    1: (set(), set(), False),                                   # Lambert's question: no equation yet
    2: (set(), {"luce finale", "ambiente", "riflessione", "emissione"}, False),
    3: (AMBIENT, {"luce finale", "riflessione", "emissione"}, False),
    4: (AMBIENT | DIFFUSE, {"luce finale", "riflessione speculare", "emissione"}, False),
    5: (AMBIENT | DIFFUSE | SPECULAR, {"luce finale", "emissione"}, False),
    6: (AMBIENT | DIFFUSE | SPECULAR, {"luce finale", "emissione"}, False),
    7: (TOTAL, set(), True), 8: (TOTAL, set(), True), 9: (TOTAL, set(), True),
    10: (TOTAL | {"att_i"}, set(), True),
    11: (TOTAL | {"att_i", "spot_i"}, set(), True), 12: (TOTAL | {"att_i", "spot_i"}, set(), True),
}


def test_the_equation_builds_up_as_the_lecture_teaches_it(page):
    """From step 2 the equation showed att_i, spot_i and a global ambient I_ga the lecture never
    names, before attenuation and spots are taught: at each step (reached by the clicker's PageDown)
    it has the terms taught so far; where I_ga first appears one line says it is OpenGL's scene
    ambient; outside the lesson the whole equation, as before."""
    assert len(TAUGHT) == len(STEPS)
    page.locator("body").click(position={"x": 5, "y": 5})
    for n in range(1, len(STEPS) + 1):
        assert hook(page, "step") == n
        shown = page.evaluate(EQUATION_PARTS)
        subs, words, summed = TAUGHT[n]
        assert set(shown["subs"]) == subs, (n, shown)
        assert set(shown["words"]) == words, (n, shown)
        assert (shown["sums"] > 0) == summed, (n, shown)
        if n == 7:                                        # I_ga's first step: said to be OpenGL's
            assert len(shown["notes"]) == 1 and "OpenGL" in shown["notes"][0], shown
            assert page.locator("#equation .note").is_visible()
        else:
            assert shown["notes"] == [], (n, shown)
        page.keyboard.press("PageDown")
    page.click("#lesson-exit")                            # the free explorer: the whole equation
    shown = page.evaluate(EQUATION_PARTS)
    assert set(shown["subs"]) == TOTAL | {"att_i", "spot_i"} and shown["words"] == [] and shown["notes"] == [], shown


def test_step_3_is_the_lecture_s_without_and_with_side_by_side(page):
    """The lecture's slide is "senza | con" side by side; the step showed one view and a key. The
    step opens split, ambient off on the left, on on the right, each half says which, and the
    caption says why ambient alone is flat (a constant: neither N, L nor V)."""
    page.locator("body").click(position={"x": 5, "y": 5})
    page.keyboard.press("PageDown")
    page.keyboard.press("PageDown")
    assert hook(page, "step") == 3
    ui = hook(page, "ui")
    assert ui["view"] == "split" and ui["split"] == "side"
    assert page.locator("#compare option:checked").text_content() == "senza | con ambiente"
    labels = page.locator("#overlay .panel-label").all_inner_texts()
    assert labels == ["senza ambiente", "con ambiente"], labels
    px = pixels(page)[..., :3].astype(int)
    half = px.shape[1] // 2
    left, right = px[:, :half], px[:, half:2 * half]
    black_left = (left.max(axis=-1) == 0) & (right.min(axis=-1) >= 10)    # the shadowed side, dark | dim
    assert black_left.sum() > 0.02 * black_left.size, black_left.sum()
    lit = left.max(axis=-1) > 0
    assert np.all(right[lit].sum(axis=-1) >= left[lit].sum(axis=-1))     # the ambient only adds
    caption = page.locator("#lesson-caption").inner_text()
    assert "grossolan" in caption and "grezz" not in caption
    for said in ("senza", "con", "N", "L", "V", "costante"):
        assert said in caption, (said, caption)
