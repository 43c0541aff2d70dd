"""Compute the pixel (issue 19 §3, web/js/exercises/compute.js): the exercise shows a probed pixel's
N, L, V (3 decimals), its light and material; the student types N·L, the diffuse and specular terms
and the 8-bit colour through the keyboard, and each is held to what the shown numbers give. Here the
answers are computed by hand, in float64, from the numbers the page shows (never from the page's
own checking), then typed: right, then with each of the lecture's mistakes, each getting its step
named. The seed in a link gives the same exercise in a fresh page. One page load for most of it."""
import json
import math
import re

import pytest

from conftest import drawer
from helpers import hook, open_at, state
from reference.paths import WEB

WORDS = {lang: json.loads((WEB / "i18n" / f"{lang}.json").read_text()) for lang in ("it", "en")}
STEPS = ["ndotl", "diffuse", "specular", "colour"]
# How far a mistaken answer must be from the right one here to be told apart by any hand
# tolerance (the page's, derived in compute.js, stays well under these for its numbers).
APART = {"ndotl": 0.05, "diffuse": 0.05, "specular": 0.15, "colour": 30}


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def by_hand(ex, scene):
    """The exercise computed as a student does, from the shown numbers: {step: right answer},
    {step: {mistake: value}} (only the mistakes that differ clearly from the right answer)."""
    N, L, V = (ex["shown"][k] for k in "NLV")
    m, light, n = scene["material"], scene["lights"][0], scene["material"]["shininess"]
    NL = dot(N, L)
    R = [2 * NL * c - l for c, l in zip(N, L)]                          # R = 2(N·L)N − L
    LV = [a + b for a, b in zip(L, V)]
    H = [c / math.hypot(*LV) for c in LV]                               # H = (L + V)/|L + V|
    phong = scene["specular_model"] == "phong"
    D, other = (dot(R, V), dot(N, H)) if phong else (dot(N, H), dot(R, V))
    power = lambda x: 1.0 if n == 0 else max(x, 0.0) ** n              # max(x, 0)^n
    gate = lambda x: x if NL > 0 else 0.0                               # no highlight on the unlit side
    Id = [a * b for a, b in zip(light["diffuse"], m["diffuse"])]
    Is = [a * b for a, b in zip(light["specular"], m["specular"])]
    ambient = [a * k + g * k for a, k, g in zip(light["ambient"], m["ambient"], scene["global_ambient"])]
    diffuse = [c * max(NL, 0.0) for c in Id]
    specular = [c * gate(power(D)) for c in Is]
    total = [e + a + d + s for e, a, d, s in zip(m["emission"], ambient, diffuse, specular)]
    eight = lambda v: [round(255 * min(max(c, 0.0), 1.0)) for c in v]
    right = {"ndotl": [NL], "diffuse": diffuse, "specular": specular, "colour": eight(total)}
    mistakes = {
        "ndotl": {"lReversed": [-NL], "nv": [dot(N, V)]},
        "diffuse": {"noMax": [c * NL for c in Id], "noCos": Id},
        "specular": {("hInsteadOfR" if phong else "rInsteadOfH"): [c * gate(power(other)) for c in Is],
                     "noExponent": [c * gate(max(D, 0.0)) for c in Is]},
        "colour": {"noAmbient": eight([e + d + s for e, d, s in zip(m["emission"], diffuse, specular)]),
                   "no255": [min(max(c, 0.0), 1.0) for c in total], "noClamp": [round(255 * c) for c in total]},
    }
    apart = {step: {k: v for k, v in ms.items()
                    if max(abs(a - b) * (255 if k == "no255" else 1) for a, b in zip(v, right[step])) > APART[step]}
             for step, ms in mistakes.items()}
    return right, apart


def typed(step, values):
    """The numbers as a student types them: three decimals, an 8-bit colour as integers."""
    if step == "colour":
        return [str(v) if isinstance(v, int) else f"{v:.3f}" for v in values]
    return [f"{v:.3f}" for v in values]


def answer(page, step, texts):
    """Type `texts` into the step's boxes through the keyboard (Tab between them, Enter checks);
    returns (verdict, mistake, the verdict's words)."""
    page.focus(f"#compute-{step}-0")
    for i, t in enumerate(texts):
        page.keyboard.press("Control+A")
        page.keyboard.type(t)
        if i < len(texts) - 1:
            page.keyboard.press("Tab")
    page.keyboard.press("Enter")
    line = page.locator(f"#compute-verdict-{step}")
    page.wait_for_function(f"document.querySelector('#compute-verdict-{step}').dataset.verdict !== ''")
    return line.get_attribute("data-verdict"), line.get_attribute("data-mistake"), line.text_content()


