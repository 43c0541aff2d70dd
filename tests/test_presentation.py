"""The presentation layout (issue 8): at a projector's sizes the view takes at least 70 % of the
screen with the equation beside it, the bar is one row, nothing is wider than its box, in normal
and large text, Italian and English; the controls are in a drawer (button, key, focus, Esc);
phones and tablets still work. The shares measured go to output/layout-shares.json."""
import json
import re
from pathlib import Path

import numpy as np
import pytest

from helpers import clicker_next, hook, open_at, open_en, state
from reference.paths import ROOT
from reference.tools.images import read_png

MEASURE = (Path(__file__).parent / "js" / "measure-layout.js").read_text(encoding="utf-8")
OUTPUT = ROOT / "output"
SHARES = {}


def open_page(browser, width, height, hash_=""):
    page = browser.page
    page.set_viewport_size({"width": width, "height": height})
    page.goto("about:blank")
    page.goto(browser.url + "index.html" + hash_)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    page.wait_for_timeout(150)
    return page


def settled(page):
    """Wait until the drawer's slide (and any other animation) has ended."""
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def probe_centre(page):
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.45)
    page.wait_for_timeout(100)
    assert page.locator(".vector-label").count() >= 3


@pytest.mark.parametrize("lang", ["it", "en"])
@pytest.mark.parametrize("large", [False, True])
@pytest.mark.parametrize("width, height", [(1280, 720), (1920, 1080)])
def test_the_view_fills_a_projector_and_nothing_wraps_or_is_cut(browser, width, height, large, lang):
    browser.console_errors.clear()
    page = open_page(browser, width, height, f"#lang={lang}&large={int(large)}")
    assert page.evaluate("document.body.classList.contains('large')") == large
    m = page.evaluate(MEASURE)
    SHARES[f"{width}x{height} {'large' if large else 'normal'} {lang}"] = round(m["share"], 4)
    assert m["overflowing"] == [] and m["rows"] == 1, m
    assert m["inside"] and m["equationInSight"] and m["docScroll"] == [width, height], m
    assert m["share"] >= 0.70, m
    probe_centre(page)                    # the probe's long lines wrap in their column too
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [] and m["share"] >= 0.70, m
    page.click("#drawer-button")          # and the controls, all of them open, in the drawer
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    settled(page)
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [] and m["rows"] == 1, m
    page.keyboard.press("Escape")
    page.select_option("#view-mode", "split")
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [] and m["rows"] == 1 and m["share"] >= 0.70, m
    assert browser.console_errors == []
    OUTPUT.mkdir(exist_ok=True)
    (OUTPUT / "layout-shares.json").write_text(json.dumps(SHARES, indent=1, sort_keys=True))
    shots = OUTPUT / "screenshots"
    shots.mkdir(exist_ok=True)
    page.screenshot(path=str(shots / f"presentation-{width}x{height}-{lang}{'-large' if large else ''}.png"))


@pytest.mark.parametrize("width, height", [(1024, 768), (390, 844)])
def test_tablets_and_phones_still_work(browser, width, height):
    browser.console_errors.clear()
    page = open_page(browser, width, height, "#lang=en&large=1")
    m = page.evaluate(MEASURE)
    assert m["overflowing"] == [] and m["docScroll"][0] == width and m["inside"], m
    page.click("#drawer-button")
    settled(page)
    box = page.locator("#drawer").bounding_box()
    assert box["x"] >= 0 and box["x"] + box["width"] <= width and box["width"] >= min(width, 300)
    page.select_option('select[data-path="mesh.shape"]', "torus")
    assert page.evaluate("window.lightingExplorer.scene.mesh.shape") == "torus"
    page.keyboard.press("Escape")
    assert not page.locator("#drawer").is_visible()
    assert browser.console_errors == []


def test_the_drawer_opens_by_button_and_key_takes_the_focus_and_closes_on_escape(browser, page):
    drawer = page.locator("#drawer")
    assert not drawer.is_visible() and page.evaluate("document.querySelector('#drawer').inert")
    page.click("#drawer-button")
    assert drawer.is_visible() and page.get_attribute("#drawer-button", "aria-expanded") == "true"
    assert page.evaluate("document.querySelector('#drawer').contains(document.activeElement)")
    page.keyboard.press("Tab")
    assert page.evaluate("document.querySelector('#drawer').contains(document.activeElement)")
    page.keyboard.press("Escape")
    assert not drawer.is_visible()
    assert page.evaluate("document.activeElement.id") == "drawer-button"
    page.locator("#view").focus()
    page.keyboard.press("c")
    assert drawer.is_visible()
    page.keyboard.press("c")
    assert not drawer.is_visible()


