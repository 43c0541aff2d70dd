"""Predict, then see (issue 19 §1) and a step's fragments (issue 18): the lesson's questions and
parts (web/lesson/lesson.json `questions`, `fragments`; web/js/lesson/questions.js), walked through
the real controls in one page load: PageDown asks (the view frozen behind the question), a choice
clicked or picked with the keyboard gets its verdict, the answer in the view and the explanation
with the probe's numbers; PageUp hides the parts again; the summary at the end, each miss a way
back to its step."""
from collections import Counter
import json
import re

import numpy as np
import pytest

from helpers import after_frames, click_pixel, hook, pixels, set_number, state
from reference.paths import LESSON, LESSON_FILE, OUTPUT
from reference.scene import load_scene

STEPS = json.loads(LESSON_FILE.read_text("utf-8"))["steps"]
WORDS = {lang: json.loads((LESSON_FILE.parent.parent / "i18n" / f"{lang}.json").read_text("utf-8")) for lang in ("it", "en")}
SCREENSHOTS = OUTPUT / "screenshots"

# What the view shows as each answer, read from the probe (the lecture's facts, not the page's words).
CHECKS = {
    (1, "behind"): lambda p: p["lights"][0]["NdotL"] < 0 and p["lights"][0]["diffuse"] == 0,
    (3, "shadow"): lambda p: p["lights"][0]["NdotL"] < 0 and max(p["pixel8"]) <= 2,
    (4, "colour"): lambda p: p["lights"][0]["NdotL"] >= 0.995,                   # "where N·L = 1": 1.00 shown
    (5, "smaller"): lambda p: p["readout"]["lights"][0]["dot"] > 0.95 and p["lights"][0]["specular"] < 0.5,
    (5, "peak"): lambda p: p["readout"]["lights"][0]["dot"] >= 0.9995 and p["lights"][0]["specular"] > 0.95,   # "about 1"
    (6, "larger"): lambda p: p["readout"]["lights"][0]["dot"] < 0.98 and p["lights"][0]["specular"] > 0.3,   # the wider spot's rim
    (7, "material"): lambda p: p["pixel8"][1] > max(p["pixel8"][0], p["pixel8"][2]),   # the sum, green with k_d green (not the emission panel)
    (8, "metal"): lambda p: p["lights"][0]["specular"] > 0.5 and p["pixel8"][0] - p["pixel8"][2] >= 30,   # the metal's colour, not white
    (9, "far"): lambda p: p["lights"][0]["att"] == 1 and p["lights"][0]["NdotL"] < 0.8,
    (10, "c3"): lambda p: p["lights"][0]["att"] < 0.5,
    (10, "cap"): lambda p: p["lights"][0]["att"] == 1,
    (11, "outside"): lambda p: p["lights"][0]["spot"] == 0 and p["readout"]["lights"][0]["angle"] > 25,
    (11, "exponent"): lambda p: 0 < p["lights"][0]["spot"] < 1,
}


def lesson_scene(name):
    scene = load_scene(LESSON / name)
    scene.pop("name", None)
    return scene


def at_path(scene, path):
    for k in path.split("."):
        scene = scene[int(k)] if k.isdigit() else scene[k]
    return scene


def filled(text, probe, scene):
    """The explanation's {names} as the probe's numbers (2 decimals, the angle 1), c1, c2, c3 the
    scene's attenuation as written."""
    if probe is None:
        return text
    light, read = probe["lights"][0], probe["readout"]["lights"][0]
    f = lambda x: "?" if x is None else f"{x:.2f}"
    numbers = {"NdotL": f(light["NdotL"]), "diffuse": f(light["diffuse"]), "specular": f(light["specular"]),
               "dot": f(read["dot"]), "att": f(light["att"]), "spot": f(light["spot"]), "d": f(read["d"]),
               "angle": "?" if read["angle"] is None else f"{read['angle']:.1f}", "rgb": ", ".join(map(str, probe["pixel8"]))}
    numbers.update({f"c{i}": str(c) for i, c in enumerate(scene["lights"][0].get("attenuation", []), 1)})
    return re.sub(r"\{(\w+)\}", lambda m: numbers[m.group(1)], text)


def test_the_questions_follow_the_lecture():
    """At least 20 questions over the twelve steps, each in both languages, each asked by a fragment
    of its step once, its answer one of its choices, what it shows a change the page can make."""
    questions = [(n, q) for n, s in enumerate(STEPS, 1) for q in s.get("questions", [])]
    assert len(questions) >= 20 and {n for n, _ in questions} == set(range(1, 13))
    for n, q in questions:
        for words in (q["prompt"], q["explain"], *q["choices"]):
            assert set(words) == {"it", "en"} and all(words.values()), (n, q["id"])
        assert q["prompt"]["it"] != q["prompt"]["en"]
        assert 0 <= q["answer"] < len(q["choices"]) >= 2
        assert set(q["show"]) <= {"scene", "ui", "probe"} and q["show"]
        asked = [f for f in STEPS[n - 1]["fragments"] if f.get("question") == q["id"]]
        assert len(asked) == 1, (n, q["id"])
        for path, value in q["show"].get("scene", {}).items():
            at_path(lesson_scene(STEPS[n - 1]["scene"]), path.rsplit(".", 1)[0])   # the path is the scene's
    # The right choice is not where a student guessing would put it: no place holds more than
    # half the answers (a student's trial found 23 of 24 first).
    places = Counter(q["answer"] for _, q in questions)
    assert max(places.values()) <= len(questions) / 2, places


