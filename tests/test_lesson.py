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
from helpers import click_pixel, clicker_next, next_step, open_at, pixels, run_here, state
from reference.paths import LESSON, LESSON_FILE, OUTPUT, PARAMS_FILE, SCENES, WEB
from reference.lesson import check_lesson, format_lesson_error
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


def card_words(page, n):
    """What step n's card says in Italian: its caption, and the lines its answers add under it (a
    question's `reveal`: the caption's sentence that says an answer comes only with that answer)."""
    shown = page.locator("#lesson-caption").inner_text()
    return " ".join([shown] + [q["reveal"]["it"] for q in STEPS[n - 1].get("questions", []) if "reveal" in q])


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
        lights = page.evaluate("window.lightingExplorer.scene.lights")
        uses = json.loads(PARAMS_FILE.read_text())["contract"]["light_fields"]["applies_to"]
        for path in step["controls"]:
            at = re.match(r"lights\.(\d+)\.(\w+)", path)
            if at and at.group(2) in uses and lights[int(at.group(1))]["type"] not in uses[at.group(2)]:
                continue                                  # a field the light's type does not use stays in the drawer
            assert any(p == path or p.startswith(path + ".") for p in first), (n, path, first)
        if step["panel"] == "materials":                  # the lecture's slide, over the view's left
            assert page.locator("#material-slide table").is_visible()
        elif step["panel"]:                               # its figure beside the caption
            assert page.locator("#lesson-figure").is_visible()
            assert page.locator("#lesson-figure svg, #lesson-figure math").count() > 0
        view = page.locator("#view").bounding_box()
        assert 0 <= view["y"] < 720 - 200, view          # the view stays in sight
        if step.get("probe"):
            assert hook(page, "probe") is not None         # the step probed its pixel
        wait_url(page, f"step={n}")
        page.screenshot(path=str(SCREENSHOTS / f"lesson-{n:02d}.png"))
        if n < len(STEPS):
            clicker_next(page)                            # the step's parts first (tests/test_questions.py)
    assert hook(page, "step") == len(STEPS)
    page.keyboard.press("PageUp")
    assert hook(page, "step") == len(STEPS) - 1
    page.keyboard.press("ArrowLeft")
    assert hook(page, "step") == len(STEPS) - 2
    page.keyboard.press("ArrowRight")                    # the arrows as the clicker: the step's question first
    assert hook(page, "step") == len(STEPS) - 2 and page.locator("#question").is_visible()
    page.keyboard.press("ArrowLeft")
    assert hook(page, "step") == len(STEPS) - 2 and not page.locator("#question").is_visible()
    page.click("#lesson-prev")
    assert hook(page, "step") == len(STEPS) - 3
    next_step(page)                                      # the button too: the parts, then the step
    assert hook(page, "step") == len(STEPS) - 2


def test_arrows_leave_a_slider_alone_but_a_clicker_always_steps(open_page):
    page = open_page("#step=2&lang=en")
    assert hook(page, "step") == 2
    assert page.locator("#lesson-caption").inner_text() == STEPS[1]["caption"]["en"]
    slider = drawer(page).locator('#controls [data-path="material.shininess"][data-role="slider"]')
    slider.focus()
    page.keyboard.press("ArrowRight")                    # the slider's own key
    assert hook(page, "step") == 2
    clicker_next(page)                                   # the clicker's
    assert hook(page, "step") == 3


def test_a_link_reopens_the_step_and_its_probe(browser, page):
    """A shared link carries the step, the view, the split position and the probed pixel."""
    for _ in range(6):
        clicker_next(page)                               # step 7: the terms, a probed pixel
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


ARRIVAL = """JSON.stringify({ step: lightingExplorer.step, scene: lightingExplorer.scene, ui: lightingExplorer.ui,
  probe: lightingExplorer.probe, caption: document.querySelector('#lesson-caption').textContent,
  figure: document.querySelector('#lesson-figure').innerText, values: document.querySelector('#probe-values').innerText })"""


def test_a_bare_step_link_opens_the_step_as_pagedown_does(open_page):
    """#step=7, typed or shared without anything else, is step 7 as PageDown arrives at it: the same
    scene, settings, figure and probed pixel (with its numbers)."""
    page = open_page("#step=6")
    page.locator("body").click(position={"x": 5, "y": 5})
    clicker_next(page)
    arrived = json.loads(page.evaluate(ARRIVAL))
    assert arrived["step"] == 7 and arrived["probe"] is not None
    page = open_page("#step=7")
    assert json.loads(page.evaluate(ARRIVAL)) == arrived


def open_presenter(page, n):
    """The presenter's window, opened by its button, once it shows step n."""
    with page.context.expect_page() as opened:
        page.click("#presenter-open")
    view = opened.value
    view.wait_for_function(f"document.querySelector('#now-title').textContent.startsWith('{n}.')", timeout=10000)
    return view


def test_the_presenter_view_shows_the_notes_and_follows_the_main_window_both_ways(open_page):
    """The presenter's button opens a second window with the step shown, the next one, its notes and a
    clock; PageDown in the main window moves it, PageDown and PageUp in it move the main window."""
    page = open_page("#step=3")
    with page.context.expect_page() as opened:
        page.click("#presenter-open")
    view = opened.value
    title = lambda n: f"{n}. {STEPS[n - 1]['title']['it']}"

    def shows(n):
        view.wait_for_function(f"document.querySelector('#now-title').textContent === {json.dumps(title(n))}", timeout=10000)
        assert view.locator("#notes").inner_text().strip() == STEPS[n - 1]["notes"]["it"].strip()
        if n < len(STEPS):
            assert view.locator("#next-title").inner_text() == title(n + 1)
    shows(3)
    assert re.search(r"\d+:\d\d", view.locator("#clock").inner_text())
    page.bring_to_front()
    page.locator("body").click(position={"x": 5, "y": 5})
    clicker_next(page)
    shows(4)
    view.bring_to_front()
    for f in STEPS[3]["fragments"] + [None]:             # step 4's parts (a question, its answer), then step 5
        for _ in range(2 if f and "question" in f else 1):
            view.keyboard.press("PageDown")
    page.wait_for_function("lightingExplorer.step === 5", timeout=10000)
    shows(5)
    view.keyboard.press("PageUp")
    page.wait_for_function("lightingExplorer.step === 4", timeout=10000)
    view.close()


def test_the_presenter_view_shows_the_part_revealed_and_the_question_asked_with_its_answer(open_page):
    """PageDown in the main window reveals step 4's parts (its two questions, each asked then
    answered): the presenter's window says which part of how many is shown, and the question the room
    is asked with its answer, before the class sees it."""
    page = open_page("#step=4")
    with page.context.expect_page() as opened:
        page.click("#presenter-open")
    view = opened.value
    questions = STEPS[3]["questions"]
    view.wait_for_function("document.querySelector('#now-title').textContent.startsWith('4.')", timeout=10000)
    assert view.locator("#now-parts").inner_text() == "▼ parte 1 di 4"
    assert not view.locator("#question-box").is_visible()
    page.bring_to_front()
    page.locator("body").click(position={"x": 5, "y": 5})
    for k, (q, answered) in enumerate([(questions[0], False), (questions[0], True), (questions[1], False)], start=1):
        page.keyboard.press("PageDown")
        view.wait_for_function(f"document.querySelector('#now-parts').textContent === '▼ parte {k + 1} di 4'", timeout=10000)
        assert view.locator("#question-box").is_visible()
        assert view.locator("#asked").inner_text() == q["prompt"]["it"]
        right = "ABCD"[q["answer"]] + ". " + q["choices"][q["answer"]]["it"]
        assert right in view.locator("#asked-answer").inner_text()
        assert view.locator("#asked-state").inner_text() == ("risposta mostrata alla classe" if answered else "la classe vota: risposta non ancora mostrata")
    page.keyboard.press("PageUp")
    view.wait_for_function("document.querySelector('#now-parts').textContent === '▼ parte 3 di 4'", timeout=10000)
    assert view.locator("#question-box").is_visible() == page.locator("#question").is_visible()   # as the class sees it
    if page.locator("#question").is_visible():
        assert view.locator("#asked").inner_text() == page.locator("#question-prompt").inner_text()
    view.close()