HELP_ROWS = """() => { const box = document.querySelector('#help .help-box'), close = document.querySelector('#help-close').getBoundingClientRect();
  const items = [...document.querySelectorAll('#shortcut-list dt, #shortcut-list dd')];
  const narrowest = Math.min(...items.filter((e) => e.matches('dd')).map((e) => e.getBoundingClientRect().width));
  box.scrollTop = box.scrollHeight;
  const c = document.querySelector('#help-close').getBoundingClientRect();
  const under = items.filter((e) => { const r = e.getBoundingClientRect();
    return r.bottom > c.top + 1 && r.top < c.bottom - 1 && r.right > c.left && r.left < c.right; }).map((e) => e.textContent);
  const last = items[items.length - 1].getBoundingClientRect();
  return { narrowest, under, lastInSight: last.bottom <= innerHeight && last.top >= 0, fontPx: parseFloat(getComputedStyle(items[1]).fontSize) }; }"""


@pytest.mark.parametrize("width, height", [(1280, 720), (1920, 1080)])
def test_the_help_reads_whole_on_a_projector(browser, page, width, height):
    """Lecturer's trial 3 (1280x720): the help's meanings were squeezed into columns a word wide,
    one long key label widening its column, "chiudi" lay over the list and its last rows were cut.
    Each meaning is at least 12 em wide, the list scrolls to its last row, and the close button
    covers none of it."""
    page.set_viewport_size({"width": width, "height": height})
    page.locator("#view").focus()
    page.keyboard.press("?")
    assert page.locator("#help").is_visible()
    m = page.evaluate(HELP_ROWS)
    page.keyboard.press("Escape")
    assert m["narrowest"] >= 12 * m["fontPx"], m
    assert m["under"] == [] and m["lastInSight"], m


def test_large_text_scales_what_a_room_reads(browser, page):
    sizes = """() => {
      const px = (sel) => parseFloat(getComputedStyle(document.querySelector(sel)).fontSize);
      const box = document.querySelector('#plots-figures svg.plot');
      const scale = box.getBoundingClientRect().width / box.viewBox.baseVal.width;   // an svg's px are its viewBox's
      return { body: px('body'), h2: px('.side h2'), h1: px('h1'), summary: px('#controls summary'),
               tick: px('#plots-figures .tick-label') * scale, title: px('#plots-figures .plot-title'),
               legend: px('#plots-figures .legend') * scale, math: px('#equation math'), label: px('.vector-label') };
    }"""
    clicker_next(page)                                  # step 2: the lesson's first equation
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.45)
    normal = page.evaluate(sizes)
    page.click("#large-text")
    page.wait_for_timeout(100)
    large = page.evaluate(sizes)
    for key in normal:
        assert large[key] > normal[key] * 1.2, (key, normal[key], large[key])
    for s in (normal, large):
        assert min(s["h1"], s["h2"], s["summary"]) >= s["body"] * 0.999, s   # headings never smaller than body text
        assert s["tick"] >= 10 and s["title"] >= 11, s                         # plot text not ~9 px


def black(page):
    """Whether the black layer covers the page: the element at the view's centre and at a corner."""
    return page.evaluate("""() => {
      const at = (x, y) => { const e = document.elementFromPoint(x, y); return e && e.id === 'blackout'
        && getComputedStyle(e).backgroundColor === 'rgb(0, 0, 0)'; };
      return at(innerWidth / 2, innerHeight / 2) && at(2, 2) && at(innerWidth - 2, innerHeight - 2);
    }""")


@pytest.mark.parametrize("key", ["b", "."])
def test_b_and_dot_black_the_screen_and_the_same_key_brings_it_back(page, key):
    scene = state(page)
    assert not black(page)
    page.keyboard.press(key)
    assert black(page)
    assert state(page) == scene                       # no Phong <-> Blinn-Phong, nothing changed
    page.keyboard.press(key)
    assert not black(page)
    assert state(page) == scene


def test_while_black_a_key_only_brings_the_page_back(page):
    scene = state(page)
    page.keyboard.press("b")
    page.keyboard.press("s")                          # a shortcut: un-blanks, does not switch specular off
    assert not black(page)
    assert state(page) == scene
    page.keyboard.press("s")                          # now it is a shortcut again
    assert state(page)["terms"]["specular"] is False