UNFILLED = re.compile(r"\{\w+\}")       # a placeholder the filler left: "{dot}"


def in_english(page, n, q, answered):
    """The language key pressed with question q open: its prompt, choices, verdict, explanation and
    the answer's line under the caption follow it (no unfilled {name}); pressed again, back to Italian."""
    page.keyboard.press("l")
    assert hook(page, "ui")["lang"] == "en"
    assert page.locator("#question-prompt").inner_text() == q["prompt"]["en"], (n, q["id"])
    choices = page.locator("#question-choices button").all_inner_texts()
    assert choices == [f"{'ABCD'[i]}. {c['en']}" for i, c in enumerate(q["choices"])], (n, q["id"], choices)
    verdict, explain = page.locator("#question-verdict").inner_text(), page.locator("#question-explain").inner_text()
    if answered:
        assert verdict in (WORDS["en"]["questionRight"], WORDS["en"]["questionWrong"].replace("{answer}", q["choices"][q["answer"]]["en"]),
                           WORDS["en"]["questionShown"].replace("{answer}", q["choices"][q["answer"]]["en"])), (n, q["id"], verdict)
        assert explain == filled(q["explain"]["en"], hook(page, "probe"), state(page)), (n, q["id"], explain)
        assert not UNFILLED.search(explain) and "?" not in explain, (n, q["id"], explain)
        if "reveal" in q:
            assert page.locator("#lesson-reveals p").last.inner_text() == q["reveal"]["en"], (n, q["id"])
    else:
        assert verdict == WORDS["en"]["questionVote"] and explain == "", (n, q["id"])
    page.keyboard.press("l")
    assert hook(page, "ui")["lang"] == "it" and page.locator("#question-prompt").inner_text() == q["prompt"]["it"]


def answer_at(page, n, q, pick, through):
    """Ask question q of step n (PageDown), pick choice `pick` (a click, or Tab and Enter), check the
    verdict, the explanation and the view's answer."""
    if through == "click":
        page.keyboard.press("PageDown")                                  # the clicker asks
    else:
        page.locator("#lesson-part").focus()                             # alone: the card's button, by the keyboard
        page.keyboard.press("Enter")
    box = page.locator("#question")
    box.wait_for()                                   # asked: the step's scene (test_each_question_starts_from_its_step...)
    before_scene, before_pixels, before_ui = state(page), pixels(page), hook(page, "ui")
    before_probe = before_ui["probe"]
    assert box.is_visible() and page.locator("#question-prompt").inner_text() == q["prompt"]["it"]
    assert page.locator("#question-choices button").count() == len(q["choices"])
    if through == "click":                                               # in class: the view frozen behind it,
        view = page.locator("#view").bounding_box()                      # a click on it probes nothing
        page.mouse.click(view["x"] + view["width"] * 0.3, view["y"] + view["height"] * 0.3)
    assert state(page) == before_scene and hook(page, "ui")["probe"] == before_probe
    if n == 10:                                                           # the lecturer's "l" with c3's question open
        in_english(page, n, q, answered=False)
        if through == "keys":
            page.locator("#question-choices button").first.focus()
    if through == "click":
        page.locator("#question-choices button").nth(pick).click()
    else:                                                                 # the first choice has the focus
        for _ in range(pick):
            page.keyboard.press("Tab")
        page.keyboard.press("Enter")
    right = pick == q["answer"]
    verdict = page.locator("#question-verdict").inner_text()
    if right:
        assert verdict == WORDS["it"]["questionRight"]
    else:
        assert verdict == WORDS["it"]["questionWrong"].replace("{answer}", q["choices"][q["answer"]]["it"])
    show, probe = q["show"], hook(page, "probe")
    for path, value in show.get("scene", {}).items():
        got = at_path(state(page), path)
        assert got == value or (isinstance(value, list) and np.allclose(got, value)), (n, q["id"], path, got)
    for key, value in show.get("ui", {}).items():
        assert hook(page, "ui")[key] == value, (n, q["id"], key)
    if "probe" in show:
        assert probe is not None, (n, q["id"])
    changes = [p for p, v in show.get("scene", {}).items() if at_path(before_scene, p) != v]
    changes += [k for k, v in show.get("ui", {}).items() if k != "tilt" and before_ui[k] != v]   # tilt: the figure's
    if changes:
        assert (pixels(page) != before_pixels).any(), (n, q["id"], changes)   # the view changed as the answer says
    if (n, q["id"]) in CHECKS:
        assert CHECKS[(n, q["id"])](probe), (n, q["id"], probe)
    explain = page.locator("#question-explain").inner_text()
    assert explain == filled(q["explain"]["it"], probe, state(page)) and not UNFILLED.search(explain) and "?" not in explain, (n, q["id"], explain)
    in_english(page, n, q, answered=True)
    if (n, q["id"]) == (10, "c3") and through == "click":                # c3 changed live under the answer: its numbers follow
        set_number(page.locator("#lesson-controls"), "lights.0.attenuation.2", 0.9)   # the card's own control
        moved = hook(page, "probe")
        assert state(page)["lights"][0]["attenuation"][2] == 0.9 and moved["lights"][0]["att"] < probe["lights"][0]["att"]
        explain = page.locator("#question-explain").inner_text()
        assert explain == filled(q["explain"]["it"], moved, state(page)) and "c₃ = 0.9" in explain, explain