def test_the_presenter_view_counts_the_parts_as_the_main_window_shows_their_text_and_the_black_screen(open_page):
    """Lecturer's trial (issue 18): the presenter's window said "parte 3 di 4" where the main window's
    button said "▼ parte 4 di 4", named no part's text, and showed nothing while the screen was black.
    Its counter says what the main window's button says; it lists the parts revealed (their text) and
    the one that comes next; "b" in the main window shows "schermo nero" there, any key takes it away."""
    page = open_page("#step=4&lang=it")
    view = open_presenter(page, 4)
    page.bring_to_front()
    page.locator("body").click(position={"x": 5, "y": 5})
    same = "document.querySelector('#now-parts').textContent === {}"

    def parts_of(n):
        """The texts a step's presses reveal, in order (a part's line, a question, its answer)."""
        step, out = STEPS[n - 1], []
        for f in step["fragments"]:
            if "question" in f:
                q = next(x for x in step["questions"] if x["id"] == f["question"])
                out += [q["prompt"]["it"], q["choices"][q["answer"]]["it"]]
            else:
                out.append(f["text"]["it"])
        return out

    for n, presses in ((4, 4), (12, 5)):
        texts = parts_of(n)
        for k in range(presses + 1):
            view.wait_for_function(same.format(json.dumps(page.locator("#lesson-part").inner_text())), timeout=10000)
            shown = view.locator("#parts-shown li").all_inner_texts()
            assert len(shown) == k and all(t in line for t, line in zip(texts, shown)), (n, k, shown)
            nxt = view.locator("#part-next").inner_text()
            assert (texts[k] in nxt) if k < len(texts) else nxt == "", (n, k, nxt)
            if k < presses:
                page.keyboard.press("PageDown")
        if n == 4:
            for key in ("1", "2", "Enter"):
                page.keyboard.press(key)
            view.wait_for_function("document.querySelector('#now-title').textContent.startsWith('12.')", timeout=10000)
    assert view.locator("#black-state").is_hidden()
    page.keyboard.press("b")
    view.wait_for_function("!document.querySelector('#black-state').hidden", timeout=10000)
    assert view.locator("#black-state").inner_text() == "schermo nero"
    page.keyboard.press("x")
    view.wait_for_function("document.querySelector('#black-state').hidden", timeout=10000)
    view.close()


def test_the_clicker_blacks_the_screen_from_the_presenters_window_too(open_page):
    """Lecturer's trial (issue 18): the presenter's window takes the focus when it opens, so the
    clicker's keys go there; PageDown moved the main window, but "b" left the projector showing the
    step. "b" (or ".") in the presenter's window blacks the main window, as there; the next key takes
    the black away and does nothing else (the step stays)."""
    page = open_page("#step=8&lang=it")
    view = open_presenter(page, 8)
    view.bring_to_front()
    for key in ("b", "."):
        view.keyboard.press(key)
        page.wait_for_function("!document.querySelector('#blackout').hidden", timeout=10000)
        view.wait_for_function("!document.querySelector('#black-state').hidden", timeout=10000)
        view.keyboard.press("PageDown")                  # any key: the black goes, nothing else
        page.wait_for_function("document.querySelector('#blackout').hidden", timeout=10000)
        view.wait_for_function("document.querySelector('#black-state').hidden", timeout=10000)
        assert page.evaluate("window.lightingExplorer.step") == 8
        assert page.locator("#lesson-part").inner_text().startswith("▼ parte 1 di")    # no part revealed
    view.close()


IN_SIGHT = """(sel) => { const e = document.querySelector(sel), r = e.getBoundingClientRect();
  const hit = document.elementFromPoint((r.left + r.right) / 2, (r.top + r.bottom) / 2);
  return r.width > 0 && r.top >= 0 && r.bottom <= innerHeight && r.right <= innerWidth && !!hit && e.contains(hit); }"""


def test_the_presenter_views_step_controls_and_clock_are_in_sight_at_a_laptops_window_sizes(open_page):
    """Lecturer's trial (issue 18): in the presenter's window at 960x640 (the size it opens at, a
    laptop's window beside the projector) previous and next were below the fold. At 960x640 and
    1280x720, on every step and with step 4's parts shown, previous, next, the counter and the
    clock are in sight without scrolling; the notes scroll in their own box if long."""
    page = open_page("#step=1&lang=it")
    with page.context.expect_page() as opened:
        page.click("#presenter-open")
    view = opened.value
    for width, height in ((960, 640), (1280, 720)):
        view.set_viewport_size({"width": width, "height": height})
        view.bring_to_front()
        view.evaluate("window.scrollTo(0, 0)")
        for n in range(1, len(STEPS) + 1):
            if n > 1:
                view.click("#presenter-next")
            view.wait_for_function(f"document.querySelector('#now-title').textContent.startsWith('{n}.')", timeout=10000)
            if n in (4, 5):                              # its parts shown, a question asked: the longest box; step 5's all four
                for _ in range(3 if n == 4 else 4):
                    view.keyboard.press("PageDown")
                done = "▼ parte 4 di 4" if n == 4 else "▲ tutte e 4"
                view.wait_for_function(f"document.querySelector('#now-parts').textContent === '{done}'", timeout=10000)
                # the part just revealed in sight, its box scrolled to it (the trial: the list stopped at item 3)
                assert view.evaluate(IN_SIGHT, "#parts-shown li:last-child"), (width, height)
            for sel in ("#presenter-prev", "#presenter-next", "#now-count", "#clock"):
                assert view.evaluate(IN_SIGHT, sel), (width, height, n, sel)
            assert view.evaluate("document.scrollingElement.scrollTop") == 0
            assert view.evaluate("document.scrollingElement.scrollHeight <= innerHeight"), (width, height, n)   # one screen: the notes scroll in their box
        view.click("#presenter-prev")                    # back to the first step for the next size
        for _ in range(len(STEPS) - 2):
            view.click("#presenter-prev")
        view.wait_for_function("document.querySelector('#now-title').textContent.startsWith('1.')", timeout=10000)
    view.close()


def test_a_step_opens_its_tennis_balls_as_the_lesson_has_them(open_page):
    """Lecturer's trial (issue 18): back at step 1 (Home) after a walk, the tennis figure kept the
    101.5° tilt dragged the first time, and the next part read "riceve 0/12" under a caption that
    speaks of the balls received. A step opens its balls and their tilt as the lesson has them."""
    page = open_page("#step=1&lang=it")
    tilt, rays = page.locator("#tennis-tilt"), page.locator("#tennis-n")
    start = (tilt.input_value(), rays.input_value())
    b = tilt.bounding_box()                                   # dragged by the mouse, as in class
    page.mouse.move(b["x"] + b["width"] * 0.3, b["y"] + b["height"] / 2)
    page.mouse.down()
    page.mouse.move(b["x"] + b["width"] * 0.6, b["y"] + b["height"] / 2, steps=4)
    page.mouse.up()
    rays.press("ArrowLeft")                                   # and one ray fewer, by its key
    assert (tilt.input_value(), rays.input_value()) != start
    page.locator("#view").focus()
    page.keyboard.press("End")
    page.wait_for_function("window.lightingExplorer.step === 12")
    page.keyboard.press("Home")
    page.wait_for_function("window.lightingExplorer.step === 1")
    assert (tilt.input_value(), rays.input_value()) == start
    assert page.evaluate("[window.lightingExplorer.ui.tilt, window.lightingExplorer.ui.tennis]") == [30, 12]


