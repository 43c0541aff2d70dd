"""The lesson's layout on a projector, walked with PageDown as a lecturer does: the view whole on
the screen and >= 70 % of it in every step (the lesson card sits atop the side column, not above
the view), nothing cut, the step's own figure beside its caption, no empty heading left in the
side column, and the tennis figure and the probe's numbers whole in large text. The shares per
step go to output/layout-shares-lesson.json."""
import json
from pathlib import Path

import pytest

from conftest import drawer
from helpers import after_frames, clicker_next, hook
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


WALKS = {}   # key -> (records, what the walk raised or None): one walk of the lesson read by several tests


def shared_walk(key, walk):
    """walk(records) once per key for the module: the tests that look at the same walk (the same
    page, size, language, text size and keys pressed) read its records, each asserting its own on
    them in its own order; what the walk raised is raised in each of them after its records."""
    if key not in WALKS:
        records = []
        try:
            walk(records)
            WALKS[key] = (records, None)
        except Exception as e:                   # an assertion of the walk's own (open_lesson's), a step not left
            WALKS[key] = (records, e)
    return WALKS[key]


def layout_at_arrival(page):
    """What test_every_step_keeps_the_whole_view_in_sight reads of a step just arrived at, once
    it is laid out: a stage that changed size resizes the view a frame or two later (step 8)."""
    return {"step": hook(page, "step"), "measure": step_measure(page),
            "caption": page.locator("#lesson-caption").inner_text()}


def lesson_walk(browser, width, height, lang, large):
    """open_lesson's page walked by the clicker through every step (test_every_step_keeps_the_whole_view_in_sight
    and test_each_step_shows_its_own_plot): at each step's arrival the plots in its figure, then,
    4 frames later, its layout; after the last step the console's errors, then the lesson left and
    the side column's plots; at steps 5 and 10, 2 frames after arrival, whether a curve runs through
    the plot's legend (test_the_plots_legends_sit_where_no_curve_goes). Records: [{plots, physical,
    legend, layout}, ..., {errors}, {back}]."""
    def walk(out):
        page = open_lesson(browser, width, height, lang, large)
        for n in range(1, len(STEPS) + 1):
            at = {"plots": figure_plots(page)}
            if n == 10:
                at["physical"] = page.locator("#lesson-figure [data-plot=attenuation] path.series.physical").count()
            after_frames(page)
            if n in LEGENDS:                      # test_the_plots_legends_sit_where_no_curve_goes's, 2 frames after arrival
                at["legend"] = (hook(page, "step"), page.evaluate(LEGEND_ON_CURVES, LEGENDS[n]))
            after_frames(page)                    # 4 frames in all
            at["layout"] = layout_at_arrival(page)
            out.append(at)
            if n < len(STEPS):
                clicker_next(page)                # a step's parts first
        out.append({"errors": list(browser.console_errors)})
        page.click("#lesson-exit")
        side = page.locator(".side .plots #plots-figures [data-plot]")
        out.append({"back": (side.count(), [side.nth(i).is_visible() for i in range(3)])})
    return shared_walk(("lesson", width, height, lang, large), walk)


@pytest.mark.parametrize("width, height, large, lang", [
    (1280, 720, False, "it"), (1280, 720, False, "en"), (1280, 720, True, "it"), (1280, 720, True, "en"),
    (1920, 1080, False, "it"), (1920, 1080, True, "it")])
def test_every_step_keeps_the_whole_view_in_sight(browser, width, height, large, lang):
    """Defect 1: the caption above the view pushed the canvas ~200 px below a 720-px screen.
    The title, caption and nav buttons are inside the viewport itself (atop the side column, with
    no scrolling), in every step."""
    if lang == "it" and (width, height, large) in CARD_WALKS:    # the same walk as the card's test's Italian one
        records, raised = card_walk(browser, width, height, large)
        layouts = [r["layout"] for r in records if "layout" in r]
        errors = next((r["errors_it"] for r in records if "errors_it" in r), None)
    else:
        records, raised = lesson_walk(browser, width, height, lang, large)
        layouts = [r["layout"] for r in records if "layout" in r]
        errors = next((r["errors"] for r in records if "errors" in r), None)
    key = f"{width}x{height} {'large' if large else 'normal'} {lang}"
    SHARES[key] = {}
    for n, at in zip(range(1, len(STEPS) + 1), layouts):
        assert at["step"] == n
        m = at["measure"]
        SHARES[key][n] = round(m["share"], 4)
        assert m["inside"], (n, m["view"])
        assert m["share"] >= 0.70, (n, m["share"])
        assert m["overflowing"] == [], (n, m["overflowing"])
        assert m["docScroll"] == [width, height], (n, m["docScroll"])
        assert m["inSide"] and m["title"] and all(m["nav"]), (n, m)
        assert m["caption"], (n, "the caption runs past the foot of the screen")   # in large text too
        assert at["caption"] == STEPS[n - 1]["caption"][lang]
    if raised:
        raise raised
    assert len(layouts) == len(STEPS) and errors == []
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
    records, raised = lesson_walk(browser, 1280, 720, lang, False)   # test_every_step_keeps_the_whole_view_in_sight's walk
    want = {5: "lobe", 10: "attenuation", 11: "spot"}
    for n, at in zip(range(1, 13), [r for r in records if "plots" in r]):
        plots = at["plots"]
        if n in want:
            assert len(plots) == 1, (n, plots)
            title, points, inside = plots[0]
            assert title.startswith(PLOT_TITLES[want[n]][lang]), (n, title)
            assert points > 20 and inside, (n, plots)
            if n == 10:                                  # the lecture's curve and the physical 1/d^2
                assert at["physical"] == 1
        else:
            assert plots == [], (n, plots)
    if raised:
        raise raised
    # back in the side column after the lesson, all three (step 12's point light: its note in the spot's place)
    count, visible = records[-1]["back"]
    assert count == 3
    assert all(visible)