def walk(page, right_at, through, shots=False):
    """Every step from 1: each part by PageDown (each question answered, right where right_at(n)),
    then all hidden by PageUp (the step's scene as it opened), shown again by the clicker alone, and
    the next step."""
    page.keyboard.press("Home")
    for n, step in enumerate(STEPS, 1):
        assert hook(page, "step") == n
        for f in step["fragments"]:
            if "question" in f:
                q = next(x for x in step["questions"] if x["id"] == f["question"])
                pick = q["answer"] if right_at(n) else (q["answer"] + 1) % len(q["choices"])
                answer_at(page, n, q, pick, through)
                if shots and n in (1, 2):
                    page.screenshot(path=str(SCREENSHOTS / f"question-{'right' if right_at(n) else 'wrong'}.png"))
            else:                                       # a part: its line under the caption, its view
                page.keyboard.press("PageDown")
                assert page.locator("#lesson-reveals p").last.inner_text() == f["text"]["it"]   # after the answers' lines
                for key, value in f["show"].get("ui", {}).items():
                    assert hook(page, "ui")[key] == value
        parts = sum(2 if "question" in f else 1 for f in step["fragments"])
        for _ in range(parts):
            page.keyboard.press("PageUp")
        assert hook(page, "step") == n and not page.locator("#question").is_visible()
        assert state(page) == lesson_scene(step["scene"])                # hidden again: the step as it opened
        assert page.locator("#lesson-reveals").inner_text() == ""
        if step.get("ui", {}).get("view"):
            assert hook(page, "ui")["view"] == step["ui"]["view"]
        for i in range(parts):                          # in class: the clicker alone shows every answer
            page.keyboard.press("PageDown")
            if i == 0 and shots and n == 1:
                page.screenshot(path=str(SCREENSHOTS / "question-open.png"))
        assert hook(page, "step") == n
        assert page.locator("#question-verdict").inner_text().startswith("La risposta: «")
        page.keyboard.press("PageDown")
    assert page.locator("#summary").is_visible()        # past the last part of the last step


def test_predict_then_see_walked_right_and_wrong(open_page):
    """Every question answered right and wrong through the real controls, in one page load; the
    summary keeps the first try: right at the even steps, a miss at the odd ones, each a button back."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page = open_page("#step=1")
    page.locator("body").click(position={"x": 5, "y": 5})
    walk(page, lambda n: n % 2 == 0, "click", shots=True)
    page.screenshot(path=str(SCREENSHOTS / "question-summary.png"))
    page.keyboard.press("Escape")
    assert not page.locator("#summary").is_visible()
    walk(page, lambda n: n % 2 == 1, "keys")
    rows = page.locator("#summary-list li")
    count = sum(len(s["questions"]) for s in STEPS)
    assert rows.count() == count
    results = rows.evaluate_all("ls => ls.map((l) => l.dataset.result)")
    expected = [("right" if n % 2 == 0 else "wrong") for n, s in enumerate(STEPS, 1) for _ in s["questions"]]
    assert results == expected
    right = expected.count("right")
    assert page.locator("#summary-score").inner_text() == WORDS["it"]["summaryScore"].replace("{right}", str(right)).replace("{count}", str(count))
    miss = page.locator("#summary-list li[data-result=wrong] button").nth(2)   # step 3's first miss
    assert miss.inner_text() == WORDS["it"]["summaryGo"].replace("{n}", "3")
    miss.click()
    assert not page.locator("#summary").is_visible() and hook(page, "step") == 3
    assert state(page) == lesson_scene(STEPS[2]["scene"])


def own_page(browser, size, touch, mobile=False):
    """A page in a context of its own at `size` (a touch screen or a mouse), opened at step 1 in
    Italian: (context, page, the page errors seen); the caller closes the context."""
    context = browser.new_context(has_touch=touch, is_mobile=mobile, viewport={"width": size[0], "height": size[1]})
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(browser.url + "index.html#step=1&lang=it")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return context, page, errors


def test_next_goes_through_the_parts_on_a_tablet(browser):
    """On a tablet (touch, 1024x768) the card's "next" went to the next step past its questions: the
    button (a tap, Enter on it) and the arrow keys go through a step's parts as the clicker does, the
    question, then its answer; "previous" hides them again; past the last step's parts, the summary."""
    context, page, errors = own_page(browser, (1024, 768), touch=True)
    try:
        box, verdict = page.locator("#question"), page.locator("#question-verdict")
        first, second = STEPS[0]["questions"]
        page.locator("#lesson-next").tap()                                   # a tap: the first question
        assert hook(page, "step") == 1 and box.is_visible()
        assert page.locator("#question-prompt").inner_text() == first["prompt"]["it"]
        page.locator("#lesson-next").tap()                                   # its answer
        assert hook(page, "step") == 1 and verdict.inner_text().startswith("La risposta: «")
        page.locator("#lesson-prev").tap()                                   # hidden again: the question
        assert verdict.inner_text() == WORDS["it"]["questionVote"]
        page.locator("#lesson-next").tap()
        page.locator("body").click(position={"x": 5, "y": 5})
        page.keyboard.press("ArrowRight")                                    # the key: the next question
        assert hook(page, "step") == 1 and page.locator("#question-prompt").inner_text() == second["prompt"]["it"]
        page.locator("#lesson-next").focus()
        page.keyboard.press("Enter")                                         # Enter on the button: its answer
        assert hook(page, "step") == 1 and verdict.inner_text().startswith("La risposta: «")
        page.locator("#lesson-next").tap()                                   # no part left: step 2
        assert hook(page, "step") == 2 and not box.is_visible()
        page.locator("#lesson-prev").tap()                                   # none shown: back to step 1
        assert hook(page, "step") == 1 and not box.is_visible()
        page.keyboard.press("End")
        for _ in range(sum(2 if "question" in f else 1 for f in STEPS[-1]["fragments"])):
            assert not page.locator("#lesson-next").is_disabled()
            page.locator("#lesson-next").tap()
            assert hook(page, "step") == len(STEPS)
        page.locator("#lesson-next").tap()                                   # past the last part: the summary
        assert page.locator("#summary").is_visible()
        assert errors == []
    finally:
        context.close()


