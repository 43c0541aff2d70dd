"""The lesson's layout on a projector, walked with PageDown as a lecturer does: the view whole on
the screen and >= 70 % of it in every step (the lesson card sits atop the side column, not above
the view), nothing cut, the step's own figure beside its caption, no empty heading left in the
side column, and the tennis figure and the probe's numbers whole in large text. The shares per
step go to output/layout-shares-lesson.json."""
import json
from pathlib import Path

import pytest

from helpers import clicker_next
from reference.paths import LESSON_FILE, ROOT

MEASURE = (Path(__file__).parent / "js" / "measure-layout.js").read_text(encoding="utf-8")
STEPS = json.loads(LESSON_FILE.read_text("utf-8"))["steps"]
OUTPUT = ROOT / "output"
SHARES = {}
# The plot titles as the page words them (ui/i18n.js), written out here by hand.
PLOT_TITLES = {"lobe": {"it": "lobo speculare cosⁿ", "en": "specular lobe cosⁿ"},
               "attenuation": {"it": "attenuazione in funzione della distanza", "en": "attenuation against distance"},
               "spot": {"it": "fattore dello spot in funzione dell'angolo", "en": "spot factor against angle"}}

INSIDE = """(sel) => { const e = document.querySelector(sel); if (!e) return null;
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 && r.left >= 0 && r.top >= 0 && r.right <= innerWidth && r.bottom <= innerHeight; }"""




def open_lesson(browser, width, height, lang, large):
    """The page as it opens (on the lesson's step 1), the language chosen in the drawer and large
    text by its key."""
    page = browser.page
    page.set_viewport_size({"width": width, "height": height})
    browser.console_errors.clear()
    assert browser.open() is None
    assert page.evaluate("window.lightingExplorer.step") == 1
    if lang != "it":
        page.click("#drawer-button")
        page.select_option("#language", lang)
        page.keyboard.press("Escape")
    page.locator("#view").focus()
    if large:
        page.keyboard.press("g")
    assert page.evaluate("document.body.classList.contains('large')") == large
    page.wait_for_timeout(100)
    return page


def step_measure(page):
    m = page.evaluate(MEASURE)
    m["title"] = page.evaluate(INSIDE, "#lesson-title")
    m["caption"] = page.evaluate(INSIDE, "#lesson-caption")
    m["nav"] = [page.evaluate(INSIDE, s) for s in ("#lesson-prev", "#lesson-count", "#lesson-next", "#lesson-exit")]
    m["inSide"] = page.evaluate("document.querySelector('.side').contains(document.querySelector('#lesson'))")
    return m


@pytest.mark.parametrize("width, height, large, lang", [
    (1280, 720, False, "it"), (1280, 720, False, "en"), (1280, 720, True, "it"), (1280, 720, True, "en"),
    (1920, 1080, False, "it"), (1920, 1080, True, "it")])
def test_every_step_keeps_the_whole_view_in_sight(browser, width, height, large, lang):
    """Defect 1: the caption above the view pushed the canvas ~200 px below a 720-px screen.
    The title, caption and nav buttons are inside the viewport itself (atop the side column, with
    no scrolling), in every step."""
    page = open_lesson(browser, width, height, lang, large)
    key = f"{width}x{height} {'large' if large else 'normal'} {lang}"
    SHARES[key] = {}
    for n in range(1, len(STEPS) + 1):
        page.wait_for_timeout(50)
        assert page.evaluate("window.lightingExplorer.step") == n
        m = step_measure(page)
        SHARES[key][n] = round(m["share"], 4)
        assert m["inside"], (n, m["view"])
        assert m["share"] >= 0.70, (n, m["share"])
        assert m["overflowing"] == [], (n, m["overflowing"])
        assert m["docScroll"] == [width, height], (n, m["docScroll"])
        assert m["inSide"] and m["title"] and all(m["nav"]), (n, m)
        assert m["caption"], (n, "the caption runs past the foot of the screen")   # in large text too
        assert page.locator("#lesson-caption").inner_text() == STEPS[n - 1]["caption"][lang]
        if n < len(STEPS):
            clicker_next(page)                    # a step's parts first
    assert browser.console_errors == []
    OUTPUT.mkdir(exist_ok=True)
    (OUTPUT / "layout-shares-lesson.json").write_text(json.dumps({"shares": SHARES}, indent=1, sort_keys=True))


def test_the_canvas_takes_only_the_room_left_in_the_stage(browser, page):
    """view/frame.js sizes the canvas from the stage less any other visible thing in it: a note put
    above the view shrinks the canvas by its height, so the view stays whole on the screen."""
    before = page.locator("#view").bounding_box()
    page.evaluate("""() => { const p = document.createElement('p'); p.id = 'test-note'; p.style.height = '150px'; p.style.margin = '0';
      document.querySelector('.stage').prepend(p); }""")
    clicker_next(page)                         # a step redraws the view
    page.wait_for_timeout(100)
    after = page.locator("#view").bounding_box()
    assert after["y"] >= before["y"] + 149
    assert after["y"] + after["height"] <= 720 and after["height"] <= before["height"] - 149
    page.evaluate("document.querySelector('#test-note').remove()")


def figure_plots(page):
    """The plots shown in the lesson's figure: [(title, points in its curve, inside the viewport)]."""
    return page.evaluate("""() => [...document.querySelectorAll('#lesson-figure figure.plot-box')]
      .filter((f) => f.getBoundingClientRect().height > 0)
      .map((f) => { const r = f.getBoundingClientRect(), path = f.querySelector('svg path.series.main, svg path.series');
        return [f.querySelector('.plot-title').textContent, path ? path.getAttribute('d').split(/[ML]/).filter((s) => s.trim()).length : 0,
                r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth]; })""")


