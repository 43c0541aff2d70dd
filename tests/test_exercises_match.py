"""Match the target (issue 19 §2, web/js/exercises/match.js), played through the real controls: at
every level the target's own values, set with the level's sliders (keyboard) and menus, match; one
step off gives the distance, marked, and no match; the scores go 2, 1, 0 (PhET's), are kept in the
browser, exported as a file and reset; one seed gives the same target in two fresh browsers; the
game is playable with the keyboard alone. One page load serves most of the file."""
import json

import numpy as np
import pytest

from helpers import click_pixel, hook, open_at, pixels
from reference.paths import LESSON

SEED = 4242
LEVELS = range(1, 8)


@pytest.fixture(scope="module")
def game(browser):
    """The explorer with the match exercise open (English, seed SEED), its scores cleared."""
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    page.goto("about:blank")
    page.goto(browser.url + f"index.html#lang=en&ex=match&seed={SEED}")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    page.evaluate("localStorage.removeItem('lightingExplorer.match')")
    browser.console_errors.clear()
    yield page
    assert browser.console_errors == []


def room(page):
    return json.loads(page.evaluate("""JSON.stringify((({ level, answer, params, last, threshold }) =>
        ({ level, answer, params, last, threshold }))(window.lightingExplorer.exercises.match))"""))


def open_level(page, level):
    page.select_option("#match-level", str(level))
    page.wait_for_function(f"window.lightingExplorer.exercises.match.level === {level}")
    return room(page)


def set_param(page, param, value):
    """One of the level's controls set as a person does: a menu picked, a slider moved by its keys."""
    control = page.locator(f'#match-controls [data-param="{param["id"]}"]')
    if isinstance(value, str):
        control.select_option(value)
        return
    control.focus()
    page.keyboard.press("Home")
    for _ in range(param["values"].index(value)):
        page.keyboard.press("ArrowRight")


def set_values(page, r, values):
    for p, v in zip(r["params"], values):
        set_param(page, p, v)


def check(page):
    page.click("#match-check")
    page.wait_for_function("window.lightingExplorer.exercises.match.last !== null")
    return room(page)["last"], page.inner_text("#match-result")


def one_step_off(param, value):
    """The value next to `value` among the parameter's steps (or, in a menu, another entry)."""
    values = param["values"]
    k = values.index(value)
    return values[k + 1] if k + 1 < len(values) else values[k - 1]


@pytest.mark.parametrize("level", LEVELS)
def test_the_targets_own_values_match(game, level):
    r = open_level(game, level)
    set_values(game, r, r["answer"])
    shown = {p["id"]: game.evaluate(f"(e => e.value)(document.querySelector('#match-controls [data-param=\"{p['id']}\"]'))")
             for p in r["params"]}
    last, text = check(game)
    assert last["match"] and last["distance"] <= r["threshold"], (last, shown)
    assert last["pixels"] > 1000                  # the object was compared, not an empty view
    assert last["points"] == 2 and "Matches the target" in text and "+2 points" in text
    assert game.locator(".match-mark").count() == 0


@pytest.mark.parametrize("level", LEVELS)
def test_one_step_off_gives_the_distance_and_no_match(game, level):
    r = open_level(game, level)
    values = list(r["answer"])
    values[0] = one_step_off(r["params"][0], values[0])
    set_values(game, r, values)
    last, text = check(game)
    assert not last["match"] and last["distance"] > r["threshold"], last
    assert f"distance {last['distance']}/255" in text and f"threshold is {r['threshold']}/255" in text
    # the largest difference marked on both halves, at the same place in each
    marks = game.locator(".match-mark")
    assert marks.count() == 2
    a, b = (marks.nth(k).bounding_box() for k in range(2))
    view = game.locator("#view").bounding_box()
    assert abs(a["y"] - b["y"]) < 1 and abs((b["x"] - a["x"]) - view["width"] / 2) < 2
    x, y = last["pixel"]
    w = game.evaluate("document.getElementById('view').width")
    assert abs(a["x"] + a["width"] / 2 - view["x"] - (x + 0.5) * view["width"] / w) < 2
    # a ring round the pixel, not over it: a phone's trial found the 18-px ring over the highlight the
    # student compares; what lies within 10 CSS px of the pixel shows through the ring's hole
    ring = game.evaluate("(() => { const s = getComputedStyle(document.querySelector('.match-mark')); "
                         "return [parseFloat(s.width), parseFloat(s.borderTopWidth), s.backgroundColor]; })()")
    assert ring[0] / 2 - ring[1] >= 10 and ring[2] in ("rgba(0, 0, 0, 0)", "transparent"), ring


