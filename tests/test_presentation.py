"""The presentation layout (issue 8): at a projector's sizes the view takes at least 70 % of the
screen with the equation beside it, the bar is one row, nothing is wider than its box, in normal
and large text, Italian and English; the controls are in a drawer (button, key, focus, Esc);
phones and tablets still work. The shares measured go to output/layout-shares.json."""
import json
from pathlib import Path

import pytest

from reference.paths import ROOT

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


def test_large_text_scales_what_a_room_reads(browser, page):
    sizes = """() => {
      const px = (sel) => parseFloat(getComputedStyle(document.querySelector(sel)).fontSize);
      const box = document.querySelector('#plots-figures svg.plot');
      const scale = box.getBoundingClientRect().width / box.viewBox.baseVal.width;   // an svg's px are its viewBox's
      return { body: px('body'), h2: px('.side h2'), h1: px('h1'), summary: px('#controls summary'),
               tick: px('#plots-figures .tick-label') * scale, title: px('#plots-figures .plot-title'),
               legend: px('#plots-figures .legend') * scale, math: px('#equation math'), label: px('.vector-label') };
    }"""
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