def exercise(page):
    return hook(page, "exercises.compute.exercise"), state(page)


def new_pixel(page):
    """A new try, by the keyboard: the try number goes on (the lecturer's seed stays) and the
    exercise changes with it."""
    seed, tried = hook(page, "ui.seed"), hook(page, "exercises.compute.exercise.try")
    page.focus("#compute-new")
    page.keyboard.press("Enter")
    page.wait_for_function(f"window.lightingExplorer.exercises.compute.exercise && window.lightingExplorer.exercises.compute.exercise.try === {tried} + 1")
    assert hook(page, "ui.seed") == seed
    assert page.evaluate("document.activeElement.id") == "compute-ndotl-0"   # the keyboard goes on there


@pytest.fixture(scope="module")
def compute_page(browser):
    """The explorer in Italian, the compute exercise opened through its button and tab."""
    page = open_at(browser.page, "lang=it")
    page.click("#exercises-button")
    page.click("#exercise-tab-compute")
    page.wait_for_function("window.lightingExplorer.exercises.compute.exercise !== null")
    return page


def find(page, wanted, tries=80):
    """Press "new pixel" until the exercise has every mistake in `wanted` told apart."""
    for _ in range(tries):
        ex, scene = exercise(page)
        right, apart = by_hand(ex, scene)
        if all(name in apart[step] for step, name in wanted):
            return ex, scene, right, apart
        new_pixel(page)
    pytest.fail(f"no exercise with {wanted} in {tries} tries")


def test_the_shown_numbers_are_the_probes_and_a_hand_calculation_passes(compute_page):
    page = compute_page
    ex, scene = exercise(page)
    found = hook(page, "probe")
    light = found["lights"][0]
    # the numbers shown are the shader's own, rounded to 3 decimals
    for key, value in (("N", found["N"]), ("L", light["L"]), ("V", found["V"])):
        assert max(abs(a - b) for a, b in zip(ex["shown"][key], value)) <= 0.0005 + 1e-9, key
    shown = page.locator("#exercise-compute").text_content()
    assert "N" in shown
    # the probe's result hidden meanwhile: its numbers, and the plots that show its N·L
    assert page.locator("#probe-values").is_hidden() and page.locator(".plots").is_hidden()
    right, _ = by_hand(ex, scene)
    # the hand calculation lands near the shader's own numbers (3-decimal vectors: N·L within 0.01)
    assert abs(right["ndotl"][0] - light["NdotL"]) < 0.01
    for step in STEPS:
        verdict, mistake, words = answer(page, step, typed(step, right[step]))
        assert (verdict, mistake) == ("right", ""), (step, words)
        assert words.startswith(WORDS["it"]["compute.right"].split("{")[0]), words


def shown_vectors(page):
    """N, L, V as the page shows them to the student (its text), parsed back."""
    text = page.locator(".compute-given").text_content()
    got = {k: re.search(rf"(?<![A-Za-z]){k}=\(([^)]*)\)", text) for k in "NLV"}
    return {k: [float(c) for c in m.group(1).split(",")] for k, m in got.items()}


def test_the_shown_answer_is_the_one_computed_from_the_shown_numbers(compute_page):
    """For several pixels: the answer "show" gives, and the one a right verdict names, are what a
    hand computes in float64 from the numbers shown (to 3 decimals), so a student who computes from
    them is never told another number."""
    page = compute_page
    for _ in range(8):
        ex, scene = exercise(page)
        right, _ = by_hand({"shown": shown_vectors(page)}, scene)
        page.click("#compute-show")
        text = page.text_content("#compute-solution")
        ndotl = float(re.search(r"N·L = (-?[\d.]+)", text).group(1))
        diffuse, specular, colour = ([float(c) for c in v.split(",")] for v in re.findall(r"\(([^)]*)\)", text))
        assert abs(ndotl - right["ndotl"][0]) <= 0.0005 + 1e-9, (text, right)
        for got, want in ((diffuse, right["diffuse"]), (specular, right["specular"])):
            assert max(abs(a - b) for a, b in zip(got, want)) <= 0.0005 + 1e-9, (text, right)
        assert colour == right["colour"], (text, right)
        verdict, _, words = answer(page, "ndotl", [f"{right['ndotl'][0]:.3f}"])
        assert verdict == "right" and f"{round(right['ndotl'][0], 3):g}" in words, words
        new_pixel(page)