def test_a_click_brings_the_page_back_without_probing(page):
    page.keyboard.press("b")
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)   # over the object
    page.wait_for_timeout(100)
    assert not black(page)
    assert hook(page, "probe") is None


@pytest.mark.opens_page
def test_black_screen_keeps_the_lesson_step(page):
    open_at(page, "step=2&lang=en")
    caption = page.locator("#lesson-caption").inner_text()
    page.keyboard.press("b")
    assert black(page)
    page.keyboard.press("PageDown")                   # the clicker's "next" un-blanks only
    assert not black(page)
    assert hook(page, "step") == 2
    assert page.locator("#lesson-caption").inner_text() == caption
    clicker_next(page)                                # step 2's parts, then step 3
    assert hook(page, "step") == 3


def test_a_term_off_is_said_in_the_status_line_and_dimmed_in_the_equation(page):
    page.click("#lesson-exit")                          # the whole equation, as the free explorer shows it
    status = page.locator("#status")
    specular = page.locator('#equation [data-term="specular"]')
    assert "spenti" not in status.inner_text()
    assert "term-off" not in (specular.get_attribute("class") or "")
    page.keyboard.press("s")
    assert re.search(r"spenti: riflessione speculare$", status.inner_text()), status.inner_text()
    assert specular.get_attribute("class") == "term-off"
    assert page.locator('#equation [data-term="diffuse"]').get_attribute("class") is None
    assert float(page.evaluate("getComputedStyle(document.querySelector('#equation .term-off')).opacity")) < 1
    page.keyboard.press("a")
    assert status.inner_text().endswith("spenti: ambiente, riflessione speculare")
    assert page.locator('#equation [data-term="ambient"].term-off').count() == 2   # I_ga k_a and I_a k_a
    page.keyboard.press("l")
    assert status.inner_text().endswith("off: ambient, specular reflection")
    page.keyboard.press("a")
    page.keyboard.press("s")
    assert "off:" not in status.inner_text()
    assert page.locator("#equation .term-off").count() == 0


@pytest.mark.parametrize("step, says", [(6, ["Phong | Blinn-Phong"]), (12, ["per vertice (Gouraud) | per fragment"])])
@pytest.mark.opens_page
def test_the_status_line_names_both_halves_of_a_comparison(page, step, says):
    """In step 6 the status line said "Phong" over a Phong | Blinn-Phong split, in step 12 one
    shading over two: it names both halves, as their labels do, and one model again outside it."""
    open_at(page, f"step={step}")
    status = page.locator("#status").inner_text()
    for words in says:
        assert words in status, status
    page.select_option("#view-mode", "single")
    status = page.locator("#status").inner_text()
    assert " | " not in status, status


def status(page):
    return page.locator("#status").inner_text()


@pytest.mark.opens_page
def test_status_line_follows_the_state(browser, page):
    """Defect 3: it said 'sphere, fragment, blinn-phong' while a teapot was drawn per vertex."""
    page = open_en(browser)
    assert status(page).startswith("sphere, shading per fragment")
    page.select_option('select[data-path="mesh.shape"]', "teapot")
    page.select_option('select[data-path="shading"]', "vertex")
    page.select_option('select[data-path="specular_model"]', "phong")
    page.select_option('select[data-path="lights.0.type"]', "spot")
    page.wait_for_function("document.querySelector('#status').textContent.startsWith('teapot')")
    assert status(page) == "teapot, shading per vertex (Gouraud), Phong; lights: spot"
    page.select_option("#language", "it")
    page.wait_for_function("document.querySelector('#status').textContent.startsWith('teiera')")
    assert status(page) == "teiera, ombreggiatura per vertice (Gouraud), Phong; luci: spot (faretto)"