LEGEND_ON_CURVES = """(plot) => {
  const svg = [...document.querySelectorAll(`#lesson-figure [data-plot=${plot}] svg.plot`)].find((e) => e.getBoundingClientRect().height > 0);
  if (!svg) return null;
  // the legend's box (its words and the short line of each series' style), on the screen
  const parts = [...svg.querySelectorAll('.legend, .legend-key')].map((e) => e.getBoundingClientRect());
  if (!parts.length) return null;
  const box = parts.reduce((u, r) => ({ l: Math.min(u.l, r.left), t: Math.min(u.t, r.top), r: Math.max(u.r, r.right), b: Math.max(u.b, r.bottom) }),
    { l: Infinity, t: Infinity, r: -Infinity, b: -Infinity });
  // each curve's points on the screen (a clipped curve's only where it is drawn: inside the plot's frame)
  const frame = svg.querySelector('rect.frame'), f = frame && frame.getBoundingClientRect();
  const on = [];
  for (const path of svg.querySelectorAll('path.series')) {
    const m = path.getScreenCTM(), n = path.getTotalLength();
    for (let k = 0; k <= 2000; k++) {
      const q = path.getPointAtLength((n * k) / 2000).matrixTransform(m);
      if (path.hasAttribute('clip-path') && f && (q.x < f.left || q.x > f.right || q.y < f.top || q.y > f.bottom)) continue;
      if (q.x >= box.l && q.x <= box.r && q.y >= box.t && q.y <= box.b) on.push([path.getAttribute('class'), Math.round(q.x), Math.round(q.y)]);
    }
  }
  return { box, on: on.slice(0, 5), count: on.length };
}"""


LEGENDS = {5: "lobe", 10: "attenuation"}   # the steps whose plot has a legend


@pytest.mark.parametrize("width, height, large", [(1280, 720, False), (1920, 1080, False), (1280, 720, True)])
def test_the_plots_legends_sit_where_no_curve_goes(browser, width, height, large):
    """The legends of the attenuation plot (step 10) and of the lobes (step 5) were drawn over the
    curves (the physical 1/d^2 ran through "min(..., 1)"): no point of any curve falls in a legend's
    box, in Italian, by the clicker; at step 10 also with c1 and c2 moved in the step's controls."""
    if (width, height, large) == (1280, 720, False):     # the walk of test_every_step_keeps_the_whole_view_in_sight
        records, raised = lesson_walk(browser, width, height, "it", large)
        errors = next((r["errors"] for r in records if "errors" in r), None)
    else:                                                # the Italian walk of test_the_steps_own_controls_and_plot_...
        records, raised = card_walk(browser, width, height, large)
        errors = next((r["errors_it"] for r in records if "errors_it" in r), None)
    legends = dict(r["legend"] for r in records if "legend" in r)   # {step: LEGEND_ON_CURVES} read at that step
    for step, plot in LEGENDS.items():
        if raised and step not in legends:
            raise raised
        m = legends[step]
        assert m and m["count"] == 0, (step, m)
    if raised and errors is None:
        raise raised
    assert errors == []
    # step 10's controls moved: the step opened by its link (the walk above came to it by the clicker)
    page = browser.page
    page.set_viewport_size({"width": width, "height": height})
    browser.console_errors.clear()
    page.goto("about:blank")
    page.goto(browser.url + "index.html#step=10&lang=it")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    page.locator("#view").focus()
    if large:
        page.keyboard.press("g")
    assert page.evaluate("document.body.classList.contains('large')") == large
    after_frames(page)
    sliders = page.locator('#lesson-controls input[type=range][data-path^="lights.0.attenuation"]')
    for k, key in ((0, "Home"), (1, "Home"), (0, "End")):      # c1 to 0, c2 to 0, c1 to its most
        sliders.nth(k).press(key)
        after_frames(page)
        m = page.evaluate(LEGEND_ON_CURVES, "attenuation")
        assert m and m["count"] == 0, (k, key, m)
    assert browser.console_errors == []