# What each question's answer says, in the card's words (Italian): the card (the caption and the
# parts shown) must not say it while the question is open (the lecture's facts, as the captions had them).
TELLS = {
    (1, "behind"): ["ombra di se stesso"], (1, "grazing"): ["N·cos θ", "oltre 90°, 0"],
    (3, "flat"): ["disco piatto", "un solo colore"], (3, "shadow"): ["è nero", "appena visibile"],
    (4, "view"): ["solo da N e L", "nello stesso modo"], (4, "colour"): ["componente per componente"],
    (5, "smaller"): ["più piccol"], (5, "peak"): ["il picco resta"],
    (6, "larger"): ["più largo"], (6, "match"): ["4 volte"],
    (8, "metal"): ["k_s colorato", "colore del metallo"], (8, "chrome"): ["più piccoli e brillanti"],
    (9, "far"): ["solo perché diminuisce N·L"], (9, "sun"): ["costante"],
    (12, "lost"): ["cade tra i vertici"],
}
# The probe's rect (its arrows) and the question box's, in CSS pixels: [left, top, right, bottom].
MARKER = """() => { const r = [...document.querySelectorAll('svg.vector-arrows g')].map((g) => g.getBoundingClientRect());
  return r.length ? [Math.min(...r.map((a) => a.left)), Math.min(...r.map((a) => a.top)),
                     Math.max(...r.map((a) => a.right)), Math.max(...r.map((a) => a.bottom))] : null; }"""
BOX = "() => { const r = document.querySelector('#question').getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; }"
# The equation's pieces in the card (one <math> each, wrapped at its joints) shorter than their text
# (its wrapped lines then touch: [i]) or over another ([i, j]).
OVERLAPS = """() => { const e = [...document.querySelectorAll('#lesson-figure #equation .math-line > math')], r = e.map((x) => x.getBoundingClientRect());
  const out = e.flatMap((x, i) => (r[i].height < parseFloat(getComputedStyle(x).fontSize) ? [[i]] : []));
  r.forEach((a, i) => r.forEach((b, j) => { if (i < j && a.right > b.left + 1 && b.right > a.left + 1
    && a.bottom > b.top + 1 && b.bottom > a.top + 1) out.push([i, j]); })); return out; }"""
APART = f"() => {{ const m = ({MARKER})(), b = ({BOX})(); return m !== null && (b[2] <= m[0] || m[2] <= b[0] || b[3] <= m[1] || m[3] <= b[1]); }}"


@pytest.mark.parametrize("width, height", [(1280, 720), (1024, 768)])
def test_each_question_starts_from_its_step_and_its_answer_shows_it(open_page, width, height):
    """Walked by the clicker alone: each question opens on its own step's scene (an answer's terms
    switched off do not carry into the next question), the card does not say its answer while it
    is open, and its answer's probe shows what the explanation says, the box off the probe's arrows.
    At 1024x768 too: step 1's pixel "behind the light" read N·L = 0.01 (the lesson's pixels are
    shares of the view at 1280x720, and the view's shape moved them), and step 7's answer probed the
    emission panel once a side was set aside for its box."""
    page = open_page("#step=1&lang=it", width, height)
    page.locator("body").click(position={"x": 5, "y": 5})
    card = lambda: page.locator("#lesson-caption").inner_text() + " " + page.locator("#lesson-reveals").inner_text()
    for n, step in enumerate(STEPS, 1):
        assert hook(page, "step") == n and state(page) == lesson_scene(step["scene"]), n
        assert page.evaluate(OVERLAPS) == [], n                                # the equation's lines apart
        if n == 8:                     # the caption names the step's material menu (its key c opens the drawer)
            menu = page.locator('#lesson-controls select[data-path="material.preset"]')
            options = menu.locator("option").all_inner_texts()
            assert "tasto c" not in card() and WORDS["it"]["param.material.preset"] in card()
            assert WORDS["it"]["lessonControls"] in card() and {"plastica rossa", "rame lucido"} <= set(options)
        asked = [f["question"] for f in step["fragments"] if "question" in f]
        for f in step["fragments"]:
            page.keyboard.press("PageDown")
            if "question" not in f:
                continue
            qid = f["question"]
            assert state(page) == lesson_scene(step["scene"]), (n, qid)       # its own step's scene
            open_tells = [t for later in asked[asked.index(qid):] for t in TELLS.get((n, later), [])]
            assert [t for t in open_tells if t in card()] == [], (n, qid, card())
            page.keyboard.press("PageDown")                                     # the answer
            q = next(x for x in step["questions"] if x["id"] == qid)
            probe = hook(page, "probe")
            if (n, qid) in CHECKS:
                assert CHECKS[(n, qid)](probe), (n, qid, probe)
            if "probe" in q["show"]:
                page.wait_for_function(APART, timeout=5000)                     # the box beside the arrows
        page.keyboard.press("PageDown")
    assert page.locator("#summary").is_visible()
    # a class that voted by hand answered nothing here, but saw every answer: the summary says so, each question a way back
    count = sum(len(s["questions"]) for s in STEPS)
    assert page.locator("#summary-score").inner_text() == WORDS["it"]["summaryClass"].replace("{shown}", str(count)).replace("{count}", str(count))
    results = page.locator("#summary-list li").evaluate_all("ls => ls.map((l) => l.dataset.result)")
    assert set(results) == {"shown"} and page.locator("#summary-list li button").count() == len(results)
    close, rows = page.locator("#summary-close").bounding_box(), page.locator("#summary-list").bounding_box()
    assert close["y"] >= rows["y"] + rows["height"], (close, rows)            # "close" under the list, on no line