@pytest.mark.parametrize("wanted", [
    [("ndotl", "lReversed"), ("ndotl", "nv"), ("diffuse", "noCos")],
    [("diffuse", "noMax")],
    [("specular", "noExponent"), ("colour", "noAmbient"), ("colour", "no255")],
    [("specular", "rInsteadOfH")],
    [("specular", "hInsteadOfR")],
    [("colour", "noClamp")],
], ids=lambda w: "+".join(name for _, name in w))
def test_each_named_mistake_gets_its_step(compute_page, wanted):
    page = compute_page
    ex, scene, right, apart = find(page, wanted)
    for step, name in wanted:
        verdict, mistake, words = answer(page, step, typed(step, apart[step][name]))
        assert (verdict, mistake) == ("wrong", name), (step, name, words, ex)
        n = STEPS.index(step) + 1
        assert words.startswith(WORDS["it"]["compute.at"].format(n=n)), words
        assert WORDS["it"][f"compute.mistake.{name}"].split("{")[0][:30] in words, words
        # then the right answer, typed again, is right
        verdict, mistake, _ = answer(page, step, typed(step, right[step]))
        assert verdict == "right", (step, name)


def test_malformed_input_gets_one_message_and_a_comma_is_a_decimal_point(compute_page):
    page = compute_page
    ex, scene = exercise(page)
    right, _ = by_hand(ex, scene)
    verdict, _, words = answer(page, "diffuse", ["0.1", "abc", "0.2"])
    assert verdict == "malformed" and words == WORDS["it"]["compute.malformed"]
    assert page.locator("#compute-diffuse-1").get_attribute("aria-invalid") == "true"
    assert page.evaluate("document.activeElement.id") == "compute-diffuse-1"   # the bad box, to retype
    verdict, _, _ = answer(page, "ndotl", [f"{right['ndotl'][0]:.3f}".replace(".", ",")])
    assert verdict == "right"
    verdict, _, words = answer(page, "ndotl", ["1.2.3"])
    assert verdict == "malformed"


def test_the_english_words_follow_the_language(compute_page):
    page = compute_page
    drawer(page).select_option("#language", "en")
    page.keyboard.press("Escape")                   # the drawer closed: the exercise in reach
    page.wait_for_function("document.querySelector('#compute-check-ndotl').textContent === 'check'")
    verdict, _, words = answer(page, "ndotl", ["x"])
    assert words == WORDS["en"]["compute.malformed"]
    drawer(page).select_option("#language", "it")
    page.keyboard.press("Escape")


def test_the_seed_in_a_link_gives_the_same_exercise_in_a_fresh_page(compute_page, browser):
    page = compute_page
    new_pixel(page)
    first, scene = exercise(page)
    # The page writes its link a moment after a change (scene/io.js writeUrlSoon): wait for it.
    page.wait_for_function(f"location.hash.includes('seed={first['seed']}') && location.hash.includes('try={first['try']}')",
                           timeout=5000)
    link = page.evaluate("location.hash.slice(1)")
    for _ in range(2):
        fresh = open_at(browser.page, link)
        fresh.wait_for_function("window.lightingExplorer.exercises.compute.exercise !== null")
        again, scene_again = exercise(fresh)
        assert {k: again[k] for k in ("seed", "try", "pixel", "shown", "model", "type")} == \
            {k: first[k] for k in ("seed", "try", "pixel", "shown", "model", "type")}
        assert scene_again["lights"] == scene["lights"] and scene_again["material"] == scene["material"]


def test_the_pixel_is_one_the_probe_finds_on_the_sphere(browser):
    """Try 34 of seed 190564 picked a pixel at the sphere's outline (N·L < 0, as one try in three
    asks) inside the round sphere but outside its triangles: the probe found no surface and the
    student read "no pixel of the sphere found" over a drawn sphere. A pixel is taken only where
    the probe finds the sphere."""
    page = open_at(browser.page, "lang=it&ex=compute&seed=190564&try=33")
    page.wait_for_function("window.lightingExplorer.exercises.compute.exercise !== null")
    page.focus("#compute-new")
    page.keyboard.press("Enter")
    page.wait_for_function("window.lightingExplorer.ui.try === 34")
    ex = hook(page, "exercises.compute.exercise")
    assert ex is not None, page.locator("#exercise-compute").text_content()
    assert ex["try"] == 34
    assert hook(page, "probe")["N"] is not None
    assert WORDS["it"]["compute.noPixel"] not in page.locator("#exercise-compute").text_content()