# -- Reading it from the back of the room (issue 18): what a room reads, its size in CSS px and its
# contrast; each object's share of its panel; the bar at 1024x768; the large-text button; the slide.
ROOM = """() => {
  const lum = (c) => { const v = c.map((x) => x / 255).map((x) => (x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4));
    return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]; };
  const rgba = (s) => { const m = s.match(/[\\d.]+/g).map(Number); return [m[0], m[1], m[2], m.length > 3 ? m[3] : 1]; };
  const over = (top, under) => top.slice(0, 3).map((x, i) => x * top[3] + under[i] * (1 - top[3]));
  // the colour behind e: the first backing up its ancestors, composited over white and over black
  // (a picture under a translucent backing can be anything): the worse contrast of the two
  const contrast = (e, colour) => {
    const fg = rgba(colour);
    let worst = Infinity;
    for (const under of [[255, 255, 255], [0, 0, 0]]) {
      const layers = [];
      for (let a = e; a && a.nodeType === 1 && !a.matches('.view-wrap'); a = a.parentElement) {   // under the view's words: the picture
        const b = rgba(getComputedStyle(a).backgroundColor);
        if (b[3] > 0) { layers.push(b); if (b[3] >= 1) break; }
      }
      const bg = layers.reverse().reduce((u, l) => over(l, u), under);
      const [l1, l2] = [lum(over(fg, bg)), lum(bg)].sort((x, y) => y - x);
      worst = Math.min(worst, (l1 + 0.05) / (l2 + 0.05));
    }
    return worst;
  };
  const out = {};
  const html = (name, sel) => { const e = document.querySelector(sel); if (!e || !e.getClientRects().length) return;
    const s = getComputedStyle(e); out[name] = [parseFloat(s.fontSize), contrast(e, s.color)]; };
  // an svg's text: its px are the viewBox's, scaled to the figure's width; its backing the svg's
  const svgText = (name, sel) => { const e = [...document.querySelectorAll(sel)].find((t) => t.closest('svg').getBoundingClientRect().width > 0);
    if (!e) return;
    const svg = e.closest('svg'), k = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
    out[name] = [parseFloat(getComputedStyle(e).fontSize) * k, contrast(svg, getComputedStyle(e).fill)]; };
  html('panelLabel', '.panel-label'); html('status', '#status'); html('title', '#lesson-title');
  html('caption', '#lesson-caption'); html('equation', '#equation math'); html('plotTitle', '.plot-title');
  svgText('tick', '.tick-label'); svgText('legend', '.legend'); svgText('tennis', '#tennis-figure svg text');
  html('tennisReadout', '#tennis-figure .tennis-readout'); html('probeNumbers', '#probe-values math');   // "Il pixel": step 7's P, N, V, k, I
  html('controlLabel', '#lesson-controls .ctl label');   // a step's own control the lecturer moves, named (a trial: 14.4 px)
  // the lecture's table of materials (step 8): its smallest text (a subscript too) and its worst contrast
  const table = document.querySelector('#material-slide');
  if (table && table.getClientRects().length) {
    const cells = [...table.querySelectorAll('caption, th, td, sub, p')];
    out.materialTable = [Math.min(...cells.map((e) => parseFloat(getComputedStyle(e).fontSize))),
      Math.min(...cells.map((e) => contrast(e, getComputedStyle(e).color)))];
  }
  return out;
}"""


def room_reads(page):
    """{name: [font size in CSS px, worst contrast]} of what a room reads at the page's step."""
    return page.evaluate(ROOM)


@pytest.fixture(scope="module")
def room_sizes(browser):
    """What a room reads at 1280x720 and 1920x1080, normal and large text, at step 1 (the tennis
    readout, the caption), step 5 (the four spheres' labels, the lobe's plot, the equation), step 7
    (the probed pixel's numbers, "Il pixel") and step 8 (the lecture's table of materials), step 10 (the attenuation plot's ticks),
    Italian: one page per size, large text by its key, the steps by the clicker."""
    sizes = {}
    for width, height in [(1280, 720), (1920, 1080)]:
        page = open_page(browser, width, height, "#step=1&lang=it")
        for large in (False, True):
            if large:
                page.locator("#view").focus()
                page.keyboard.press("g")
            reads = room_reads(page)
            for step in (5, 7, 8, 10):                     # the clicker's way there, each step's parts first
                while hook(page, "step") != step:
                    clicker_next(page)
                page.wait_for_timeout(100)
                reads.update({k: v for k, v in room_reads(page).items() if k not in reads})
            sizes[(width, large)] = reads
            for _ in range(40):                             # back to step 1, its parts hidden again
                if hook(page, "step") == 1:
                    break
                page.keyboard.press("PageUp")
    print("room sizes", sizes)
    return sizes


READ = ["panelLabel", "status", "title", "caption", "equation", "plotTitle", "tick", "legend", "tennis", "tennisReadout", "materialTable",
        "probeNumbers", "controlLabel"]


def test_a_room_reads_16_px_at_1280x720_and_large_text_is_1_3_times_that(room_sizes):
    normal, large = room_sizes[(1280, False)], room_sizes[(1280, True)]
    for name in READ:
        assert normal[name][0] >= 16, (name, normal[name])
        assert large[name][0] >= 1.3 * normal[name][0], (name, normal[name], large[name])