def test_the_light_direction_d_is_explained_where_it_first_appears(open_page):
    """Step 1's own control "direzione D" says what D is, in sight beside it (the lecture's L is the
    incident ray's direction towards the light, L = -D/|D|), in both languages (the `l` key)."""
    page = open_page("#step=1&lang=it")
    page.locator("#view").focus()
    for lang, words in (("it", "dove viaggia la luce"), ("en", "the way the light travels")):
        if page.evaluate("window.lightingExplorer.ui.lang") != lang:
            page.keyboard.press("l")
        ctl = page.locator("#lesson-controls .ctl", has=page.locator("[data-path='lights.0.direction.0']"))
        hint = ctl.locator(".ctl-hint")
        assert hint.is_visible(), lang
        text = hint.inner_text()
        assert words in text and "L = −D/|D|" in text, text
        box = hint.bounding_box()
        assert box["y"] >= 0 and box["y"] + box["height"] <= 720, box
        at = page.evaluate("([x, y]) => document.elementFromPoint(x, y).closest('.ctl-hint') !== null",
                           [box["x"] + box["width"] / 2, box["y"] + box["height"] / 2])
        assert at, lang


def test_the_direction_hint_follows_the_light_type_chosen_in_the_steps_card(open_page):
    """Student's trial (issue 18): at step 9, the light made a spot in the card's select, D's hint
    still said a directional light's words (L = -D/|D|). It follows the type at once: a spot's D is
    where it points (the lecture's spot_direction, its cone's axis), a directional light's D the way
    its rays travel, L = -D/|D|."""
    page = open_page("#step=9&lang=it")
    kind = page.locator("#lesson-controls select[data-path='lights.0.type']")
    hint = page.locator("#lesson-controls .ctl:has([data-path='lights.0.direction.0']) .ctl-hint")
    for light in ("spot", "directional", "spot", "point", "directional"):
        kind.select_option(light)
        if light == "point":                             # no D: none in the card
            page.wait_for_function("!document.querySelector(\"#lesson-controls [data-path='lights.0.direction.0']\")")
            continue
        text = hint.inner_text()
        if light == "spot":
            assert "dove punta il faretto" in text and "−D/|D|" not in text, text
        else:
            assert "dove viaggia la luce" in text and "L = −D/|D|" in text, text


def test_every_step_has_notes_for_the_lecturer_in_both_languages():
    for s in STEPS:
        assert set(s["notes"]) == {"it", "en"} and all(len(t) > 80 for t in s["notes"].values()), s["scene"]
        assert "?" in s["notes"]["it"] and "?" in s["notes"]["en"], s["scene"]   # the question to ask the room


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


COPY = {}     # "root": the folder static_copy serves (a copy of web/)


@pytest.fixture(scope="module")
def static_copy(tmp_path_factory):
    """A copy of web/ served by `python3 -m http.server`, nothing else."""
    root = tmp_path_factory.mktemp("static") / "web"
    shutil.copytree(WEB, root)
    port = free_port()
    server = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"],
                              cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/"
    COPY["root"] = root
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
    clicker_next(page)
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
    for _ in range(4):
        clicker_next(page)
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
def test_the_clicker_opens_the_lesson_from_a_link_that_never_showed_it(page):
    """Lecturer's trial: a link with the language alone (#lang=it) opens the free explorer, where
    PageDown did nothing and said nothing; the clicker is the lecturer's only control. Outside a
    lesson never shown, the clicker (and Home, End) opens it at its first step; coming in is an undo
    step, as from a left lesson: Ctrl+Z gives the explorer's scene back."""
    open_at(page, "lang=it")
    assert page.evaluate("window.lightingExplorer.step") is None and page.locator("#lesson").is_hidden()
    free = state(page)
    page.locator("#view").focus()
    page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 1 and page.locator("#lesson").is_visible()
    assert page.locator("#lesson-title").inner_text().startswith("1. ")
    page.keyboard.press("Control+z")                     # the explorer's scene back, outside the lesson
    assert page.evaluate("window.lightingExplorer.step") is None and state(page) == free
    page.keyboard.press("End")                           # the lesson left at step 1: the clicker's End goes to the last
    assert page.evaluate("window.lightingExplorer.step") == len(json.loads((WEB / "lesson" / "lesson.json").read_text())["steps"])


def test_an_imported_scene_a_mesh_or_a_scene_link_leaves_the_lesson_and_undo_brings_it_back(page, tmp_path):
    """An imported scene kept step 1's card (its title, the tennis balls); PageDown then PageUp
    destroyed it and Ctrl+Z did not bring it back. Importing, opening a mesh and a scene link leave
    the lesson; coming back is an undo step: Ctrl+Z gives the imported scene back, outside the lesson."""
    assert page.evaluate("window.lightingExplorer.step") == 1
    drawer(page).set_input_files("#import-scene", str(SCENES / "flat-cube.json"))
    page.wait_for_function("window.lightingExplorer.scene.mesh.shape === 'cube'")
    imported = state(page)
    assert page.evaluate("window.lightingExplorer.step") is None
    assert page.locator("#lesson").is_hidden() and page.locator("#lesson-figure #tennis-figure").count() == 0
    page.click("#drawer-close")
    page.keyboard.press("PageDown")                      # the clicker: back at the step it was left at
    page.keyboard.press("PageDown")
    page.keyboard.press("PageUp")
    assert page.evaluate("window.lightingExplorer.step") == 1 and state(page) != imported
    page.keyboard.press("Control+z")                     # the scene the lesson replaced, outside it
    assert state(page) == imported
    assert page.evaluate("window.lightingExplorer.step") is None and page.locator("#lesson").is_hidden()
    page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 1
    (tmp_path / "square.obj").write_bytes(b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    page.set_input_files("#open-mesh", str(tmp_path / "square.obj"))
    page.wait_for_function("window.lightingExplorer.scene.mesh.file === 'square.obj'")
    assert page.evaluate("window.lightingExplorer.step") is None
    page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 1
    page.wait_for_function("/(^#|&)step=1(&|$)/.test(location.hash)")   # the page has written its link (50 ms later)
    page.evaluate("""() => { const p = new URLSearchParams(location.hash.slice(1));   // a scene link, no step
      p.delete("step"); location.hash = p.toString(); }""")
    page.wait_for_function("window.lightingExplorer.step === null")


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
    assert step_box.locator('[data-path="lights.0.direction.0"]').count() >= 1   # its D in the step, now that its type uses one
    assert step_box.locator('[data-path="lights.0.position.0"]').count() == 0    # and its position aside, in the drawer


@pytest.mark.opens_page
def test_step_6_is_blinn_phong_in_its_equation_and_its_controls_all_act(page):
    """Step 6 is titled Blinn-Phong while its scene was Phong (the equation said (R·V)^n), and it
    offered the specular model's menu, which a Phong | Blinn-Phong split ignores; step 12 offered
    the shading's beside vertex | fragment. Each step's controls change its picture. (Its equation
    writes the two models its halves draw, Phong's R·V only beside Blinn-Phong's N·H: a later trial.)"""
    open_at(page, "step=6")
    assert state(page)["specular_model"] == "blinn-phong"
    equation = page.locator("#equation").inner_text()
    assert "\N{MATHEMATICAL ITALIC CAPITAL H}" in equation and page.evaluate(FACTORS) == ["R·V|N·H^n"]
    lesson = json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))
    for n, s in enumerate(lesson["steps"], 1):
        forced = {"vertex-fragment": "shading", "flat-vertex": "shading", "flat-fragment": "shading",
                  "phong-blinn": "specular_model"}.get((s.get("ui") or {}).get("compare"))
        assert forced not in s["controls"], (n, forced)


# Step 8, the lecture's slide "Materiali...": its twelve rows in the slide's order (the slide's
# "Polished Brass" is the source's Polished Bronze), written out here from the lecture by hand.
SLIDE = ["Emerald", "Jade", "Obsidian", "Pearl", "Ruby", "Turquoise", "Black Plastic", "Black Rubber",
         "Brass", "Bronze", "Polished Bronze", "Chrome"]
# The coloured plastics and rubbers of the same classic set, with their names in both languages.
NEW_PRESETS = {"Cyan Plastic": "plastica ciano", "Green Plastic": "plastica verde", "Red Plastic": "plastica rossa",
               "White Plastic": "plastica bianca", "Yellow Plastic": "plastica gialla", "Cyan Rubber": "gomma ciano",
               "Green Rubber": "gomma verde", "Red Rubber": "gomma rossa", "White Rubber": "gomma bianca",
               "Yellow Rubber": "gomma gialla"}