INERT = "() => [...document.body.children].filter((e) => e.inert).map((e) => e.id || e.tagName)"


def test_a_step_key_closes_the_summary_and_it_tells_the_answers_shown(open_page):
    """Lecturer's trial (issue 18): PageDown past step 12 opened the summary; Home and "6"+Enter then
    changed the step behind it, the summary stayed and the page was left inert. A key that changes the
    step closes the summary first and goes; PageUp closes it alone. The answers the clicker showed to
    the class are in the summary as shown (their right choice), not as unanswered."""
    page = open_page("#step=12&lang=it")
    page.locator("body").click(position={"x": 5, "y": 5})
    last = STEPS[11]

    def to_summary():
        for _ in range(len(last["fragments"]) + 3 + 1):
            if page.locator("#summary").is_visible():
                return
            page.keyboard.press("PageDown")
        assert page.locator("#summary").is_visible()

    to_summary()
    rows = page.locator("#summary-list li")
    results = rows.evaluate_all("ls => ls.map((l) => l.dataset.result)")
    expected = [("shown" if n == 12 else "open") for n, s in enumerate(STEPS, 1) for _ in s["questions"]]
    assert results == expected
    for q, row in zip(last["questions"], rows.all()[-len(last["questions"]):]):
        told = WORDS["it"]["summaryShown"].replace("{answer}", f"{'ABCD'[q['answer']]}. {q['choices'][q['answer']]['it']}")
        assert told in row.inner_text() and WORDS["it"]["summaryOpen"] not in row.inner_text()
    assert page.locator("#summary-score").inner_text() != WORDS["it"]["summaryNone"]
    page.keyboard.press("Home")                           # the first step, the summary gone, the page usable
    assert page.locator("#summary").is_hidden() and hook(page, "step") == 1 and page.evaluate(INERT) == []
    page.click("#lesson-next", timeout=5000)
    assert page.locator("#question").is_visible()         # the card's button acted: step 1's question
    for keys, step in ((["End"], 12), (["6", "Enter"], 6)):
        page.keyboard.press("End")
        to_summary()
        for key in keys:
            page.keyboard.press(key)
        assert page.locator("#summary").is_hidden() and hook(page, "step") == step and page.evaluate(INERT) == [], keys
    page.keyboard.press("End")
    to_summary()
    page.keyboard.press("PageUp")                         # back: the summary closed, step 12 as it was
    assert page.locator("#summary").is_hidden() and hook(page, "step") == 12 and page.evaluate(INERT) == []
    assert page.locator("#lesson-part").is_disabled()      # its parts all still shown


# A student alone (issue 19 §1's trial): a phone and a tablet by touch, a laptop by mouse.
SIZES = {"phone": ((390, 844), True), "tablet": ((820, 1180), True), "laptop": ((1366, 768), False)}
# The rects of a selector's elements (CSS pixels: [left, top, right, bottom]) and whether the point
# at each one's centre hits it (elementFromPoint: nothing over it, the status line included).
RECTS = """(sel) => [...document.querySelectorAll(sel)].map((e) => { const r = e.getBoundingClientRect(),
  hit = document.elementFromPoint((r.left + r.right) / 2, (r.top + r.bottom) / 2);
  return [r.left, r.top, r.right, r.bottom, Boolean(hit && e.contains(hit))]; })"""


def in_sight(page, selector, within=None):
    """Every element of `selector` whole inside the viewport (and inside the box `within`, not
    scrolled out of it) and on top at its centre."""
    width, height = page.viewport_size["width"], page.viewport_size["height"]
    rects = page.evaluate(RECTS, selector)
    assert rects, selector
    outer = page.evaluate(RECTS, within)[0] if within else [0, 0, width, height]
    for left, top, right, bottom, hit in rects:
        assert max(0, outer[0]) <= left + 0.5 and right <= min(width, outer[2]) + 0.5 and max(0, outer[1]) <= top + 0.5 \
            and bottom <= min(height, outer[3]) + 0.5 and hit, (selector, left, top, right, bottom, hit, outer)
    return rects


def spheres(page, view, names):
    """The CSS rects ([left, top, right, bottom]) of the object drawn in the panels labelled `names`
    (each panel from its label to the next label right of it, or the view's edge, and down to the view's foot)."""
    labels = page.locator(".panel-label").evaluate_all(
        "ls => ls.map((l) => { const r = l.getBoundingClientRect(); return [l.textContent, r.left, r.top]; })")
    px = pixels(page)
    k = px.shape[1] / view["width"]
    out = []
    for name in names:
        _, x, y = next(label for label in labels if label[0] == name)
        right = min([a for t, a, c in labels if abs(c - y) < 2 and a > x + 2], default=view["x"] + view["width"])
        x0, x1, y0 = int((x - view["x"] - 4) * k), int((right - view["x"] - 4) * k), int((y - view["y"] - 4) * k)
        part = px[y0:, x0:x1, 3] > 0
        rows, cols = np.nonzero(part.any(1))[0], np.nonzero(part.any(0))[0]
        assert rows.size, name
        out.append([view["x"] + (x0 + cols[0]) / k, view["y"] + (y0 + rows[0]) / k, view["x"] + (x0 + cols[-1] + 1) / k, view["y"] + (y0 + rows[-1] + 1) / k])
    return out