def test_text_grows_1_4_times_from_1280x720_to_1920x1080(room_sizes):
    for large in (False, True):
        small, big = room_sizes[(1280, large)], room_sizes[(1920, large)]
        for name in READ:
            assert big[name][0] >= 1.4 * small[name][0], (name, large, small[name], big[name])


def test_what_a_room_reads_has_a_contrast_of_7_to_1(room_sizes):
    for key, reads in room_sizes.items():
        for name in READ:
            assert reads[name][1] >= 7, (key, name, reads[name])


STEP_8 = """() => {
  const r = (e) => e.getBoundingClientRect();
  const box = document.querySelector('#material-slide'), view = r(document.querySelector('#view'));
  const row = box.querySelector('tr[aria-current=true]'), t = r(box);
  const shown = row && ((b) => b.top >= t.top - 1 && b.bottom <= t.bottom + 1 && b.left >= t.left - 1 && b.right <= t.right + 1)(r(row));
  // the column heads on top of the rows scrolled under them: every point of the band from the box's
  // inner top to the heads' foot is the heads' (a later trial: rows showed above and through them, and
  // in large text the heads scrolled away with the rows)
  const head = box.querySelector('thead'), inner = t.top + box.clientTop, hb = { bottom: Math.max(...[...head.querySelectorAll('th')].map((c) => r(c).bottom)) };
  const heads = box.scrollTop > 0 ? [0.1, 0.3, 0.5, 0.7, 0.9].flatMap((fx) => [inner + 1, (inner + hb.bottom) / 2, hb.bottom - 2].map((y) =>
    head.contains(document.elementFromPoint(t.left + fx * box.clientWidth, y)))) : [];
  return { table: [t.left, t.top, t.right, t.bottom], view: [view.left, view.top, view.right, view.bottom], heads, scrolled: box.scrollTop,
    row: row && row.dataset.material, rowInSight: shown, across: box.scrollWidth <= box.clientWidth,
    onTop: row && box.contains(document.elementFromPoint((r(row).left + r(row).right) / 2, (r(row).top + r(row).bottom) / 2)) };
}"""


@pytest.mark.parametrize("width, height, large", [(1280, 720, False), (1920, 1080, False), (1024, 768, False), (1280, 720, True)])
def test_step_8s_table_sits_beside_the_object_which_fills_60_percent_of_its_panel(browser, width, height, large):
    """Step 8 showed the lecture's table of materials at 11 px over the view's left: at a size a room
    reads it does not fit there. The view splits: the table a column beside the object, never over
    it, on screen whole across (its rows scroll; at 1024x768 its column of n was cut off), the row
    of the material in use marked and in sight (after a pick from the step's menu too), the object
    filling at least 60 % of its panel. Reached from step 7 by the card's "next" (the table is
    measured once it shows, not only when the page opens at it)."""
    browser.console_errors.clear()
    page = open_page(browser, width, height, "#step=7&lang=it")
    if large:                                # the lecturer's large text (its key): the table stacked
        page.locator("#view").focus()
        page.keyboard.press("g")
    for _ in range(8):                       # its parts first, then the next step
        if hook(page, "step") == 8:
            break
        page.locator("#lesson-next").click()
        page.wait_for_timeout(150)
    assert hook(page, "step") == 8
    page.wait_for_timeout(200)
    for preset in (None, "Chrome", "Emerald"):
        if preset:
            page.locator('#lesson-controls select[data-path="material.preset"]').select_option(preset)
            page.wait_for_timeout(200)
        m = page.evaluate(STEP_8)
        (tl, tt, tr, tb), (vl, vt, vr, vb) = m["table"], m["view"]
        assert tr <= vl or vr <= tl, m                                 # beside the view, not over it
        assert tl >= 0 and tr <= width and tt >= 0 and tb <= height and m["across"], m
        assert m["row"] == state(page)["material"]["preset"] and m["rowInSight"] and m["onTop"], (preset, m)
        assert all(m["heads"]), (preset, m)
        shares = object_shares(page)
        assert shares and all(s >= 0.6 for _, s in shares), (preset, shares)
    assert browser.console_errors == []