def material_rows():
    """{name: row} of the contract's material table (web/data/materials.tsv), read as a file."""
    lines = [line for line in (WEB / "data" / "materials.tsv").read_text("utf-8").splitlines()
             if line.strip() and not line.startswith("#")]
    head = lines[0].split("\t")
    return {r["name"]: r for r in (dict(zip(head, line.split("\t"))) for line in lines[1:])}


@pytest.mark.opens_page
def test_step_8_opens_its_table_from_its_title_each_time(open_page):
    """Lecturer's trial (issue 18): back at step 8 after a walk, its table stayed scrolled as it was
    left (its title and the emerald row out of sight, a half row of numbers under the sticky head).
    The step opens its table from the top each time; its material's row is still in sight."""
    page = open_page("#step=8&lang=it")
    slide = page.locator("#material-slide")
    b = slide.bounding_box()
    page.mouse.move(b["x"] + b["width"] / 2, b["y"] + b["height"] / 2)
    page.mouse.wheel(0, 2000)                               # the table scrolled to its end
    page.wait_for_function("document.querySelector('#material-slide').scrollTop > 0")
    page.locator("#view").focus()
    page.keyboard.press("End")
    page.wait_for_function("window.lightingExplorer.step === 12")
    for key in ("8", "Enter"):                              # back by the step's number
        page.keyboard.press(key)
    page.wait_for_function("window.lightingExplorer.step === 8")
    page.wait_for_timeout(300)
    assert page.evaluate("document.querySelector('#material-slide').scrollTop") == 0
    title = page.locator("#material-slide caption").bounding_box()
    assert title["y"] >= slide.bounding_box()["y"]


def test_step_8_shows_the_lectures_table_with_its_numbers(page):
    """Step 8 named the twelve materials but never showed the slide's numbers, and the slide's
    transcription errors were explained only in a data file. The step shows the table as the
    slide does (material, k_a, k_d, k_s as R, G, B, and n, in the slide's order), each number the
    contract's, readable at 1280x720, with a line on where the slide's copy differs."""
    open_at(page, "step=8")
    table = page.locator("#material-slide table.material-table")
    assert table.is_visible()
    rows = table.locator("tbody tr").evaluate_all(
        "rs => rs.map((r) => [r.dataset.material, ...[...r.cells].map((c) => c.innerText.trim())])")
    assert [r[0] for r in rows] == SLIDE
    contract = material_rows()
    for name, shown, ka, kd, ks, n in rows:
        want = contract[name]
        assert want["seed"] == "yes", name
        for cell, key in ((ka, "ambient"), (kd, "diffuse"), (ks, "specular")):
            assert [float(v) for v in cell.split()] == [float(want[f"{key}_{c}"]) for c in "rgb"], (name, key, cell)
        assert float(n) == float(want["shininess"]), (name, n)
    assert rows[0][1] == "smeraldo" and rows[10][1] == "bronzo lucido"          # the names in Italian
    heads = table.locator("thead th").all_inner_texts()
    assert [h.replace("\n", "").strip() for h in heads] == ["materiale", "ka", "kd", "ks", "n"]
    # readable: a column beside the view (never over the object), on screen, nothing cut across
    # (its rows scroll), no smaller than 16 px (tests/test_presentation.py measures it as a room reads)
    slide, view = page.locator("#material-slide").bounding_box(), page.locator("#view").bounding_box()
    assert slide["x"] + slide["width"] <= view["x"], (slide, view)
    assert slide["x"] >= 0 and slide["y"] >= 0 and slide["y"] + slide["height"] <= 720, slide
    assert page.evaluate("(e => e.scrollWidth <= e.clientWidth)(document.querySelector('#material-slide'))")
    assert min(table.locator("td").evaluate_all("cs => cs.map((c) => parseFloat(getComputedStyle(c).fontSize))")) >= 16
    note = page.locator("#material-slide .material-slide-note").inner_text()
    for words in ("Polished Brass", "0.744597", "0.774597", "11.204", "11.264"):
        assert words in note, (words, note)


def highlight_saturations(page, preset):
    """The preset picked in the step's own controls; (saturation of the brightest pixel, of that
    pixel with the specular term off (key s), of the specular term alone's brightest pixel (keys
    a and d off)): 0 for white or grey, 1 for a pure colour."""
    drawer(page).locator('#lesson-controls select[data-path="material.preset"]').select_option(preset)
    page.keyboard.press("Escape")
    page.locator("#view").focus()
    assert state(page)["material"]["preset"] == preset
    sat = lambda px: float((px.max() - px.min()) / max(px.max(), 1))
    full = pixels(page)[..., :3].astype(float)
    peak = np.unravel_index(full.sum(-1).argmax(), full.shape[:2])
    page.keyboard.press("s")
    body = pixels(page)[..., :3].astype(float)[peak]
    page.keyboard.press("s")
    page.keyboard.press("a")
    page.keyboard.press("d")
    spec = pixels(page)[..., :3].astype(float)
    page.keyboard.press("a")
    page.keyboard.press("d")
    assert state(page)["terms"] == {"ambient": True, "diffuse": True, "specular": True, "emission": True}
    return sat(full[peak]), sat(body), sat(spec[np.unravel_index(spec.sum(-1).argmax(), spec.shape[:2])])


@pytest.mark.opens_page
def test_step_8_plastic_has_a_white_highlight_and_metal_a_tinted_one(page):
    """"Make it plastic, then metal" failed: the lecture's only plastic is black. The coloured
    plastics of the same classic set are in the step's preset menu, named in both languages, and
    picked there a red plastic's highlight is white (k_s grey: the light's colour) while polished
    copper's keeps the metal's colour (k_s coloured)."""
    open_at(page, "step=8")
    menu = page.locator('#lesson-controls select[data-path="material.preset"]')
    assert page.locator('#lesson-controls [data-path]').first.get_attribute("data-path") == "material.preset"
    named = lambda: dict(menu.locator("option").evaluate_all("os => os.map((o) => [o.value, o.textContent])"))
    italian = named()
    for name, words in NEW_PRESETS.items():
        assert italian[name] == words, (name, italian.get(name))
    assert set(NEW_PRESETS) <= set(material_rows())
    caption = card_words(page, 8)
    assert "plastica rossa" in caption and "rame lucido" in caption and "n alto" in caption
    full, body, alone = highlight_saturations(page, "Red Plastic")
    assert alone < 0.2, alone                     # the specular term alone: white
    assert full < 0.5 * body, (full, body)        # the highlight whitens the red
    full, body, alone = highlight_saturations(page, "Polished Copper")
    assert alone > 0.6, alone                     # the specular term alone: copper-coloured
    assert full > 0.8 * body, (full, body)        # the highlight keeps the metal's colour
    page.keyboard.press("l")                      # English
    english = named()
    for name in NEW_PRESETS:
        assert english[name] == name, (name, english[name])
# ---------------------------------------------------------------------------------------------
# Steps 9 and 11: the light's geometry drawn over the view (the L field, the spot's cone)

def canvas_css(page):
    """(drawing-buffer w, h, CSS width, CSS height) of the view."""
    return page.evaluate("(() => { const c = document.getElementById('view'), b = c.getBoundingClientRect();"
                         " return [c.width, c.height, b.width, b.height]; })()")


def projected(page, point, w=1.0):
    """A world point (w = 1) or direction (w = 0, its vanishing point) on the view, in CSS pixels
    from the canvas's top left, through the reference's own camera matrices."""
    from reference.transforms import projection_matrix, view_matrix
    camera = state(page)["camera"]
    bw, bh, cw, ch = canvas_css(page)
    clip = projection_matrix(camera, bw, bh) @ view_matrix(camera) @ np.array([*point, w], float)
    ndc = clip[:2] / clip[3]
    return np.array([(ndc[0] + 1) / 2 * cw, (1 - ndc[1]) / 2 * ch])