def test_a_new_pixel_keeps_the_lecturers_seed_and_the_match_score(compute_page, browser):
    """The lecturer's link gives a seed: compute's "new pixel" goes to the next try of that seed,
    and never draws another seed, which would take the match exercise's targets and score with it."""
    page = open_at(compute_page, "lang=it&seed=3131")
    page.evaluate("localStorage.removeItem('lightingExplorer.match')")
    page.click("#exercises-button")
    page.click("#exercise-tab-match")
    page.wait_for_function("window.lightingExplorer.exercises.match.level === 1")
    # match, level 1 played through its slider (keyboard) and "check": 2 points
    target = hook(page, "exercises.match.answer")[0]
    values = hook(page, "exercises.match.params")[0]["values"]
    page.focus('#match-controls [data-param="n"]')
    page.keyboard.press("Home")
    for _ in range(values.index(target)):
        page.keyboard.press("ArrowRight")
    page.click("#match-check")
    page.wait_for_function("window.lightingExplorer.exercises.match.last !== null")
    score = page.inner_text("#match-score")
    assert "2 su 14" in score
    page.click("#exercise-tab-compute")
    page.wait_for_function("window.lightingExplorer.exercises.compute.exercise !== null")
    seen = [hook(page, "exercises.compute.exercise")["shown"]]
    for _ in range(3):
        new_pixel(page)
        seen.append(hook(page, "exercises.compute.exercise")["shown"])
    assert len({json.dumps(s) for s in seen}) > 1                  # new pixels, new numbers
    assert hook(page, "ui.seed") == 3131
    page.wait_for_function("location.hash.includes('seed=3131') && location.hash.includes('try=3')", timeout=5000)
    link = page.evaluate("location.hash.slice(1)")
    first = hook(page, "exercises.compute.exercise")
    # the match exercise still has its targets and its score under the same seed
    page.click("#exercise-tab-match")
    page.wait_for_function("window.lightingExplorer.exercises.match.level >= 1")
    assert page.inner_text("#match-score") == score
    assert hook(page, "exercises.match.answer")[0] == target
    # a fresh page from the link: the same compute exercise (the same seed, the same try)
    fresh = open_at(browser.page, link.replace("ex=match", "ex=compute"))
    fresh.wait_for_function("window.lightingExplorer.exercises.compute.exercise !== null")
    again = hook(fresh, "exercises.compute.exercise")
    assert {k: again[k] for k in ("seed", "try", "pixel", "shown")} == {k: first[k] for k in ("seed", "try", "pixel", "shown")}


TAB_BOXES = """() => [...document.querySelectorAll('#exercise-tabs button')].map((b) => {
  const r = b.getBoundingClientRect(), at = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
  return {top: r.top, left: r.left, right: r.right, height: r.height, seen: b.contains(at), panelRight: document.querySelector('#exercise').getBoundingClientRect().right,
          closeHeight: document.querySelector('#exercise-close').getBoundingClientRect().height};
})"""


@pytest.mark.parametrize("size", [(1366, 768), (1280, 720), (390, 844)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_exercise_tabs_sit_on_one_row_on_a_laptop_and_in_reach_on_a_phone(compute_page, size):
    """The three tabs (each name whole, on one line as the close button's) on one row at 1366x768
    and 1280x720, inside their panel; on a phone each in the screen and uncovered (wrapped if need be)."""
    page = compute_page
    before = page.viewport_size
    page.set_viewport_size({"width": size[0], "height": size[1]})
    try:
        page.wait_for_timeout(300)
        page.locator("#exercise-tabs").scroll_into_view_if_needed()
        tabs = page.evaluate(TAB_BOXES)
        assert all(abs(t["height"] - t["closeHeight"]) < 1 for t in tabs), tabs          # one line each
        assert all(t["seen"] for t in tabs), tabs                                         # nothing over them
        if size[0] >= 1280:
            assert len({round(t["top"]) for t in tabs}) == 1, tabs                       # one row
            assert all(t["right"] <= t["panelRight"] for t in tabs), tabs
        else:
            assert all(t["left"] >= 0 and t["right"] <= size[0] for t in tabs), tabs
    finally:
        page.set_viewport_size(before)