def object_shares(page):
    """Each panel's object (its pixels of alpha > 0) as a share of the panel's height, [(label, share)]."""
    from reference.tools.browser import canvas_pixels
    px = canvas_pixels(page)
    shares = []
    for p in hook(page, "panels"):
        x, y, w, h = p["rect"]
        rows = (px[max(y, 0):y + h, max(x, 0):x + w, 3] > 0).any(axis=1).nonzero()[0]
        shares.append((p["label"], (rows[-1] - rows[0] + 1) / h if len(rows) else 0))
    return shares


@pytest.mark.parametrize("width, height", [(1280, 720), (1024, 768)])
def test_the_bar_is_one_row_and_each_object_fills_60_percent_of_its_panel(browser, width, height):
    """Step 5's four spheres were 150 px in a 980-px view; at 1024x768 the bar took two rows. In
    normal and large text (its button, which shows its state), steps 1, 5 and 10 by the clicker,
    and step 5's sphere in every view the bar's menu offers."""
    browser.console_errors.clear()
    page = open_page(browser, width, height, "#step=1&lang=it")
    button = page.locator("#large-text")
    looks = lambda: page.evaluate("() => { const s = getComputedStyle(document.querySelector('#large-text')); return [s.backgroundColor, s.color]; }")
    off = looks()
    for large in (False, True):
        if large:
            button.click()
            assert button.get_attribute("aria-pressed") == "true" and looks() != off   # it looks pressed
            page.locator("#view").focus()
        else:
            assert button.get_attribute("aria-pressed") == "false"
        while hook(page, "step") != 1:
            page.keyboard.press("PageUp")
        for step in (1, 5, 10):
            while hook(page, "step") != step:
                clicker_next(page)
            page.wait_for_timeout(100)
            m = page.evaluate(MEASURE)
            assert m["rows"] == 1 and m["overflowing"] == [], (step, large, m)
    while hook(page, "step") != 5:
        page.keyboard.press("PageUp")
    for view in ("shininess", "single"):              # split and terms: not yet (each half the whole view, smaller)
        page.select_option("#view-mode", view)
        page.wait_for_timeout(100)
        m = page.evaluate(MEASURE)
        assert m["rows"] == 1 and m["overflowing"] == [], (view, m)
        shares = object_shares(page)
        print(width, height, view, [(l, round(s, 3)) for l, s in shares])
        assert shares and all(s >= 0.6 for _, s in shares), (view, shares)
    button.click()
    assert button.get_attribute("aria-pressed") == "false" and looks() == off
    assert browser.console_errors == []


def test_the_equation_breaks_only_between_terms(page):
    """It wrapped in mid-expression, a lone "(" at a line's end: each piece a line may break
    after ends a term (or "I ="), never an open bracket; in the lesson's equation of step 10 too."""
    pieces = "[...document.querySelectorAll('#equation .math-line > math')].map((m) => m.textContent.replace(/\\\\s+/g, ''))"
    while hook(page, "step") != 10:
        clicker_next(page)
    lesson = page.evaluate(pieces)
    page.click("#lesson-exit")                          # the whole equation, as the free explorer shows it
    whole = page.evaluate(pieces)
    for shown in (lesson, whole):
        assert len(shown) >= 3 and not any(p.endswith("(") for p in shown), shown
        assert all(p.startswith("+") for p in shown[2:]), shown   # after "I =" and its first term


@pytest.mark.opens_page
def test_save_image_makes_a_16_9_slide_the_object_filling_it_with_the_title_and_caption(page, tmp_path):
    """A saved slide image was 980x755 and two-thirds black: "as a slide" makes 1920x1080, the
    object filling at least 60 % of its height, the step's title and caption in large type beside it."""
    open_at(page, "step=1&lang=it")
    page.click("#drawer-button")
    page.check("#save-slide")
    with page.expect_download() as d:
        page.click("#save-image")
    path = tmp_path / "slide.png"
    d.value.save_as(path)
    image = read_png(path)
    assert image.shape[:2] == (1080, 1920) and (image[..., 3] == 255).all()
    background = image[1, 1, :3]
    object_rows = (np.abs(image[:, :1200, :3].astype(int) - background).max(axis=2) > 8).any(axis=1).nonzero()[0]
    assert object_rows[-1] - object_rows[0] + 1 >= 0.6 * 1080, (object_rows[0], object_rows[-1])
    text = (image[:, 1300:, :3].min(axis=2) > 200)         # the title's and caption's light letters, on the right
    rows = text.any(axis=1).nonzero()[0]
    assert text.sum() > 5000 and rows[-1] - rows[0] > 300, (text.sum(), rows[:1], rows[-1:])