def field_shafts(page):
    """The L field's arrows as drawn: [(x0, y0, x1, y1)] of each shaft (CSS pixels)."""
    return np.array(page.eval_on_selector_all(
        ".light-guides [data-field] line:last-of-type",
        "ls => ls.map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a))))"), float).reshape(-1, 4)


def distances_to(shafts, point):
    """Each shaft's line's distance to a point, pixels (shafts shorter than 4 px left out)."""
    d = shafts[:, 2:] - shafts[:, :2]
    length = np.hypot(d[:, 0], d[:, 1])
    keep = length > 4
    d, p0 = d[keep] / length[keep, None], shafts[keep, :2]
    r = point - p0
    return np.abs(r[:, 0] * d[:, 1] - r[:, 1] * d[:, 0])


def contrast(a, b):
    """WCAG contrast ratio of two sRGB colours (0-255)."""
    def lum(c):
        c = np.asarray(c, float) / 255
        c = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
        return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
    hi, lo = sorted([lum(a), lum(b)], reverse=True)
    return (hi + 0.05) / (lo + 0.05)


def rgba(text):
    """'rgb(r, g, b)' or 'rgba(r, g, b, a)' -> (r, g, b, a)."""
    parts = [float(x) for x in text[text.index("(") + 1:-1].split(",")]
    return (*parts[:3], parts[3] if len(parts) == 4 else 1.0)


@pytest.mark.opens_page
def test_step_9_draws_the_l_field_parallel_or_converging_with_the_type_and_stays_readable(page):
    """Step 9 showed one probe at a time; its point light has no attenuation, unsaid; turned
    directional, the plane went flat white and the status line unreadable over it. Now a field of
    L arrows over the plane converges on the point light and turns parallel (one vanishing point)
    with the type menu; the caption says the fall-off is N·L alone; the plane is not saturated
    and the status line keeps 7:1 over any picture."""
    open_at(page, "step=9")
    caption = card_words(page, 9)
    assert "N·L" in caption and "attenuazione" in caption
    assert state(page)["lights"][0]["attenuation"] == [1, 0, 0]          # what the caption says
    shafts = field_shafts(page)
    assert len(shafts) >= 16
    bulb = projected(page, state(page)["lights"][0]["position"])
    assert distances_to(shafts, bulb).max() < 2.0                       # they meet at the bulb
    drawer(page)
    page.locator('#lesson-controls select[data-path="lights.0.type"]').select_option("directional")
    page.keyboard.press("Escape")
    page.wait_for_timeout(100)
    light = state(page)["lights"][0]
    shafts = field_shafts(page)
    assert len(shafts) >= 16
    towards = -np.array(light["direction"], float)
    # parallel on the screen too (lecturer's trial, issue 18: perspective fanned them out from their
    # vanishing point): a light at infinity, drawn as an orthographic cue, L's direction at the plane's centre
    d = shafts[:, 2:] - shafts[:, :2]
    angles = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
    centre, along = projected(page, [0, 0, 0]), projected(page, 0.3 * towards)
    expected = np.degrees(np.arctan2(*(along - centre)[::-1]))
    assert np.abs((angles - expected + 180) % 360 - 180).max() <= 1.0, (angles, expected)
    assert distances_to(shafts, projected(page, light["position"])).max() > 20   # not at a point
    lit = pixels(page)
    covered = lit[..., 3] == 255
    assert (lit[covered][:, :3].max(axis=1) < 250).mean() > 0.5, "the plane saturates under the sun"
    text = page.evaluate("getComputedStyle(document.getElementById('status')).color")
    back = page.evaluate("getComputedStyle(document.getElementById('status')).backgroundColor")
    fg, bg = rgba(text), rgba(back)
    for under in ((0, 0, 0), (255, 255, 255)):                           # over any picture
        seen = [bg[3] * bg[i] + (1 - bg[3]) * under[i] for i in range(3)]
        assert contrast(fg[:3], seen) >= 7.0, (text, back, under)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOTS / "step-09-directional.png"))
    drawer(page).locator('#lesson-controls select[data-path="lights.0.type"]').select_option("point")
    page.wait_for_timeout(100)
    bulb = projected(page, state(page)["lights"][0]["position"])
    assert distances_to(field_shafts(page), bulb).max() < 2.0            # back to the bulb


def test_step_9s_own_controls_follow_the_light_type(open_page):
    """Lecturer's trial 4 (step 9): the light turned "direzionale" in the step's own card, the card
    still offered "posizione P_l" and no direction. Through the card's type menu: a directional
    light shows its direction D and no position, a point light its position and no direction, a
    spot both."""
    page = open_page("#step=9&lang=it")
    card = page.locator("#lesson-controls")
    shown = lambda field: card.locator(".ctl", has=page.locator(f'[data-path^="lights.0.{field}"]')).locator("visible=true").count() > 0
    assert shown("position") and not shown("direction")                  # the step's bulb
    for kind, position, direction in (("directional", False, True), ("spot", True, True), ("point", True, False)):
        card.locator('select[data-path="lights.0.type"]').select_option(kind)
        page.wait_for_timeout(100)
        assert state(page)["lights"][0]["type"] == kind
        assert (shown("position"), shown("direction")) == (position, direction), kind


BADGES_AND_LABELS = """() => {
  const box = (r) => [r.left, r.top, r.right, r.bottom];
  const badges = [...document.querySelectorAll('.gizmo')].map((g) => {
    const r = g.getBoundingClientRect(), cx = (r.left + r.right) / 2, cy = (r.top + r.bottom) / 2;
    const half = 0.8 * parseFloat(getComputedStyle(g).fontSize) + 2;      // its badge: 1.6em across, a 2-px rim
    return [cx - half, cy - half, cx + half, cy + half]; });
  const labels = [...document.querySelectorAll('.vector-label')].map((l) => [l.textContent, box(l.getBoundingClientRect())]);
  return { badges, labels }; }"""


@pytest.mark.parametrize("n", [4, 5, 9])
def test_a_vectors_name_is_kept_off_the_light_handles_badge(page, n):
    """Issue 18: the light handle's "1" badge covered the L label at steps 4 and 9 (view/arrows.js
    placeLabels kept the names apart from each other and the arrows, not from the handles)."""
    open_at(page, f"step={n}")
    if n != 5:                                                           # its first question, then its answer with the probe
        page.locator("#lesson-caption").click()
        for _ in range(2):
            page.keyboard.press("PageDown")
        assert hook(page, "step") == n
    page.wait_for_function("document.querySelectorAll('.vector-label').length > 0")
    seen = page.evaluate(BADGES_AND_LABELS)
    assert seen["badges"] and seen["labels"]
    hit = [(name, b) for name, (x0, y0, x1, y1) in seen["labels"] for b in seen["badges"]
           if x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1]
    assert hit == [], hit


def cone_rim(page):
    """The spot cone's rim as drawn: (k, 2) points, CSS pixels."""
    d = page.get_attribute(".light-guides .spot-rim", "points")
    return np.array([[float(v) for v in p.split(",")] for p in d.split()], float)


