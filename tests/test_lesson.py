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
# Step 10: the physical 1/d^2 beside the lecture's min(1/(c1 + c2 d + c3 d^2), 1)

STEP_10 = STEPS[9]
GAP = 0.15        # the least difference in att the two curves keep at the scene's distances


def step_10_distances():
    """(light (3,), d_min, d_max) of step 10's scene, from its file: the light's distance to the
    object's nearest and farthest points (the object is a flat plane with the light above it)."""
    from reference.geometry import build_mesh
    from reference.transforms import model_matrix
    scene = load_scene(LESSON / STEP_10["scene"])
    mesh = build_mesh(scene["mesh"])
    p = np.c_[mesh["positions"], np.ones(len(mesh["positions"]))] @ model_matrix(scene["transform"]).T
    p = p[:, :3]
    light = np.array(scene["lights"][0]["position"], float)
    assert np.ptp(p[:, 1]) == 0                               # flat, at y = p[0, 1]
    assert p[:, 0].min() <= light[0] <= p[:, 0].max() and p[:, 2].min() <= light[2] <= p[:, 2].max()
    d_min = abs(light[1] - p[0, 1])                            # the foot of the perpendicular is on it
    d_max = np.sqrt(((p - light) ** 2).sum(1)).max()          # a vertex is the farthest point
    return scene, light, d_min, d_max


def lecture_att(d, c):
    return np.minimum(1.0 / np.maximum(c[0] + c[1] * d + c[2] * d * d, 1e-300), 1.0)


def read_plot(fig):
    """The attenuation plot's curves and marks as numbers, read off its SVG: the axes from the
    tick labels' positions and texts, each path's points and each mark's centre mapped back."""
    data = fig.evaluate("""f => {
      const svg = f.querySelector('svg');
      const labels = [...svg.querySelectorAll('text.tick-label')].map((t) => ({
        x: +t.getAttribute('x'), y: +t.getAttribute('y'), anchor: t.getAttribute('text-anchor'), v: +t.textContent }));
      const paths = Object.fromEntries([...svg.querySelectorAll('path.series')].map((p) =>
        [p.classList.contains('physical') ? 'physical' : 'lecture', p.getAttribute('d')]));
      const marks = [...svg.querySelectorAll('.probe-mark')].map((m) => ({
        cls: m.getAttribute('class'), cx: +m.getAttribute('cx'), cy: +m.getAttribute('cy') }));
      return { labels, paths, marks };
    }""")
    xs = [t for t in data["labels"] if t["anchor"] == "middle"]
    ys = [t for t in data["labels"] if t["anchor"] == "end"]
    ax = np.polyfit([t["x"] for t in xs], [t["v"] for t in xs], 1)
    ay = np.polyfit([t["y"] - 3 for t in ys], [t["v"] for t in ys], 1)     # a y label sits 3 below its tick
    to_d, to_f = (lambda x: np.polyval(ax, x)), (lambda y: np.polyval(ay, y))
    curves = {}
    for name, d in data["paths"].items():
        pts = np.array([[float(v) for v in seg.split(",")] for seg in d.replace("M", "L").split("L") if seg])
        curves[name] = np.c_[to_d(pts[:, 0]), to_f(pts[:, 1])]
    marks = [{**m, "d": to_d(m["cx"]), "f": to_f(m["cy"])} for m in data["marks"]]
    return {"x_range": (min(t["v"] for t in xs), max(t["v"] for t in xs)), "y_top": max(t["v"] for t in ys),
            "curves": curves, "marks": marks}


def half_rays(scene, w, h):
    """The rays of the split's right half (w / 2 x h): the whole view's camera, its field of view
    widened until the half's width spans the whole view's (the half shows the whole, smaller)."""
    from reference.transforms import camera_rays
    half = w // 2
    camera = dict(scene["camera"])
    camera["fov_y"] = np.degrees(2 * np.arctan(np.tan(np.radians(camera["fov_y"]) / 2) * w / half))
    return camera_rays(camera, half, h), half