CUT_SELECTS = """() => {
  const c = document.createElement('canvas').getContext('2d');
  return [...document.querySelectorAll('select')].filter((s) => s.getClientRects().length && getComputedStyle(s).visibility !== 'hidden' && !s.closest('[inert]'))
    .map((s) => {
      const st = getComputedStyle(s), o = s.options[s.selectedIndex], text = o ? o.text : '';
      c.font = `${st.fontStyle} ${st.fontWeight} ${st.fontSize} ${st.fontFamily}`;
      // the chosen label's width against the box's room for it (the arrow drawn in the right padding)
      const room = s.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight);
      return [s.id || s.dataset.path, text, c.measureText(text).width, room];
    }).filter(([, , need, room]) => need > room + 1);     // a glyph cut, not the canvas's and the layout's sub-pixels
}"""


def test_no_select_cuts_its_chosen_label(browser):
    """Italian at 1280x720, the bar's "sequenza di lucentezza", "per vertice | per fragment" and the
    drawer's "per vertice (Gouraud)" were cut in their boxes: at each step of the lesson, by the
    clicker, the drawer open with every group, each visible select holds its chosen label whole."""
    page = open_lesson(browser, 1280, 720, "it", False)
    drawer(page)
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.locator("#view").focus()
    cut = {}
    for n in range(1, len(STEPS) + 1):
        assert page.evaluate("window.lightingExplorer.step") == n
        after_frames(page)
        if page.evaluate(CUT_SELECTS):
            cut[n] = page.evaluate(CUT_SELECTS)
        if n < len(STEPS):
            clicker_next(page)
    assert cut == {}, cut
    assert browser.console_errors == []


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
  const all = [...svg.querySelectorAll('text')].map((t) => t.getBBox());   // its names (L, N, θ) whole in the figure
  return [all.every((b) => b.x >= box.x), all.every((b) => b.y >= box.y), all.every((b) => b.x + b.width <= box.x + box.width),
    all.every((b) => b.y + b.height <= box.y + box.height + 0.5)]; }"""


@pytest.mark.parametrize("lang", ["it", "en"])
def test_large_text_cuts_nothing_in_steps_1_and_7(browser, lang):
    """Defect 4: in large text the tennis readout "N cos θ" was cut and step 7's probe numbers ran
    out of the card. The rays slider shows its value, as the tilt one does."""
    page = open_lesson(browser, 1280, 720, lang, True)
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [], m["overflowing"]
    assert page.evaluate(READOUT) == [True] * 4
    assert "N cos θ" in page.locator("#lesson-figure #tennis-figure .tennis-readout").inner_text()
    rays = page.locator("#lesson-figure #tennis-n")
    assert page.locator("#tennis-n-value").inner_text() == rays.input_value() == "12"
    rays.focus()
    page.keyboard.press("ArrowRight")                    # the slider's own key moves it, not the step
    assert page.locator("#tennis-n-value").inner_text() == "13"
    assert page.evaluate("window.lightingExplorer.step") == 1
    assert "/ 13;" in page.locator("#lesson-figure #tennis-figure .tennis-readout").inner_text()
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


# ---------------------------------------------------------------------------------------------
# Issue 18, "controls beside what they change": at every size the class and the students tried,
# the step's own controls sit with its card and plot, and what a control changes stays in sight.

SIZES = [(1280, 720), (1024, 768), (1920, 1080), (1366, 768), (390, 844), (844, 390), (820, 1180)]
PLOTS = {"lobe", "attenuation", "spot"}          # the steps' panels that are a plot (data-plot)
SHOTS = (5, 10, 11)                               # the steps photographed mid-drag and with the drawer open

# Whether the element's centre is on the screen and the element itself is what a pointer there
# hits (nothing over it): {on, hit, what}. The view's own overlays (handles, labels) count as the view.
UNCOVERED = """(sel) => { const e = document.querySelector(sel); if (!e) return { on: false, hit: false, what: 'missing' };
  const r = e.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;
  const on = r.width > 0 && r.height > 0 && x >= 0 && y >= 0 && x < innerWidth && y < innerHeight;
  const at = on ? document.elementFromPoint(x, y) : null;
  const own = e.id === 'view' ? e.closest('.view-wrap') : e;
  return { on, hit: Boolean(at && own.contains(at)), what: at ? at.tagName + '#' + at.id + '.' + at.className : null }; }"""
# The share of the screen the view shows uncovered by the drawer: its box, cut to the window, less
# what the open drawer lies over.
VIEW_SHARE = """() => { const v = document.querySelector('#view').getBoundingClientRect(), d = document.querySelector('#drawer').getBoundingClientRect();
  const cut = (a, b) => [Math.max(a[0], b[0]), Math.max(a[1], b[1]), Math.min(a[2], b[2]), Math.min(a[3], b[3])];
  const area = (r) => Math.max(0, r[2] - r[0]) * Math.max(0, r[3] - r[1]);
  const view = cut([v.left, v.top, v.right, v.bottom], [0, 0, innerWidth, innerHeight]);
  return (area(view) - area(cut(view, [d.left, d.top, d.right, d.bottom]))) / (innerWidth * innerHeight); }"""


PIXELS = "async () => (await window.lightingExplorer.readPixels()).deflated"   # the view's pixels, as sent


def drag_first_control(page, plot, shot=None):
    """Drag the step's first slider (its own controls, #lesson-controls) with the mouse a third of
    its width, and measure halfway, the button still down: {view, plot, slider} (UNCOVERED),
    whether the slider's value, the view's pixels and the plot (selector or None) changed."""
    slider = page.locator("#lesson-controls input[type=range]").first
    slider.evaluate("(e) => e.scrollIntoView({ block: 'nearest' })")   # scrolled to as a student does, until it shows
    after_frames(page)                            # the step's card laid out (its caption fitted)
    box = slider.bounding_box()
    low, high, value = (float(slider.evaluate(f"(e) => e.{k}")) for k in ("min", "max", "value"))
    x0 = box["x"] + 8 + (box["width"] - 16) * (value - low) / (high - low)    # on the thumb
    y = box["y"] + box["height"] / 2
    by = box["width"] / 3 * (1 if x0 < box["x"] + box["width"] / 2 else -1)
    drawn = lambda: page.evaluate("(s) => s && document.querySelector(s).innerHTML", plot)
    before_plot, before_view = drawn(), page.evaluate(PIXELS)
    page.mouse.move(x0, y)
    page.mouse.down()
    for i in range(1, 6):
        page.mouse.move(x0 + by * i / 10, y)
    page.wait_for_timeout(150)                    # a frame drawn
    m = {"view": page.evaluate(UNCOVERED, "#view"), "slider": page.evaluate(UNCOVERED, "#lesson-controls input[type=range]"),
         "plot": plot and page.evaluate(UNCOVERED, plot), "plotChanged": drawn() != before_plot,
         "valueMoved": float(slider.evaluate("(e) => e.value")) != value,
         "viewChanged": page.evaluate(PIXELS) != before_view}
    if shot:
        page.screenshot(path=str(shot))
    for i in range(6, 11):
        page.mouse.move(x0 + by * i / 10, y)
    page.mouse.up()
    page.locator("#view").focus()                 # the lesson's keys again (the slider had them)
    return m


@pytest.mark.opens_page
@pytest.mark.parametrize("width, height", SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_a_step_control_dragged_leaves_the_view_and_its_plot_in_sight(browser, open_page, width, height):
    """Issue 18: the step's own controls were the drawer's, under undo, language, export... and the
    open drawer covered the side column (the step's plot) and, on a phone or tablet, the whole view.
    Now, at each size, for each step with controls, walked with PageDown: the step's first slider,
    dragged with the mouse, is in the side column's card (never in the drawer); halfway through the
    drag the view and the step's plot are on the screen with nothing over their centres, the view
    has changed, and the step's plot too where it draws what the slider sets (steps 10 and 11: the
    attenuation's and the spot's; step 5's lobe is cos^n, which k_s does not change). With the
    drawer open (its button) the view stays in sight, and the step's plot too beside it on a wide
    screen (on a phone or tablet in portrait the drawer is a sheet over at most the screen's lower
    half); at 1280x720 the view keeps at least 55 % of the screen. Screenshots of steps 5, 10, 11 go to output/issue18/."""
    page = open_page("", width, height)
    assert page.evaluate("window.lightingExplorer.step") == 1
    page.locator("#view").focus()
    shots = OUTPUT / "issue18"
    shots.mkdir(parents=True, exist_ok=True)
    found = {}
    for n in range(1, len(STEPS) + 1):
        assert page.evaluate("window.lightingExplorer.step") == n
        step = STEPS[n - 1]
        plot = f"#lesson-figure [data-plot={step['panel']}]" if step.get("panel") in PLOTS else None
        if step["controls"]:
            assert page.locator("#lesson-controls").count() == 1
            assert page.evaluate("!document.querySelector('#drawer').contains(document.querySelector('#lesson-controls'))"), n
            assert page.evaluate("document.querySelector('#lesson').contains(document.querySelector('#lesson-controls'))"), n
            if page.locator("#lesson-controls input[type=range]").count():
                m = drag_first_control(page, plot, shots / f"{width}x{height}-step{n}-drag.png" if n in SHOTS else None)
                found[n] = m
                assert m["valueMoved"] and m["slider"]["on"], (n, m)
                assert m["view"]["on"] and m["view"]["hit"], (n, m)
                assert m["viewChanged"], (n, m)
                if plot:
                    assert m["plot"] and m["plot"]["on"] and m["plot"]["hit"], (n, m)
                    if n != 5:
                        assert m["plotChanged"], (n, m)
        if n in SHOTS:
            page.click("#drawer-button")
            page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
            page.wait_for_timeout(150)
            page.screenshot(path=str(shots / f"{width}x{height}-step{n}-drawer.png"))
            view = page.evaluate(UNCOVERED, "#view")
            share = page.evaluate(VIEW_SHARE)
            found[f"{n} drawer"] = {"view": view, "share": share}
            assert view["on"] and view["hit"], (n, view)
            if plot and width > 820:                  # a phone's or tablet's drawer is a sheet over the card
                seen = found[f"{n} drawer"]["plot"] = page.evaluate(UNCOVERED, plot)
                assert seen["on"] and seen["hit"], (n, seen)
            if width <= 820:
                sheet = page.locator("#drawer").bounding_box()
                assert sheet["height"] <= height / 2 + 1 and sheet["y"] + sheet["height"] >= height - 1, (n, sheet)
            if (width, height) == (1280, 720):
                assert share >= 0.55, (n, share)
            page.click("#drawer-close")
            page.locator("#view").focus()
        if n < len(STEPS):
            clicker_next(page)                        # a step's parts first, then the next step
    (shots / f"{width}x{height}.json").write_text(json.dumps(found, indent=1))


# One live control per parameter: the step's card holds the drawer's own controls of the step (moved,
# not copied), so a screen reader and a pointer meet each parameter once, with one id and one label.
ONE_CONTROL = """(path) => { const found = [...document.querySelectorAll(`[data-path="${path}"][data-role=number]`)];
  const ids = [...document.querySelectorAll('[id]')].map((e) => e.id);
  return { count: found.length, inCard: found.length === 1 && Boolean(found[0].closest('#lesson-controls')),
           inDrawer: found.length === 1 && Boolean(found[0].closest('#drawer')), value: found.length === 1 ? found[0].value : null,
           duplicateIds: ids.filter((id, i) => ids.indexOf(id) !== i) }; }"""


def test_a_rebuilt_panel_leaves_one_live_control_per_parameter(browser, page):
    """After two branches met, adding a light in the drawer rebuilt its panel and left the step's card
    holding the old controls, no longer kept in step with the scene, beside the panel's new ones: two
    inputs per parameter (two labels, axe's duplicate labels), and leaving the lesson took the step's
    controls out of the drawer for good. Now, at step 1 (the light's direction), whatever rebuilds the
    panel (a light added, one removed), the card holds the one control of each of the step's
    parameters, and it is live: typed in, the scene follows; undone, it shows the scene's value.
    Out of the lesson, that one control is back in the drawer."""
    path = "lights.0.direction.1"
    assert page.evaluate(ONE_CONTROL, path) == {"count": 1, "inCard": True, "inDrawer": False,
                                                "value": page.evaluate(ONE_CONTROL, path)["value"], "duplicateIds": []}
    drawer(page).click('[data-action="add-light"]')           # the drawer's panel built anew
    assert page.evaluate("window.lightingExplorer.scene.lights.length") == 2
    found = page.evaluate(ONE_CONTROL, path)
    assert found["count"] == 1 and found["inCard"] and found["duplicateIds"] == [], found
    box = page.locator(f'#lesson-controls [data-path="{path}"][data-role=number]')
    before = page.evaluate("window.lightingExplorer.scene.lights[0].direction[1]")
    box.fill("-0.25")
    box.blur()
    assert page.evaluate("window.lightingExplorer.scene.lights[0].direction[1]") == -0.25
    page.click("#undo")                                       # the scene back: the card's box shows it
    assert page.evaluate("window.lightingExplorer.scene.lights[0].direction[1]") == before
    assert float(page.evaluate(ONE_CONTROL, path)["value"]) == before
    page.click('#controls details[data-light="1"] > summary')   # the second light's panel opened,
    page.click('[data-action="remove-light-1"]')              # and the light removed: built anew again
    found = page.evaluate(ONE_CONTROL, path)
    assert found["count"] == 1 and found["inCard"] and found["duplicateIds"] == [], found
    page.click("#lesson-exit")
    found = page.evaluate(ONE_CONTROL, path)
    assert found["count"] == 1 and found["inDrawer"] and found["duplicateIds"] == [], found
    assert page.locator("#lesson-controls").count() == 0


# Issue 18 (trial 2), "controls beside what they change": at 1280x720 in 16-px text the step's card
# ran past the screen's foot, so the step's own controls (In questo passo) of steps 1, 10 and 11 were
# below it, and in large text the exponent's box was cut at the card's side; at 1920x1080 the
# question's answer ran under the status line.
CARD_PARTS = """() => { const card = document.querySelector('#lesson').getBoundingClientRect();
  const first = document.querySelector('#lesson-controls input, #lesson-controls select');
  const cut = [...document.querySelectorAll('#lesson *')].filter((e) => { const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && (r.left < card.left - 0.5 || r.right > card.right + 0.5
        || (e.matches('input[type=number], input[type=text]') && e.scrollWidth > e.clientWidth + 1)); })
    .map((e) => e.tagName + '#' + e.id + '.' + e.className);
  const q = document.querySelector('.question'), s = document.querySelector('#status');
  const a = q && q.getBoundingClientRect(), b = s.getBoundingClientRect();
  const over = Boolean(a && a.height > 0 && b.height > 0 && s.textContent.trim() && getComputedStyle(s).visibility !== 'hidden' && a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom);
  return { first: first && (first.id ? '#' + first.id : null), cut, questionOverStatus: over }; }"""


@pytest.mark.opens_page
def test_step_1s_answers_leave_the_tennis_figure_they_speak_of_in_sight(browser, open_page):
    """Step 1's answers speak of the figure ("la figura, inclinata a 90°, lo mostra"): at 1280x720 in
    Italian, at every part PageDown reveals up to the last answer (the caption read whole before the
    first) the tennis figure lies whole on the screen with nothing over its centre, the side column not scrolled (in large text the step's own
    controls alone leave it no room: not held here)."""
    page = open_page("#step=1&lang=it")
    page.locator("#view").focus()
    wrong = []
    for part in range(5):                                # its arrival, two questions asked and answered
        after_frames(page)
        if part == 0:
            assert page.locator("#lesson-more").is_hidden()  # arrived: the caption whole
            page.keyboard.press("PageDown")
            continue
        seen = page.evaluate(UNCOVERED, "#lesson-figure #tennis-figure svg")
        if not (seen["on"] and seen["hit"] and page.evaluate(INSIDE, "#lesson-figure #tennis-figure svg")):
            wrong.append((part, seen["what"], page.evaluate("document.querySelector('#tennis-figure svg').getBoundingClientRect().bottom")))
        assert page.evaluate("document.querySelector('.side').scrollTop") == 0, part
        if part < 4:
            page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 1
    assert page.locator("#question-explain").inner_text() == STEPS[0]["questions"][1]["explain"]["it"]   # the answer shown
    assert wrong == [], "\n".join(map(str, wrong))


# Every text of the tennis figure: its size on the screen (an SVG text's font size times the SVG's
# drawn scale) and its contrast against what lies under it.
FIGURE_TEXT = """() => {
  const lum = (c) => { const v = c.match(/[\\d.]+/g).slice(0, 3).map(Number).map((x) => { x /= 255; return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4; });
    return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]; };
  const under = (e) => { for (let a = e; a; a = a.parentElement) { const b = getComputedStyle(a).backgroundColor;
    if (b && b !== "transparent" && !/rgba\\(.*, 0\\)$/.test(b)) return b; } return "rgb(0, 0, 0)"; };
  const figure = document.querySelector('#lesson-figure #tennis-figure');
  return [...figure.querySelectorAll('*')].filter((e) => [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim())).map((e) => {
    const cs = getComputedStyle(e), svg = e.closest('svg'), scale = svg ? svg.getScreenCTM().a : 1;
    const ink = svg ? cs.fill : cs.color, a = lum(ink), b = lum(under(e));
    return { text: e.textContent.trim(), px: parseFloat(cs.fontSize) * scale, contrast: (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05) };
  }); }"""


def test_step_1s_figure_text_is_readable_from_the_back_of_the_room(open_page):
    """Lecturer's trial 4 (step 1): once the card fit drew the tennis figure smaller, its readout
    (θ, "riceve", N cos θ) was about 9 px grey and its L, N labels about 7 px. At 1280x720 in
    Italian, at every part PageDown reveals, every text of the figure is at least 16 px on the
    screen however the figure is scaled, at a contrast of at least 7:1."""
    page = open_page("#step=1&lang=it")
    page.locator("#view").focus()
    wrong = []
    for part in range(5):                                # its arrival, two questions asked and answered
        after_frames(page)
        texts = page.evaluate(FIGURE_TEXT)
        assert any("θ =" in t["text"] for t in texts) and any(t["text"] == "N" for t in texts), texts
        wrong += [(part, t) for t in texts if t["px"] < 16 or t["contrast"] < 7]
        if part < 4:
            page.keyboard.press("PageDown")
    assert page.evaluate("window.lightingExplorer.step") == 1
    assert wrong == [], "\n".join(map(str, wrong))


CARD_WALKS = {(1280, 720, True), (1920, 1080, False), (1920, 1080, True)}   # test_every_step_keeps_the_whole_view_in_sight's too


def card_walk(browser, width, height, large):
    """The page opened at width x height, walked by PageDown through every step, at each of its
    parts, in Italian then in English (the `l` key, Home), in normal or large text (the `g` key), as
    test_the_steps_own_controls_and_plot_are_in_sight_without_scrolling walks it; at each part, 2
    frames after it shows: the side column's scroll, CARD_PARTS, the first of the step's own
    controls and the step's plot (UNCOVERED). In Italian, at each step's arrival, 2 frames later
    (4 in all), the layout test_every_step_keeps_the_whole_view_in_sight reads (and, at steps 5 and
    10, test_the_plots_legends_sit_where_no_curve_goes's legends before it), and the console's
    errors after the last step's. Records: [{lang, n, step, parts: [{...}], after}, {errors_it}, ...
    {errors}], the last the console's errors over the whole walk (open_page's check)."""
    def walk(out):
        page = browser.page
        page.set_viewport_size({"width": width, "height": height})
        browser.console_errors.clear()
        page.goto("about:blank")                  # a new document, as open_page opens it
        page.goto(browser.url + "index.html")
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
        page.locator("#view").focus()
        for lang in ("it", "en"):
            if page.evaluate("window.lightingExplorer.ui.lang") != lang:
                page.keyboard.press("l")
            if page.evaluate("document.body.classList.contains('large')") != large:
                page.keyboard.press("g")
                page.wait_for_timeout(100)        # as open_lesson waits after it
            page.keyboard.press("Home")
            for n in range(1, len(STEPS) + 1):
                step = STEPS[n - 1]
                plot = f"#lesson-figure [data-plot={step['panel']}]" if step.get("panel") in PLOTS else None
                at = {"lang": lang, "n": n, "step": hook(page, "step"), "parts": []}
                out.append(at)
                for part in range(20):                       # its arrival, then each of its parts
                    after_frames(page)
                    seen = {"scrollTop": page.evaluate("document.querySelector('.side').scrollTop"),
                            "card": page.evaluate(CARD_PARTS)}
                    if step["controls"]:
                        seen["control"] = page.evaluate(UNCOVERED, "#lesson-controls :is(input, select)")
                    if plot:
                        seen["plot"] = page.evaluate(UNCOVERED, plot)
                    at["parts"].append(seen)
                    if part == 0 and lang == "it" and n in LEGENDS:   # test_the_plots_legends_sit_where_no_curve_goes's
                        at["legend"] = (hook(page, "step"), page.evaluate(LEGEND_ON_CURVES, LEGENDS[n]))
                    if part == 0 and lang == "it":
                        after_frames(page)
                        at["layout"] = layout_at_arrival(page)
                        if n == len(STEPS):
                            out.append({"errors_it": list(browser.console_errors)})
                    page.keyboard.press("PageDown")
                    if page.locator("#summary").is_visible():   # past the last step's last part: the summary
                        page.keyboard.press("Escape")
                        break
                    if hook(page, "step") != n:
                        break
                at["after"] = hook(page, "step")
        out.append({"errors": list(browser.console_errors)})
    return shared_walk(("card", width, height, large), walk)


@pytest.mark.parametrize("width, height, large", [(1280, 720, False), (1280, 720, True),
                                                  (1920, 1080, False), (1920, 1080, True)],
                         ids=["1280x720", "1280x720-large", "1920x1080", "1920x1080-large"])
def test_the_steps_own_controls_and_plot_are_in_sight_without_scrolling(browser, width, height, large):
    """Every step, at each of its parts (PageDown), in both languages (the `l` key) and in normal and
    large text (the `g` key): the first of the step's own controls and the step's plot are on the
    screen with nothing over their centres, the side column not scrolled; nothing of the card runs
    out of it sideways (a number box shows its whole value); the question is not under the status line.
    (One walk per size, card_walk's, which test_every_step_keeps_the_whole_view_in_sight reads too.)"""
    records, raised = card_walk(browser, width, height, large)
    wrong = []
    for at in (r for r in records if "parts" in r):
        lang, n = at["lang"], at["n"]
        assert at["step"] == n
        for part, seen in enumerate(at["parts"]):
            where = (lang, "large" if large else "normal", n, part)
            assert seen["scrollTop"] == 0, where
            m = seen["card"]
            if "control" in seen and not (seen["control"]["on"] and seen["control"]["hit"]):
                wrong.append((where, "control", seen["control"]["what"]))
            if "plot" in seen and not (seen["plot"]["on"] and seen["plot"]["hit"]):
                wrong.append((where, "plot", seen["plot"]["what"]))
            if m["cut"]:
                wrong.append((where, "cut", m["cut"]))
            if m["questionOverStatus"]:
                wrong.append((where, "question over the status line"))
        assert at["after"] == min(n + 1, len(STEPS)), where
    if raised:
        raise raised
    assert [(r["lang"], r["n"]) for r in records if "parts" in r] == [(g, n) for g in ("it", "en") for n in range(1, len(STEPS) + 1)]
    assert wrong == [], "\n".join(map(str, wrong))
    assert records[-1]["errors"] == []                   # open_page's check: no console error, no uncaught exception


# Issue 18 (a later trial): steps 5 and 11's D lay below the screen's foot at 1280x720, missed by the
# test above (it holds each step's first control only) and by this one's first cases (other controls):
# once the caption was at one line, the parts and the plot made room for the first control alone.
@pytest.mark.opens_page
@pytest.mark.parametrize("n, path, width, height", [(4, "lights.0.direction.2", 1280, 720), (11, "lights.0.exponent", 1280, 720),
                                                    (5, "lights.0.direction.2", 1280, 720),
                                                    (11, "lights.0.direction.2", 1280, 720)])
def test_a_steps_controls_the_lecturer_answers_with_are_in_sight_at_each_part(browser, open_page, n, path, width, height):
    """The lecturer's trial at 1280x720: step 4's light direction D ("and with the light behind?") and
    step 11's spot exponent lay under the projector's edge once the step's parts were shown (the card
    kept only its first control in sight); the caption now makes room for every control of the step,
    and the parts and the plot too (steps 5 and 11's D)."""
    page = open_page(f"#step={n}&lang=it", width, height)
    page.locator("#view").focus()
    for part in range(20):
        after_frames(page)
        assert page.evaluate("document.querySelector('.side').scrollTop") == 0, part
        seen = page.evaluate(UNCOVERED, f'#lesson-controls input[data-path="{path}"]')
        assert seen["on"] and seen["hit"], (part, seen["what"])
        page.keyboard.press("PageDown")
        if page.evaluate("window.lightingExplorer.step") != n:
            break


# The step's card on a phone: previous and next stay in reach over the sheet as it scrolls, and
# nothing scrolled under them shows through or above them.
NAV_COVERS = """() => {
  const sheet = document.querySelector('#lesson'), nav = sheet.querySelector('.lesson-nav');
  const s = sheet.getBoundingClientRect(), n = nav.getBoundingClientRect(), top = s.top + sheet.clientTop;
  const points = [0.05, 0.3, 0.5, 0.7, 0.95].flatMap((fx) => [top + 1, (top + n.bottom) / 2, n.bottom - 1].map((y) => [s.left + fx * s.width, y]));
  return { scrolled: sheet.scrollTop, navTop: n.top - top, missed: points.filter(([x, y]) => !nav.contains(document.elementFromPoint(x, y))) };
}"""


@pytest.mark.opens_page
def test_on_a_phone_the_cards_nav_covers_what_scrolls_under_it(open_page):
    """A student's trial on a phone (390x844): once the step's card (the sheet under the view) was
    scrolled, its x and z sliders showed above "previous" and between the nav's rows and the
    card's controls. The nav sticks to the sheet's inner top and every point from there to its
    foot is the nav's."""
    page = open_page("#step=1&lang=en", 390, 844)
    sheet = page.locator("#lesson").bounding_box()
    page.mouse.move(sheet["x"] + sheet["width"] / 2, sheet["y"] + sheet["height"] * 0.7)
    page.mouse.wheel(0, 120)                           # the sheet scrolled a little, its sliders under the nav
    page.wait_for_function("document.querySelector('#lesson').scrollTop > 0")
    page.wait_for_timeout(100)
    seen = page.evaluate(NAV_COVERS)
    assert seen["navTop"] <= 0.5 and seen["missed"] == [], seen