@pytest.mark.opens_page
def test_step_11_draws_the_cone_and_the_probe_gives_and_marks_the_angle(page):
    """Step 11 drew no cone and its probe no angle; its caption said "angolo di taglio" and its
    control "angolo di apertura". The cone's rim follows the cutoff and the direction, the probe
    gives the angle between -L and the axis and the spot plot marks it, one word for the cutoff."""
    open_at(page, "step=11")
    caption = page.locator("#lesson-caption").inner_text()
    word = "angolo di taglio (semi-apertura del cono)"
    assert word in caption and "muovili" not in caption and "variali" in caption
    drawer(page)
    control = page.locator("#lesson-controls .ctl", has=page.locator('[data-path="lights.0.cutoff"]')).first
    assert word in control.inner_text()
    rim = cone_rim(page)
    width = np.ptp(rim[:, 0])
    box = page.locator('#lesson-controls [data-path="lights.0.cutoff"][data-role="number"]')
    box.fill("35")
    box.blur()
    page.wait_for_timeout(100)
    assert state(page)["lights"][0]["cutoff"] == 35
    wider = cone_rim(page)
    assert np.ptp(wider[:, 0]) > 1.2 * width                              # the rim grows with the cutoff
    aim = page.locator('#lesson-controls [data-path="lights.0.direction.0"][data-role="number"]')
    aim.fill("-0.3")
    aim.blur()
    page.wait_for_timeout(100)
    assert np.linalg.norm(cone_rim(page).mean(axis=0) - wider.mean(axis=0)) > 20   # and the axis
    page.keyboard.press("Escape")
    page.wait_for_timeout(300)
    bw, bh, cw, ch = canvas_css(page)
    spot = state(page)["lights"][0]
    hit = projected(page, np.array(spot["position"]) + 1.6 * np.array(spot["direction"]))   # inside the cone
    probe = click_pixel(page, int(hit[0] * bw / cw), int(hit[1] * bh / ch))
    assert probe is not None
    axis = np.array(spot["direction"], float) / np.linalg.norm(spot["direction"])
    angle = np.degrees(np.arccos(np.dot(-np.array(probe["lights"][0]["L"]), axis)))
    assert 0 < angle < spot["cutoff"]
    assert f"{angle:.1f}°" in page.locator("#probe-values").inner_text()
    plot = page.locator('[data-plot="spot"] svg')
    frame = {k: float(plot.locator("rect.frame").get_attribute(k)) for k in ("x", "width")}
    top = float(plot.locator("text.tick-label").evaluate_all(
        "ts => Math.max(...ts.map((t) => Number(t.textContent)).filter((v) => v > 1))"))
    mark = float(plot.locator(".probe-line").first.get_attribute("x1"))
    assert abs(mark - (frame["x"] + angle / top * frame["width"])) < 0.5   # at that angle on the plot
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOTS / "step-11-cone.png"))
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
            # the step's scene has an I_ga (0.2): "la lezione non la usa" had the lecturer say it was unused
            assert any(state(page)["global_ambient"]) and "ogni pixel" in shown["notes"][0] and "non la usa" not in shown["notes"][0], shown
            assert page.locator("#equation .note").is_visible()
        else:
            assert shown["notes"] == [], (n, shown)
        if n < len(STEPS):
            clicker_next(page)
    page.click("#lesson-exit")                            # the free explorer: the whole equation
    shown = page.evaluate(EQUATION_PARTS)
    assert set(shown["subs"]) == TOTAL | {"att_i", "spot_i"} and shown["words"] == [] and shown["notes"] == [], shown


# The specular factors the equation writes, in its order: "R·V^n" for (R·V)^n, "R·V|N·H^n" for (R·V | N·H)^n.
FACTORS = """() => [...document.querySelectorAll('#equation msup')].map((e) => e.children[0].textContent.replace(/[()\\s]/g, '') + '^' + e.children[1].textContent)
  .filter((f) => /^(R·V|N·H)/.test(f))"""


@pytest.mark.opens_page
def test_step_6s_equation_writes_both_models_it_compares(page):
    """A trial: step 6 draws Phong (left) beside Blinn-Phong (right), and its equation wrote only
    the scene's (N·H)^n. Where a split draws the two models and no half is probed, the specular
    factor is both, in the halves' order; a probe on a half writes that half's alone."""
    open_at(page, "step=5&lang=it")
    clicker_next(page)
    assert hook(page, "step") == 6 and hook(page, "ui")["compare"] == "phong-blinn"
    assert page.evaluate(FACTORS) == ["R·V|N·H^n"]                      # (R·V | N·H)^n: Phong's | Blinn-Phong's
    w, h = hook(page, "viewSize")
    click_pixel(page, w * 0.75, h * 0.5)                               # the right half's sphere: Blinn-Phong's
    assert hook(page, "probe") is not None
    page.wait_for_function(f"({FACTORS})().join() === 'N·H^n'")