@pytest.mark.opens_page
def test_step_10_shows_the_physical_law_beside_the_lectures_and_plots_both(page):
    """Step 10 left "1/d^2 is too abrupt" unshown: c = (0.2, 0.4, 0.8) made the lecture's curve
    almost 1/d^2, one view, the plot from 0 to 10 while the scene's distances are 0.6-2.9. Now the
    split shows 1/d^2 | min(1/(c1+c2d+c3d^2),1), the two curves differ by at least GAP at the
    scene's distances (checked against the formulas computed here), and the plot's d range is
    the scene's."""
    open_at(page, "step=10")
    scene, light, d_min, d_max = step_10_distances()
    c = scene["lights"][0]["attenuation"]
    ui = hook(page, "ui")
    assert ui["view"] == "split" and ui["compare"] == STEP_10["ui"]["compare"]
    assert page.locator("#compare option:checked").inner_text() == "1/d² | min(1/(c₁+c₂d+c₃d²), 1)"
    # the two halves, pixel beside pixel
    px = pixels(page)[..., :3].astype(float)
    half = px.shape[1] // 2
    left, right = px[:, :half], px[:, half:2 * half]
    differs = np.abs(left - right).max(-1) >= 16
    assert differs.mean() > 0.10, differs.mean()
    # the plot: both curves, as the formulas say
    fig = page.locator('#lesson-figure [data-plot="attenuation"]')
    assert fig.is_visible()
    plot = read_plot(fig)
    lo, hi = plot["x_range"]
    assert lo <= d_min and hi >= d_max, (lo, hi, d_min, d_max)
    assert (hi - lo) <= (d_max - d_min) + 1.0, (lo, hi)          # not far more than the scene's
    lecture, physical = plot["curves"]["lecture"], plot["curves"]["physical"]
    assert np.allclose(lecture[:, 1], lecture_att(lecture[:, 0], c), atol=2e-3)
    inside = 1 / physical[:, 0] ** 2 <= plot["y_top"]
    assert np.allclose(physical[inside, 1], 1 / physical[inside, 0] ** 2, atol=2e-3)
    assert physical[~inside, 1].min() >= plot["y_top"]           # above the top, where 1/d^2 > it
    # at the scene's distances: under the light 1/d^2 burns (above the cap), in the farther half
    # of the scene's distances the lecture's curve keeps the light that 1/d^2 has lost
    at = lambda curve, d: np.interp(d, curve[:, 0], curve[:, 1])
    assert at(physical, d_min) >= at(lecture, d_min) + GAP
    assert 1 / d_min ** 2 >= lecture_att(d_min, c) + GAP
    far = np.linspace((d_min + d_max) / 2, d_max, 25)
    assert (at(lecture, far) - at(physical, far) >= GAP).all(), at(lecture, far) - at(physical, far)
    assert (lecture_att(far, c) - 1 / far ** 2 >= GAP).all()
    # what c1, c2, c3 each do, said
    caption = page.locator("#lesson-caption").inner_text()
    for word in ("c₁", "c₂", "c₃", "costante", "lineare", "quadratic"):
        assert word in caption, word
    assert "accanto" not in caption and "sotto" in caption       # the plot is below the caption
    box, plot_box = page.locator("#lesson-caption").bounding_box(), fig.bounding_box()
    assert plot_box["y"] >= box["y"] + box["height"] - 1


@pytest.mark.opens_page
def test_step_10s_probe_gives_d_and_marks_it_on_both_curves(page):
    """The probe gave att but not d. A click on the lecture's half gives d, the light's distance
    to the probed point (computed here from the camera and the plane), and marks it on both curves."""
    open_at(page, "step=10")
    scene, light, _, _ = step_10_distances()
    w, h = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    (eye, rays), half = half_rays(scene, w, h)
    x, y = half // 2 + half // 5, int(h * 0.62)
    ray = rays[y, x]
    t = -eye[1] / ray[1]                                         # the plane y = 0
    point = eye + t * ray
    assert abs(point[0]) <= 2 and abs(point[2]) <= 2
    d = float(np.linalg.norm(point - light))
    probe = click_pixel(page, half + x, y, until="window.lightingExplorer.probe", settle_ms=200)
    assert abs(probe["lights"][0]["d"] - d) < 1e-3, (probe["lights"][0]["d"], d)
    fig = page.locator('#lesson-figure [data-plot="attenuation"]')
    plot = read_plot(fig)
    assert len(plot["marks"]) == 2
    c = scene["lights"][0]["attenuation"]
    for m in plot["marks"]:
        assert abs(m["d"] - d) < 0.01, (m, d)
        expected = 1 / d ** 2 if "physical" in m["cls"] else lecture_att(d, c)
        assert abs(m["f"] - min(expected, plot["y_top"])) < 0.01, (m, expected)
    assert f"d = {d:.3f}" in fig.inner_text()