@pytest.mark.parametrize("size", SIZES)
def test_a_student_alone_sees_each_whole_question_and_its_answer(browser, size):
    """A student alone, by touch on a phone (390x844) and a tablet (820x1180), by mouse on a laptop
    (1366x768), the whole lesson by the card's "next": each question's heading and every choice on
    screen and on top where tapped, the verdict and the explanation in sight after the tap, the
    view not under the box where the screen is narrow (it shows the answer), the box opaque and off
    the pixel its answer probes on the laptop (step 5: the n = 100 highlight); past step 12's last
    part, "next" opens the summary."""
    (w, h), touch = SIZES[size]
    context, page, errors = own_page(browser, (w, h), touch=touch, mobile=touch)
    try:
        press = (lambda loc: loc.tap()) if touch else (lambda loc: loc.click())
        for n, step in enumerate(STEPS, 1):
            for f in step["fragments"]:
                press(page.locator("#lesson-next"))
                if "question" not in f:
                    continue
                q = next(x for x in step["questions"] if x["id"] == f["question"])
                assert page.locator("#question-prompt").inner_text() == q["prompt"]["it"], (size, n)
                in_sight(page, "#question h2", "#question")
                choices = in_sight(page, "#question-choices button", "#question")
                assert len(choices) == len(q["choices"]), (size, n)
                view = page.locator("#view").bounding_box()
                b = page.evaluate(BOX)
                if w <= 820:                                             # the box not over the view
                    assert b[3] <= view["y"] + 1 or b[1] >= view["y"] + view["height"] - 1 or b[0] >= view["x"] + view["width"] - 1, (size, n, b, view)
                else:
                    color = page.evaluate("getComputedStyle(document.querySelector('#question')).backgroundColor")
                    assert color.startswith("rgb(") or color.endswith(", 1)"), (size, color)   # opaque
                    if (n, q["id"]) == (5, "peak"):                      # off the n = 10 and n = 100 spheres it asks about
                        for sphere in spheres(page, view, ("n = 10", "n = 100")):
                            assert b[2] <= sphere[0] or sphere[2] <= b[0] or b[3] <= sphere[1] or sphere[3] <= b[1], (size, b, sphere)
                press(page.locator("#question-choices button").nth((q["answer"] + 1) % len(q["choices"])))
                assert page.locator("#question-verdict").inner_text().startswith("Sbagliato"), (size, n)
                in_sight(page, "#question-verdict", "#question")
                in_sight(page, "#question-explain", "#question")
                in_sight(page, "#lesson-next")                           # the way on, in reach
            assert hook(page, "step") == n, (size, n)
            press(page.locator("#lesson-next"))                          # the next step; past the last part, the summary
        assert page.locator("#summary").is_visible(), size
        assert errors == []
    finally:
        context.close()