def test_the_target_cannot_be_probed(game):
    """The probe's numbers on the target would tell its hidden values: a click there shows none."""
    open_level(game, 1)
    w, h = game.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    assert click_pixel(game, 3 * w // 4, h // 2, settle_ms=200) is None
    assert click_pixel(game, w // 4, h // 2, until="window.lightingExplorer.probe !== null") is not None


# What the overlay may put over the target's half: its label, and the mark of the largest difference.
OVER_THE_TARGET_OK = ".panel-label, .match-mark"


def over_the_target(page):
    """The overlay's drawn things (arrows, guides, handles, names) reaching into the target's half."""
    return page.evaluate("""(ok) => {
        const view = document.getElementById('view').getBoundingClientRect(), mid = view.left + view.width / 2;
        return [...document.querySelectorAll('#overlay *')].filter((e) => !e.closest(ok))
          .filter((e) => e.tagName.toLowerCase() !== 'svg')              // a layer as large as the view: its drawings count
          .map((e) => {   // what can be seen of it: inside the layer that clips it, if one does
            const r = e.getBoundingClientRect(), layer = e.closest('svg');
            const clip = layer && getComputedStyle(layer).overflow === 'hidden' ? layer.getBoundingClientRect().right : Infinity;
            return [e.getAttribute('class') || e.tagName, r.width + r.height > 0 ? Math.min(r.right, clip) : -Infinity];
          })
          .filter(([, right]) => right > mid + 1).map(([c]) => c);
    }""", OVER_THE_TARGET_OK)


def test_the_target_shows_only_its_picture(game):
    """The lesson's overlays (the shininess view's N, L, R, V; the guides' field of L) would draw
    the hidden light's arrows over the target: in the match, the target's half has none of them."""
    from conftest import drawer
    game.select_option("#view-mode", "shininess")
    drawer(game).check("#show-guides")
    game.keyboard.press("Escape")
    try:
        for level in (1, 3, 4, 5):
            open_level(game, level)
            game.wait_for_timeout(200)
            assert over_the_target(game) == [], level
        # the student's own half keeps the guides (the field of L over the plane at level 4)
        open_level(game, 4)
        assert game.locator("#overlay [data-field]").count() > 0
    finally:
        game.select_option("#view-mode", "single")
        drawer(game).uncheck("#show-guides")
        game.keyboard.press("Escape")


def test_level_three_shows_the_lights_type(game):
    """Level 3's object shows the light's type by itself: under a directional light N·L is one
    number all over it (one L, and one N: a plane), under a positional light it changes from point
    to point (by 0.2 or more between two probed pixels). On a sphere N turns anyway, and the two
    types looked alike. Probed on the student's half, the type set through its menu."""
    r = open_level(game, 3)
    img = pixels(game)
    half = img.shape[1] // 2
    ys, xs = np.nonzero(img[:, :half, 3])
    x0, x1, y0, y1 = xs.min(), xs.max(), ys.min(), ys.max()
    far = (int(x0 + 0.25 * (x1 - x0)), int(y0 + 0.06 * (y1 - y0)))    # the far left corner
    near = (int(x0 + 0.5 * (x1 - x0)), int(y0 + 0.55 * (y1 - y0)))    # about the middle
    ndotl = {}
    for kind in ("directional", "point"):
        set_param(game, r["params"][0], kind)
        game.wait_for_function(f"window.lightingExplorer.scene.lights[0].type === '{kind}'")
        ndotl[kind] = [click_pixel(game, x, y, until="window.lightingExplorer.probe !== null")["lights"][0]["NdotL"]
                       for x, y in (far, near)]
    a, b = ndotl["directional"]
    assert abs(a - b) < 1e-3, ndotl
    a, b = ndotl["point"]
    assert abs(a - b) >= 0.2, ndotl


def test_points_two_one_none_kept_exported_and_reset(game, browser):
    game.click("#match-reset")
    assert "score: 0 of 14" in game.inner_text("#match-score")
    # level 1: a miss, then the match at the second try: 1 point
    r = open_level(game, 1)
    p = r["params"][0]
    set_param(game, p, one_step_off(p, r["answer"][0]))
    last, text = check(game)
    assert not last["match"] and "Try again" in text and game.locator("#match-show").is_hidden()
    set_param(game, p, r["answer"][0])
    last, text = check(game)
    assert last["match"] and "+1 point" in text
    assert game.locator("#match-next").is_visible()
    # level 2: two misses, then the answer shown: no point, the answer in the controls
    game.click("#match-next")
    r = open_level(game, 2)
    off = [one_step_off(q, v) for q, v in zip(r["params"], r["answer"])]
    set_values(game, r, off)
    check(game)
    last, text = check(game)
    assert not last["match"] and "No points left" in text
    game.click("#match-show")
    last, text = check(game)
    assert last["match"] and last["points"] is None            # matched, but the level is over
    # level 3 at the first try: 2 points
    r = open_level(game, 3)
    set_values(game, r, r["answer"])
    check(game)
    assert "score: 3 of 14" in game.inner_text("#match-score")
    with game.expect_download() as d:
        game.click("#match-export")
    exported = json.loads(open(d.value.path(), encoding="utf-8").read())
    assert d.value.suggested_filename == f"match-seed-{SEED}.json"
    assert exported["seed"] == SEED and exported["points"] == 3 and exported["max"] == 14
    assert [e["points"] for e in exported["levels"][:3]] == [1, 0, 2]
    assert [e["tries"] for e in exported["levels"][:3]] == [2, 2, 1]
    # kept in the browser: the same link, reloaded, has the same score
    game.reload()
    game.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    assert "score: 3 of 14" in game.inner_text("#match-score")
    assert "(+1 point)" in game.inner_text("#match-level")
    game.click("#match-reset")
    assert "score: 0 of 14" in game.inner_text("#match-score")
    assert json.loads(game.evaluate("localStorage.getItem('lightingExplorer.match')")).get(str(SEED)) is None


def target_half(page):
    """(h, w/2, 4) uint8: the right half of the view, the target as drawn."""
    img = pixels(page)
    return img[:, img.shape[1] // 2:]


def test_the_seed_gives_the_same_target_in_two_fresh_browsers(browser):
    seen = []
    for seed in (777, 777, 778):
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        try:
            page = context.new_page()
            page.goto(browser.url + f"index.html#lang=en&ex=match&seed={seed}")
            page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
            answers = []
            for level in LEVELS:
                answers.append(open_level(page, level)["answer"])
            open_level(page, 3)
            seen.append((answers, target_half(page)))
        finally:
            context.close()
    (a1, img1), (a2, img2), (a3, _) = seen
    assert a1 == a2 and np.array_equal(img1, img2)
    assert a1 != a3                                    # another seed, other targets


def test_playable_with_the_keyboard_alone(browser, open_page):
    page = open_page("#lang=en&seed=99")
    page.evaluate("localStorage.removeItem('lightingExplorer.match')")

    def tab_to(selector, limit=120):
        for _ in range(limit):
            page.keyboard.press("Tab")
            if page.evaluate(f"document.activeElement === document.querySelector('{selector}')"):
                return
        raise AssertionError(f"Tab never reached {selector}")

    page.locator("body").focus()
    tab_to("#exercises-button")
    page.keyboard.press("Enter")
    page.wait_for_selector("#exercise-match:not([hidden])")
    r = room(page)
    assert r["level"] == 1
    tab_to('#match-controls [data-param="n"]')
    page.keyboard.press("Home")
    for _ in range(r["params"][0]["values"].index(r["answer"][0])):
        page.keyboard.press("ArrowRight")
    tab_to("#match-check")
    page.keyboard.press("Enter")
    page.wait_for_function("window.lightingExplorer.exercises.match.last !== null")
    assert room(page)["last"]["match"] and "+2 points" in page.inner_text("#match-result")
    tab_to("#match-next")
    page.keyboard.press("Enter")
    page.wait_for_function("window.lightingExplorer.exercises.match.level === 2")
    assert page.evaluate("document.activeElement.id") == "match-level"
    page.keyboard.press("ArrowDown")                   # the menu, by its keys: level 3
    page.wait_for_function("window.lightingExplorer.exercises.match.level === 3")
    assert hook(page, "ui.exercise") == "match"


def test_back_to_the_lesson_from_an_exercise_shows_the_steps_own_scene(open_page):
    """Student's trial (laptop): from the exercises (match, then compute), "lezione, passo 1" showed
    the compute exercise's orange sphere under Lambert's caption: the exercise, closed by the step
    after the step's scene was loaded, put back the scene it had found. Back in the lesson the step's
    own scene shows, as its file has it."""
    page = open_page("#step=1&lang=it")
    own = json.loads((LESSON / "01-lambert.json").read_text())["lights"][0]["direction"]
    page.click("#exercises-button")
    page.wait_for_selector("#exercise-match:not([hidden])")
    page.click("#exercise-tabs [data-kind=compute]")
    page.wait_for_selector("#exercise-compute:not([hidden])")
    page.click("header #lesson-start")
    page.wait_for_function("window.lightingExplorer.step === 1")
    page.wait_for_timeout(200)
    assert hook(page, "ui")["exercise"] == ""
    assert hook(page, "scene")["lights"][0]["direction"] == own


def test_back_to_the_lesson_closes_the_exercise(open_page):
    """Laptop trial 3: from the drawer, "back to the lesson (step 6)" left the match exercise open
    over the lesson's card, its two halves both the lesson's scene. A lesson step shown closes the
    exercise, as an exercise opened leaves the lesson."""
    page = open_page("#step=6&lang=en")
    page.click("#exercises-button")
    page.wait_for_selector("#exercise-match:not([hidden])")
    assert hook(page, "step") is None
    page.click("#drawer-button")
    page.click("#lesson-start")
    assert hook(page, "step") == 6
    assert page.locator("#exercise").is_hidden() and hook(page, "ui")["exercise"] == ""
    assert page.get_attribute("#exercises-button", "aria-pressed") == "false"