@pytest.mark.parametrize("lang", ["it", "en"])
def test_each_step_shows_its_own_plot(browser, lang):
    """Defect 2: steps 5, 10 and 11 all showed the whole plots box (the wrong plot, or titles
    alone). Each shows exactly its own plot, with its curve, in sight; and the plots go back."""
    page = open_lesson(browser, 1280, 720, lang, False)
    want = {5: "lobe", 10: "attenuation", 11: "spot"}
    for n in range(1, 13):
        plots = figure_plots(page)
        if n in want:
            assert len(plots) == 1, (n, plots)
            title, points, inside = plots[0]
            assert title.startswith(PLOT_TITLES[want[n]][lang]), (n, title)
            assert points > 20 and inside, (n, plots)
            if n == 10:                                  # the lecture's curve and the physical 1/d^2
                assert page.locator("#lesson-figure [data-plot=attenuation] path.series.physical").count() == 1
        else:
            assert plots == [], (n, plots)
        if n < 12:
            clicker_next(page)
    # back in the side column after the lesson, all three (step 12's point light: its note in the spot's place)
    page.click("#lesson-exit")
    assert page.locator(".side .plots #plots-figures [data-plot]").count() == 3
    assert all(page.locator(".side .plots #plots-figures [data-plot]").nth(i).is_visible() for i in range(3))


def visible_empty_headings(page):
    """The side column's visible headings with nothing visible under them (up to the next heading)."""
    return page.evaluate("""() => [...document.querySelectorAll('.side section.probe > h2, .side section.plots > h2')]
      .filter((h) => h.getBoundingClientRect().height > 0)
      .filter((h) => { let e = h.nextElementSibling;
        for (; e && e.tagName !== 'H2'; e = e.nextElementSibling) if (e.getBoundingClientRect().height > 0) return false;
        return true; })
      .map((h) => h.textContent.trim())""")


def test_a_heading_whose_content_moved_is_hidden_and_comes_back(browser, page):
    """Defect 3: steps 1, 2, 4, 7 left "Le palline da tennis" / "Equazione" empty in the side column."""
    headings = {}
    for n in range(1, 13):
        headings[n] = visible_empty_headings(page)
        assert headings[n] == [], (n, headings[n])
        if n < 12:
            clicker_next(page)
    tennis = page.locator(".side .plots h2[data-t=tennis]")
    equation = page.locator("#equation-title")
    for _ in range(5):                                   # back to step 7 with the on-screen button
        page.click("#lesson-prev")
    assert page.evaluate("window.lightingExplorer.step") == 7
    assert not equation.is_visible() and tennis.is_visible()
    # its box, the equation and numbers moved, shows only what is left in it (the probe's diagram), never empty
    assert page.locator(".side section.probe").is_visible() == page.locator("#probe-diagram").is_visible()
    page.click("#lesson-prev")                           # step 6: the equation back under its heading
    assert equation.is_visible() and page.locator(".side #equation").is_visible()
    for _ in range(5):
        page.keyboard.press("PageUp")
    assert page.evaluate("window.lightingExplorer.step") == 1
    assert not tennis.is_visible() and not equation.is_visible()   # no equation taught yet: no heading
    page.click("#lesson-exit")                           # out of the lesson everything is in its place
    assert tennis.is_visible() and equation.is_visible() and visible_empty_headings(page) == []


READOUT = """() => { const svg = document.querySelector('#lesson-figure #tennis-figure svg'), box = svg.viewBox.baseVal;
  const b = svg.querySelector('text').getBBox();
  return [b.x >= box.x, b.y >= box.y, b.x + b.width <= box.x + box.width, b.y + b.height <= box.y + box.height + 0.5]; }"""


@pytest.mark.parametrize("lang", ["it", "en"])
def test_large_text_cuts_nothing_in_steps_1_and_7(browser, lang):
    """Defect 4: in large text the tennis readout "N cos θ" was cut and step 7's probe numbers ran
    out of the card. The rays slider shows its value, as the tilt one does."""
    page = open_lesson(browser, 1280, 720, lang, True)
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [], m["overflowing"]
    assert page.evaluate(READOUT) == [True] * 4
    assert "N cos θ" in page.locator("#lesson-figure #tennis-figure svg text").first.text_content()
    rays = page.locator("#lesson-figure #tennis-n")
    assert page.locator("#tennis-n-value").inner_text() == rays.input_value() == "12"
    rays.focus()
    page.keyboard.press("ArrowRight")                    # the slider's own key moves it, not the step
    assert page.locator("#tennis-n-value").inner_text() == "13"
    assert page.evaluate("window.lightingExplorer.step") == 1
    assert "/ 13;" in page.locator("#lesson-figure #tennis-figure svg text").first.text_content()
    for _ in range(6):
        clicker_next(page)
    assert page.evaluate("window.lightingExplorer.step") == 7
    page.wait_for_timeout(100)
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [], m["overflowing"]
    values = page.evaluate("""() => { const box = document.querySelector('#lesson-figure').getBoundingClientRect();
      const p = document.querySelector('#lesson-figure #probe-values');
      const r = p.getBoundingClientRect();
      return [p.textContent.trim().length > 0, r.left >= box.left - 0.5, r.right <= box.right + 0.5, p.scrollWidth <= p.clientWidth + 1]; }""")
    assert values == [True] * 4