def test_an_answers_numbers_never_show_their_placeholders(open_page):
    """Student's trial 3 (phone, step 6): the answer shown, then «n × 4» ticked as the caption asks:
    the explanation read "N·H = {dot} e (N·H)^n = {specular}" (the change let the probe go). Without a
    probe it says where the numbers come from; a pixel probed again fills them."""
    page = open_page("#step=6&lang=it")
    page.locator("body").click(position={"x": 5, "y": 5})
    for _ in range(8):
        page.keyboard.press("PageDown")
        text = page.locator("#question-explain").inner_text() if page.locator("#question").is_visible() else ""
        if "N·H" in text:
            break
    assert "N·H" in text and not UNFILLED.search(text), text
    page.click("#blinn-match")
    assert page.locator("#blinn-match").is_checked()
    text = page.locator("#question-explain").inner_text()
    assert not UNFILLED.search(text), text
    if hook(page, "probe") is None:
        assert WORDS["it"]["questionProbeAgain"] in text, text
        x, y, w, h = hook(page, "panels")[1]["rect"]          # the right half, where it is drawn (beside the box's aside)
        click_pixel(page, x + w // 2, y + int(h * 0.45))
        text = page.locator("#question-explain").inner_text()
        assert hook(page, "probe") is not None and "?" not in text and WORDS["it"]["questionProbeAgain"] not in text, text


def test_a_part_shown_after_an_answer_closes_the_answer_and_the_counter_ends(open_page):
    """Both trials 3 (step 12): past the second answer the next part switched the comparison to flat |
    per vertex while the answered card stayed, its explanation now about the other panel; and the
    part counter read "parte 5 di 5" before and after the last part. The part shown closes the answer
    (PageUp brings it back, the comparison back too); once every part is shown the counter says so."""
    page = open_page("#step=12&lang=it")
    page.locator("body").click(position={"x": 5, "y": 5})
    fragments = STEPS[11]["fragments"]
    count = sum(2 if "question" in f else 1 for f in fragments)
    assert "show" in fragments[-1] and "question" in fragments[-2]
    for _ in range(count - 1):
        page.keyboard.press("PageDown")
    assert page.locator("#question").is_visible()                        # the last answer
    counter = page.locator("#lesson-part").inner_text()
    compare = hook(page, "ui")["compare"]
    page.keyboard.press("PageDown")                                      # the last part: a comparison shown
    assert hook(page, "ui")["compare"] == fragments[-1]["show"]["ui"]["compare"] != compare
    assert page.locator("#question").is_hidden()
    assert page.locator("#lesson-part").inner_text() != counter
    assert page.locator("#lesson-part").inner_text() == WORDS["it"]["lessonPartsAll"].replace("{count}", str(count))
    page.keyboard.press("PageUp")
    assert hook(page, "ui")["compare"] == compare and page.locator("#question").is_visible()
    assert page.locator("#lesson-part").inner_text() == counter


def test_step_12s_last_part_shows_flat_shadings_one_colour_per_triangle(open_page):
    """Lecturer's trial 4 (step 12): the last part, "flat | per vertex: flat gives one colour per
    triangle", came on the answer's mesh of detail 4 under the magenta wireframe, which covered the
    shading: no triangle's colour could be seen. At that part the flat half shows triangles large
    enough to read, each one colour (a region of one exact RGB), neighbours different, and the
    wireframe covers under 5 % of the sphere."""
    from scipy import ndimage
    page = open_page("#step=12&lang=it")
    page.locator("body").click(position={"x": 5, "y": 5})
    count = sum(2 if "question" in f else 1 for f in STEPS[11]["fragments"])
    for _ in range(count):
        page.keyboard.press("PageDown")
    assert hook(page, "ui")["compare"] == "flat-vertex"
    page.wait_for_timeout(300)
    rgb = pixels(page)[:, :, :3].astype(int)
    flat = rgb[:, : rgb.shape[1] // 2]                                   # the left panel: flat
    sphere = flat.sum(axis=2) > 30
    wire = sphere & (flat[:, :, 0] - flat[:, :, 1] > 40)                 # magenta: R over G (the blue sphere has R <= G)
    assert wire.sum() < 0.05 * sphere.sum(), (wire.sum(), sphere.sum())
    # regions of one exact colour inside the sphere: a triangle's interior each
    key = (flat[:, :, 0] << 16) | (flat[:, :, 1] << 8) | flat[:, :, 2]
    regions = []
    for colour in np.unique(key[sphere]):
        labels, n = ndimage.label((key == colour) & sphere)
        sizes = np.bincount(labels.ravel())[1:]
        regions += [(int(colour), int(size)) for size in sizes if size >= 40]
    assert len(regions) >= 20, len(regions)
    assert len({c for c, _ in regions}) >= 20                            # neighbouring triangles differ
    assert sum(size for _, size in regions) >= 0.5 * sphere.sum(), (sum(size for _, size in regions), sphere.sum())


def test_the_question_box_leaves_the_steps_table_in_sight(open_page):
    """Lecturer's and laptop trials 3 (step 8): both questions' boxes lay over the lecture's table of
    materials, though the first asks to read its numbers. At 1280x720 and 1920x1080 the box is off
    the table while asked and once answered."""
    page = open_page("#step=8&lang=it", 1280, 720)
    for size in ((1280, 720), (1920, 1080)):
        page.set_viewport_size({"width": size[0], "height": size[1]})
        page.evaluate("location.hash = '#step=1&lang=it'")
        page.wait_for_function("window.lightingExplorer.step === 1")
        page.evaluate("location.hash = '#step=8&lang=it'")
        page.wait_for_function("window.lightingExplorer.step === 8")
        page.locator("body").click(position={"x": 5, "y": 5})
        table = page.locator("#material-slide")
        assert table.is_visible(), size
        for part in range(4):                                # two questions, each asked and answered
            page.keyboard.press("PageDown")
            page.wait_for_timeout(100)
            a, b = page.locator("#question").bounding_box(), table.bounding_box()
            apart = a["x"] + a["width"] <= b["x"] or b["x"] + b["width"] <= a["x"] or a["y"] + a["height"] <= b["y"] or b["y"] + b["height"] <= a["y"]
            assert page.locator("#question").is_visible() and apart, (size, part, a, b)


def test_in_large_text_each_question_box_shows_whole(open_page):
    """Lecturer's trial (issue 18, 1920x1080, large text, step 6): the question's box was cut, its
    words scrolled inside it and the choices were not all in sight. In large text (its button) at
    1920x1080 and 1280x720, every step's every question, asked and answered: nothing of the box
    scrolls (scrollHeight <= clientHeight + 1) and the box lies inside the screen."""
    page = open_page("#step=1&lang=it", 1920, 1080)
    page.click("#large-text")
    assert page.locator("#large-text").get_attribute("aria-pressed") == "true"
    cut = []
    for size in ((1920, 1080), (1280, 720)):
        page.set_viewport_size({"width": size[0], "height": size[1]})
        for n, step in enumerate(STEPS, 1):
            page.evaluate(f"location.hash = '#step={n}&lang=it'")
            page.wait_for_function(f"window.lightingExplorer.step === {n}")
            page.locator("body").click(position={"x": 5, "y": 5})
            for f in step["fragments"]:
                if "question" not in f:
                    continue
                for moment in ("asked", "answered"):
                    page.keyboard.press("PageDown")
                    settled(page)                        # the box placed (and sized) for what it holds
                    m = page.locator("#question").evaluate("""(b) => { const r = b.getBoundingClientRect();
                        return { shown: b.checkVisibility(), scroll: b.scrollHeight, client: b.clientHeight,
                          inside: r.left >= 0 && r.top >= 0 && r.right <= innerWidth && r.bottom <= innerHeight }; }""")
                    if not (m["shown"] and m["scroll"] <= m["client"] + 1 and m["inside"]):
                        cut.append((size, n, f["question"], moment, m))
    assert cut == [], cut


def test_an_answer_shows_its_fact_on_the_steps_scene_after_the_student_moved_the_light(open_page):
    """Student's trial (phone): the light moved to the other side before the step's question, the
    answer said "Al pixel ispezionato N·L = 0.85 < 0", a lit pixel named as the shadow's: its
    explanation speaks of the step's scene. The answer is shown on the step's scene (its parts'
    changes kept); the previous press gives the student's scene back."""
    page = open_page("#step=1&lang=it")
    slider = page.locator('#lesson-controls input[type=range][data-path="lights.0.direction.0"]')
    slider.focus()
    page.keyboard.press("End")                                  # D.x = 1: the light from the other side
    moved = hook(page, "scene")["lights"][0]["direction"]
    assert moved[0] == 1
    page.locator("#view").focus()
    page.keyboard.press("PageDown")                             # the question, then its answer
    page.keyboard.press("PageDown")
    page.wait_for_function("document.querySelector('#question-explain').textContent.includes('N·L =')")
    text = page.locator("#question-explain").inner_text()
    m = re.search(r"N·L = (-?[\d.]+)", text)
    assert m, text
    ndotl = float(m.group(1))
    assert ndotl < 0, text
    assert hook(page, "scene")["lights"][0]["direction"] == lesson_scene("01-lambert.json")["lights"][0]["direction"]
    page.keyboard.press("PageUp")                               # the answer hidden: the student's light again
    page.wait_for_timeout(200)
    assert hook(page, "scene")["lights"][0]["direction"] == moved


# How many of the view's object pixels the box covers (the canvas's pixels with alpha > 0: the
# renderer clears the background to alpha 0), as drawn now.
BOX_OVER_OBJECTS = """() => {
  const c = document.querySelector('#view'), v = c.getBoundingClientRect(), b = document.querySelector('#question').getBoundingClientRect();
  const p = window.lightingExplorer.renderer.readPixels(), kx = p.width / v.width, ky = p.height / v.height;
  const x0 = Math.max(0, Math.floor((b.left - v.left) * kx)), x1 = Math.min(p.width, Math.ceil((b.right - v.left) * kx));
  const y0 = Math.max(0, Math.floor((b.top - v.top) * ky)), y1 = Math.min(p.height, Math.ceil((b.bottom - v.top) * ky));
  let over = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) over += p.data[4 * (y * p.width + x) + 3] > 0;
  return over;
}"""


# How far the panels' bounding box is off the canvas's centre, across and down, in the canvas's
# pixels: 0 where the whole canvas holds them (no side set aside for a box).
PANELS_OFF_CENTRE = """() => { const p = window.lightingExplorer.panels, [w, h] = window.lightingExplorer.viewSize;
  const span = (i) => [Math.min(...p.map((q) => q.rect[i])), Math.max(...p.map((q) => q.rect[i] + q.rect[i + 2]))];
  const [[x0, x1], [y0, y1]] = [span(0), span(1)];
  return [Math.abs(x0 - (w - x1)), Math.abs(y0 - (h - y1))]; }"""


# Where the box and the panels are, and whether something still moves (view/adaptive.js): once it is
# the same two looks three frames apart at rest, the placing is done (lesson/questions.js places the
# box two frames after a change; a side set aside draws the objects anew, and the box looks again).
PLACED = """() => { const b = document.querySelector('#question').getBoundingClientRect();
  return JSON.stringify([b.left, b.top, b.width, b.height, window.lightingExplorer.panels.map((p) => p.rect),
                         window.lightingExplorer.adaptive.moving]); }"""


def settled(page, tries=90):
    was = None
    for _ in range(tries):
        after_frames(page, 3)
        now = page.evaluate(PLACED)
        if now == was and not json.loads(now)[-1]:
            return
        was = now
    raise AssertionError(f"the question box still moving after {tries * 3} frames")


@pytest.mark.parametrize("width, height, large", [(1280, 720, False), (1024, 768, False), (1280, 720, True)])
def test_every_question_box_sits_off_the_objects(open_page, width, height, large):
    """Lecturer's trial (issue 18): the question box covered what the question asks about: at step
    7 the ambient and emission panels, at step 5 the spheres of n = 1 and n = 10 and their labels,
    at step 8 the sphere whose reflection it asks about, at 9 and 11 the far plane and the light's
    handle. Every question and every answer of the lesson covers no pixel of an object: where the
    view has no room off them, a side of it is set aside for the box (the objects drawn beside it),
    and given back once the box is gone. In large text too (a later trial: the box, too tall for a
    column at the left, lay over the view's whole foot, over half of step 1's sphere, step 8's brass
    sphere and step 12's two spheres)."""
    page = open_page("#step=1&lang=it", width, height)
    page.locator("#view").focus()
    if large:
        page.keyboard.press("g")
        assert hook(page, "ui")["large"]
    seen = 0
    while True:
        step = hook(page, "step")
        settled(page)                                    # the box placed again once the view is drawn
        if page.locator("#question").is_visible():
            seen += 1
            assert page.evaluate(BOX_OVER_OBJECTS) == 0, (step, page.evaluate("document.querySelector('#question').dataset.state"))
        else:
            assert max(page.evaluate(PANELS_OFF_CENTRE)) <= 3, step      # the whole view the objects' again
        if step == len(STEPS) and page.locator("#lesson-part").is_disabled():
            break
        page.keyboard.press("PageDown")
    assert seen == 2 * sum(len(s.get("questions", [])) for s in STEPS)