def test_step_3_is_the_lecture_s_without_and_with_side_by_side(page):
    """The lecture's slide is "senza | con" side by side; the step showed one view and a key. The
    step opens split, ambient off on the left, on on the right, each half says which, and the
    caption says why ambient alone is flat (a constant: neither N, L nor V)."""
    page.locator("body").click(position={"x": 5, "y": 5})
    clicker_next(page)
    clicker_next(page)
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
    caption = card_words(page, 3)
    assert "grossolan" in caption and "grezz" not in caption
    for said in ("senza", "con", "N", "L", "V", "costante"):
        assert said in caption, (said, caption)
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
    readout = lambda: page.locator("#lesson-figure #tennis-figure .tennis-readout").inner_text()   # the page's text under it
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
    by the page's own button that leaves the lesson (it promises nothing the page does not have)."""
    page = open_page("#step=12")
    for lang, words in (("it", ("esploratore libero",)), ("en", ("free explorer",))):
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
        count = page.locator("#lesson-controls .ctl:visible").count()   # a light's field its type uses
        assert count > 0 or not STEPS[n - 1]["controls"], n
        for i in range(count):
            before = pixels(page)
            moved = move(page, page.locator("#lesson-controls .ctl:visible").nth(i))
            if np.array_equal(pixels(page), before):
                still.append((n, moved))
            # the step afresh: away and back, by the clicker's keys (the drawer covers the buttons;
            # PageDown shows a step's parts first)
            if n == 1:
                clicker_next(page)
                page.keyboard.press("PageUp")
            else:
                page.keyboard.press("PageUp")
                clicker_next(page)
        if n < len(STEPS):
            clicker_next(page)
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
    caption = card_words(page, 5)
    assert "k_s·I_s" in caption and "R" in caption and "V" in caption
    groups = page.locator(".vector-arrows")
    assert groups.count() == len(ROW)                              # one set per sphere, no click needed
    scene = state(page)
    peak = np.array(scene["material"]["specular"]) * np.array(scene["lights"][0]["specular"])
    px = pixels(page)
    w = px.shape[1]
    # each sphere's panel as the page drew it (a row of four, or two rows of two: view/views.js)
    rects = [p["rect"] for p in page.evaluate("window.lightingExplorer.panels")]
    assert len(rects) == len(ROW)
    angles = []
    for i, n in enumerate(ROW):
        svg = groups.nth(i)
        assert sorted(svg.locator("g[data-vector]").evaluate_all("gs => gs.map((g) => g.dataset.vector)")) == ["L", "N", "R", "V"]
        x0, y0 = svg.locator("g[data-vector=R] line").first.evaluate("(l) => [Number(l.getAttribute('x1')), Number(l.getAttribute('y1'))]")
        box, sbox = page.locator("#view").bounding_box(), svg.bounding_box()
        page.mouse.click(sbox["x"] + x0, sbox["y"] + y0)          # a real click where the arrows start
        page.wait_for_function("window.lightingExplorer.probe !== null")
        probe = hook(page, "probe")
        cx, cy = (sbox["x"] + x0 - box["x"]) * w / box["width"], (sbox["y"] + y0 - box["y"]) * px.shape[0] / box["height"]
        rx, ry, rw, rh = rects[i]
        assert rx <= cx < rx + rw and ry <= cy < ry + rh, (i, cx, cy, rects[i])   # on this sphere
        assert 0.25 < probe["lights"][0]["specular"] < 0.75, (n, probe["lights"][0])
        angles.append(np.degrees(np.arccos(probe["lights"][0]["RdotV"])))
        # the lobe plot marks the probed pixel: at its angle α from R, on its sphere's lobe ((cos α)^n)
        # the plot's axis R: the vertical tick from the lobes' origin, as long as the radius r
        geo = lobe.locator("svg").evaluate("""(s) => { const a = s.querySelectorAll('line.tick')[1], m = s.querySelector('circle.probe-mark');
            return m && [+a.getAttribute('x1'), +a.getAttribute('y1'), +a.getAttribute('y2'), +m.getAttribute('cx'), +m.getAttribute('cy')]; }""")
        assert geo is not None, "no mark on the lobe plot"
        cx, cy, top, mx, my = geo
        alpha, v = np.arccos(probe["lights"][0]["RdotV"]), max(probe["lights"][0]["RdotV"], 0) ** n
        r = cy - top
        assert abs(abs(mx - cx) - r * v * np.sin(alpha)) < 0.5 and abs((cy - my) - r * v * np.cos(alpha)) < 0.5, (n, geo)
        # the highlight's peak: from the brightest pixels' centre (at n = 1 a wide white blob,
        # diffuse and specular clamped together), uphill in what the probe reads
        band = px[ry:ry + rh, rx:rx + rw, :3].astype(int).sum(axis=2)
        ys, xs = np.nonzero(band >= band.max() - 3)
        at = (rx + int(xs.mean()), ry + int(ys.mean()))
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
    formula; the caption (after its questions' answers, which it must not give first) says why
    (N·H's angle about half R·V's) and that n about 4 times larger matches; the view bar's "n × 4" box sets the Blinn half's n to 4 n, and the two highlights'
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
    assert "risultati simili" in caption and "metà" not in caption and "3.55" not in caption   # the votes first
    left, right = highlight_sizes(pixels(page))
    assert right > 2 * left, (left, right)
    page.locator("#blinn-match").check()                           # the view bar's "n × 4"
    assert hook(page, "ui")["blinnMatch"] is True
    left, right = highlight_sizes(pixels(page))
    assert abs(right - left) < 0.25 * left, (left, right)
    assert page.locator(".panel-label").all_text_contents()[1].endswith("n × 4 = 120")
    page.locator("#view").focus()
    for _ in range(4):                                              # the two questions, each asked and answered
        page.keyboard.press("PageDown")
    card = caption + " " + page.locator("#lesson-reveals").inner_text()
    assert "metà" in card and "3.55" in card and "4 volte" in card, card   # why, and n about 4 times larger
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
    ay = np.polyfit([t["y"] for t in ys], [t["v"] for t in ys], 1)     # a y label's y is its tick's (centred on it by dy)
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
    assert page.locator("#compare option:checked").inner_text() == "1/d² | min(…, 1)"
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
    # above the top, where 1/d^2 > it (d = 1 lies on the top itself: read back to within float rounding)
    assert physical[~inside, 1].min() >= plot["y_top"] - 1e-9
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
    assert abs(probe["readout"]["lights"][0]["d"] - d) < 1e-3, (probe["readout"]["lights"][0]["d"], d)
    fig = page.locator('#lesson-figure [data-plot="attenuation"]')
    plot = read_plot(fig)
    assert len(plot["marks"]) == 2
    c = scene["lights"][0]["attenuation"]
    for m in plot["marks"]:
        assert abs(m["d"] - d) < 0.01, (m, d)
        expected = 1 / d ** 2 if "physical" in m["cls"] else lecture_att(d, c)
        assert abs(m["f"] - min(expected, plot["y_top"])) < 0.01, (m, expected)
    assert f"d = {d:.3f}" in fig.inner_text()


def test_the_probe_speaks_of_n_only_where_something_is_specular(open_page):
    """Step 4 (diffuse alone, k_s = 0) probed read "n = 0, (N·H)^0 = 1" (a lecturer's trial): a
    factor of a term the scene does not have. Where k_s is zero or the term is off, the probe's
    numbers leave n out; at step 5 (specular) they give it."""
    page = open_page("#step=4&lang=it")
    w, h = page.evaluate("[window.lightingExplorer.renderer.gl.drawingBufferWidth, window.lightingExplorer.renderer.gl.drawingBufferHeight]")
    assert click_pixel(page, w // 2, h // 2) is not None
    text = re.sub(r"\s+", "", page.locator("#probe-values").text_content())
    assert "max(" in text and not re.search(r"(?<![A-Za-z])n=", text), text
    clicker_next(page)
    page.wait_for_function("window.lightingExplorer.step === 5")
    rx, ry, rw, rh = page.evaluate("window.lightingExplorer.panels")[0]["rect"]   # the first sphere's panel, n = 1
    assert click_pixel(page, rx + rw // 2, ry + rh // 2) is not None
    assert re.search(r"(?<![A-Za-z])n=1,", re.sub(r"\s+", "", page.locator("#probe-values").text_content()))


# ---------------------------------------------------------------------------------------------
# The lecturer's own lessons: ?lesson=URL, "add this view as a step", build.py lesson check

def own_step(scene, title, caption, **more):
    """A step of a lecturer's lesson (docs/lesson-format.md): scene (a file name beside the lesson,
    or the scene itself), title and caption in both languages."""
    return {"scene": scene, "title": {"it": title[0], "en": title[1]},
            "caption": {"it": caption[0], "en": caption[1]}, "ui": {"view": "single"}, "panel": None,
            "controls": [], **more}


def write_own_lesson(folder, steps, scenes=("all-terms.json", "flat-teapot.json")):
    """lesson.json of `steps` in `folder`, with the golden scenes `scenes` copied beside it."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in scenes:
        shutil.copy(SCENES / name, folder / name)
    (folder / "lesson.json").write_text(json.dumps({"steps": steps}, ensure_ascii=False, indent=2), "utf-8")
    return folder / "lesson.json"


TWO_STEPS = [own_step("all-terms.json", ("Tutti i termini", "All the terms"), ("Ambiente, diffusa, speculare.", "Ambient, diffuse, specular.")),
             own_step("flat-teapot.json", ("La teiera piatta", "The flat teapot"), ("Una normale per faccia.", "One normal a face."),
                      ui={"view": "split", "compare": "flat-fragment"}, panel="equation", controls=["shading"],
                      notes={"it": "Chiedete alla classe.", "en": "Ask the room."})]


def golden(name):
    scene = load_scene(SCENES / name)
    scene.pop("name")
    return scene


def open_own(browser, url, address):
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    page.goto("about:blank")
    page.goto(url + "index.html" + address)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return page


def test_an_own_lesson_opens_by_link_and_pagedown_walks_it(browser, static_copy):
    """?lesson=mine/lesson.json (relative to the page; its scenes relative to it): the lecturer's two
    steps, not the built-in lesson's twelve, each with its scene, words and view; PageDown steps."""
    write_own_lesson(COPY["root"] / "mine", TWO_STEPS)
    browser.console_errors.clear()
    page = open_own(browser, static_copy, "?lesson=mine/lesson.json")
    assert hook(page, "error") is None and hook(page, "step") == 1
    assert len(hook(page, "lesson")) == 2
    assert hook(page, "scene") == golden("all-terms.json")
    assert page.locator("#lesson-title").inner_text() == "1. Tutti i termini"
    assert page.locator("#lesson-count").inner_text().endswith("2")
    clicker_next(page)
    assert hook(page, "step") == 2 and hook(page, "scene") == golden("flat-teapot.json")
    assert page.locator("#lesson-title").inner_text() == "2. La teiera piatta"
    assert hook(page, "ui")["view"] == "split" and hook(page, "ui")["compare"] == "flat-fragment"
    assert page.locator("#lesson-figure #equation").count() == 1       # the step's panel beside its caption
    assert page.locator("#lesson-figure #equation math").count() >= 1   # the whole equation: this lesson teaches no parts
    assert page.locator("#summary-open").is_hidden()                    # no question asked: no summary of them
    page.keyboard.press("PageDown")
    assert hook(page, "step") == 2 and page.locator("#summary").is_hidden()
    page.screenshot(path=str(SCREENSHOTS / "own-lesson-it.png"))
    assert browser.console_errors == []


def test_an_own_lesson_with_a_broken_step_opens_the_rest_and_says_which_and_why(browser, static_copy):
    """Step 2 of three names a panel the page has not and step 3 a scene file that is not there: the
    page says so (the step, the key, the value) and opens step 1 alone, in English and in Italian."""
    broken = [TWO_STEPS[0], {**TWO_STEPS[1], "panel": "teapots"}, {**TWO_STEPS[1], "scene": "nowhere.json"}]
    write_own_lesson(COPY["root"] / "broken", broken)
    for lang, words in (("en", ("step 2", "panel", '"teapots"', "step 3", "nowhere.json")),
                        ("it", ("passo 2", "panel", '"teapots"', "passo 3", "nowhere.json"))):
        browser.console_errors.clear()
        page = open_own(browser, static_copy, f"?lesson=broken/lesson.json#lang={lang}")
        assert hook(page, "step") == 1 and len(hook(page, "lesson")) == 1
        assert hook(page, "scene") == golden("all-terms.json")
        said = page.locator("#messages").inner_text()
        for w in words:
            assert w in said, (w, said)
        # step 2's line is the one build.py lesson check words (reference/lesson.py, the same words)
        step_2 = [format_lesson_error(n, e, lang) for n, e in check_lesson(COPY["root"] / "broken" / "lesson.json") if n == 2]
        assert "broken/lesson.json: " + "; ".join(step_2) in hook(page, "messages")
        assert said.count("\n") >= 1      # one line per broken step
        # the browser's own line for the scene file that is not there, and nothing else
        assert [e for e in browser.console_errors if "404" not in e] == [], browser.console_errors


def test_a_lesson_that_is_not_there_or_not_a_lesson_is_said_and_the_page_opens(browser, static_copy):
    (COPY["root"] / "notalesson.json").write_text('{"steps": 3}', "utf-8")
    for address, word in (("?lesson=missing.json#lang=en", "missing.json"), ("?lesson=notalesson.json#lang=en", "steps"),
                          ("?lesson=https://example.com/lesson.json#lang=en", "example.com")):
        browser.console_errors.clear()
        page = open_own(browser, static_copy, address)
        assert hook(page, "step") is None and hook(page, "error") is not None
        assert word in page.locator("#messages").inner_text()


def test_add_this_view_as_a_step_builds_a_lesson_that_opens_by_link(browser, static_copy, tmp_path):
    """In the drawer, "add this view as a step" twice (the scene, view and compare on screen, the title
    and caption typed in its form), then the download; the file, put beside the page and opened
    with ?lesson=, gives the same two steps: same scenes, views, words."""
    browser.console_errors.clear()
    page = open_own(browser, static_copy, "?scene=scenes/all-terms.json#lang=it")
    drawer(page).click("#lesson-maker summary")
    page.fill("#lesson-maker-title", "Tutti i termini")
    page.fill("#lesson-maker-caption", "Guardate il riflesso.")
    page.select_option("#lesson-maker-panel", "equation")
    first = state(page)
    page.click("#lesson-maker-add")
    assert "1" in page.locator("#lesson-maker-count").inner_text()
    page.select_option('select[data-path="mesh.shape"]', "cube")
    page.select_option("#view-mode", "split")
    page.select_option("#compare", "phong-blinn")
    page.fill("#lesson-maker-title", "Il cubo")
    page.fill("#lesson-maker-caption", "Phong e Blinn-Phong.")
    page.select_option("#lesson-maker-panel", "")
    page.screenshot(path=str(SCREENSHOTS / "lesson-maker-it.png"))
    second = state(page)
    assert second != first
    page.click("#lesson-maker-add")
    assert "2" in page.locator("#lesson-maker-count").inner_text()
    with page.expect_download() as got:
        page.click("#lesson-maker-download")
    saved = COPY["root"] / "built" / "lesson.json"
    saved.parent.mkdir(exist_ok=True)
    got.value.save_as(saved)
    assert run_here_check(saved) == 0          # what the page writes, build.py accepts
    page = open_own(browser, static_copy, "?lesson=built/lesson.json#lang=it")
    assert hook(page, "step") == 1 and len(hook(page, "lesson")) == 2
    assert hook(page, "scene") == first
    assert page.locator("#lesson-title").inner_text() == "1. Tutti i termini"
    assert page.locator("#lesson-caption").inner_text().startswith("Guardate il riflesso.")
    assert hook(page, "lesson")[0]["panel"] == "equation"
    clicker_next(page)
    assert hook(page, "scene") == second
    assert page.locator("#lesson-title").inner_text() == "2. Il cubo"
    assert hook(page, "ui")["view"] == "split" and hook(page, "ui")["compare"] == "phong-blinn"
    assert browser.console_errors == []


def run_here_check(path):
    import build
    try:
        return build.main(["lesson", "check", str(path)]) or 0
    except SystemExit as e:
        return e.code


def test_build_lesson_check_accepts_a_good_lesson_and_the_built_in_one(capsys, tmp_path):
    good = write_own_lesson(tmp_path / "good", TWO_STEPS)
    for path in (good, LESSON_FILE):
        r = run_here(capsys, "lesson", "check", path)
        assert r.returncode == 0, r.stderr
        assert r.stderr == "" and str(path) in r.stdout


def test_build_lesson_check_says_each_mistake_on_one_line_in_both_languages(capsys, tmp_path):
    """A lesson with five mistakes: five lines, each naming the step and the key, in English and, with
    --lang it, in Italian; exit status 1; never a traceback."""
    bad = [TWO_STEPS[0],
           {**TWO_STEPS[1], "panel": "teapots", "colour": 1},
           {**TWO_STEPS[0], "scene": "nowhere.json", "title": {"de": "Alle Terme"}},
           {**TWO_STEPS[0], "scene": {"lights": [{"type": "laser"}]}, "ui": {"view": "sideways"}}]
    path = write_own_lesson(tmp_path / "bad", bad)
    en = run_here(capsys, "lesson", "check", path)
    it = run_here(capsys, "lesson", "check", path, "--lang", "it")
    for r in (en, it):
        assert r.returncode == 1 and "Traceback" not in r.stderr
    lines = en.stderr.strip().splitlines()
    assert len(lines) == 6, lines
    assert all(line.startswith(f"build.py: error: {path}: step ") for line in lines), lines
    for words in (("step 2", "panel", "teapots", "tennis"), ("step 2", "colour", "unknown"),
                  ("step 3", "scene", "nowhere.json"), ("step 3", "title.de", "it, en"),
                  ("step 4", "scene.lights[0].type", "laser"), ("step 4", "ui.view", "sideways", "single")):
        assert sum(all(w in line for w in words) for line in lines) == 1, (words, lines)
    it_lines = it.stderr.strip().splitlines()
    assert len(it_lines) == 6 and all("passo" in line for line in it_lines), it_lines
    assert it_lines != lines


@pytest.mark.parametrize("text, word", [("{", "JSON"), ('{"steps": []}', "steps"), ('[1]', "steps")])
def test_build_lesson_check_on_a_file_that_is_no_lesson(capsys, tmp_path, text, word):
    path = tmp_path / "lesson.json"
    path.write_text(text, "utf-8")
    r = run_here(capsys, "lesson", "check", path)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and word in r.stderr
    r = run_here(capsys, "lesson", "check", tmp_path / "absent.json")
    assert r.returncode == 1 and "absent.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_after_the_exercises_the_top_bar_has_the_way_back_to_the_lesson(page):
    """The student's trial (laptop): after "chiudi" in the exercises the top bar had no lesson
    button, and only PageDown (unknown to a first-time user) brought the lesson back. The bar's
    button, in sight without opening the drawer, resumes at the step that was left."""
    page.evaluate("location.hash = '#step=3&lang=it'")
    page.wait_for_function("window.lightingExplorer.step === 3")
    page.click("#exercises-button")
    page.wait_for_selector("#exercise:not([hidden])")
    page.click("#exercise-close")
    assert page.evaluate("window.lightingExplorer.step") is None
    button = page.locator("header #lesson-start")
    assert button.is_visible() and "3" in button.inner_text() and "lezione" in button.inner_text()
    b = button.bounding_box()
    assert b["y"] + b["height"] <= page.viewport_size["height"] and b["x"] + b["width"] <= page.viewport_size["width"]
    button.click()
    assert page.evaluate("window.lightingExplorer.step") == 3
    assert button.is_hidden()                            # in the lesson the bar does not offer it
