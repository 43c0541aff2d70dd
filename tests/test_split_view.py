"""The split view, through the page's own controls: two halves of the same scene, side by side or
wiped, each whole (the torus not cropped), each labelled in the page's words; vertex against
fragment shading side by side, held to the reference."""

import numpy as np
import pytest

from conftest import drawer
import helpers
from helpers import pixels, set_through_controls, state
from reference.paths import SCENES
from reference.render import COVERED
from reference.scene import load_scene
from reference.tools.compare import compare, describe, golden_paths
from reference.tools.images import read_png



def click_pixel(page, x, y):
    return helpers.click_pixel(page, x, y, settle_ms=100)


def covered_columns(px):
    cols = np.flatnonzero((px[:, :, 3] > 0).any(axis=0))
    return cols.min(), cols.max()


def test_side_by_side_shows_the_whole_torus_in_each_half(page):
    while state(page)["mesh"]["shape"] != "torus":
        page.keyboard.press("m")
    single = pixels(page)
    lo, hi = covered_columns(single)
    assert 0 < lo and hi < single.shape[1] - 1            # the single view frames it whole
    if page.evaluate("window.lightingExplorer.step"):      # in a lesson the digits are a step's number (ui/keys.js)
        page.click("#lesson-exit")
        page.evaluate("document.activeElement && document.activeElement.blur()")
    page.keyboard.press("2")
    page.select_option("#split-layout", "side")
    page.wait_for_timeout(100)
    split = pixels(page)
    half = split.shape[1] // 2
    widths = []
    for x0 in (0, half):
        lo, hi = covered_columns(split[:, x0:x0 + half])
        assert 0 < lo and hi < half - 1, (x0, lo, hi, half)   # inside the half: not cut at its edges
        widths.append(hi - lo)
    assert abs(widths[0] - widths[1]) <= 2
    # the probe in the right half (per fragment): the shader's numbers are the drawn pixel's
    inner = split[:, half:2 * half, 3] > 0
    for dy, dx in ((4, 0), (-4, 0), (0, 4), (0, -4)):      # well inside the surface, not at its rim
        inner = inner & np.roll(np.roll(split[:, half:2 * half, 3] > 0, dy, 0), dx, 1)
    ys, xs = np.nonzero(inner)
    y, x = int(ys[len(ys) // 2]), half + int(xs[len(xs) // 2])
    found = click_pixel(page, x, y)
    assert found is not None and found["scene"] == "fragment"
    drawn = split[y, x, :3].astype(int)
    assert np.abs(np.round(255 * np.clip(found["colour"], 0, 1)) - drawn).max() <= 1, (found["colour"], drawn)


def test_split_view_shows_two_whole_labelled_copies(browser, page):
    page.select_option("#view-mode", "split")
    page.select_option("#compare", "phong-blinn")
    assert page.locator("#split-layout").input_value() == "side"
    assert page.locator(".panel-label").all_text_contents() == ["Phong", "Blinn-Phong"]   # the page's words
    assert not page.locator("#divider").is_visible()
    px = browser.pixels()
    h, w = px.shape[:2]
    left, right = px[:, : w // 2, :3].max(-1), px[:, w // 2:, :3].max(-1)
    for half in (left, right):                                          # a whole sphere in each half
        cols = (half > 20).any(0).nonzero()[0]
        rows = (half > 20).any(1).nonzero()[0]
        assert 0 < cols[0] and cols[-1] < w // 2 - 1 and 0 < rows[0] and rows[-1] < h - 1
    page.select_option("#compare", "frozen")
    labels = page.locator(".panel-label").all_text_contents()
    assert labels == ["dopo (ora)", "prima (bloccata)"]
    # the menu names the halves in the order the screen shows them (it said "prima | dopo")
    named = page.locator("#compare option[value=frozen]").inner_text().split(" (")[0].split(" | ")
    assert len(named) == 2 and all(label.startswith(name) for label, name in zip(labels, named)), (named, labels)
    page.select_option("#split-layout", "wipe")
    assert page.locator("#divider").is_visible()
    assert len(page.locator(".panel-label").all_text_contents()) == 2


def test_split_labels_are_the_pages_words(browser, page):
    page.select_option("#view-mode", "split")
    page.select_option("#compare", "vertex-fragment")
    assert page.locator(".panel-label").all_text_contents() == ["per vertice (Gouraud)", "per fragment"]
    page.select_option("#compare", "flat-vertex")
    assert page.locator(".panel-label").all_text_contents() == ["piatta (una volta per triangolo)", "per vertice (Gouraud)"]
    drawer(page).select_option("#language", "en")
    assert page.locator(".panel-label").all_text_contents() == ["flat (once per triangle)", "per vertex (Gouraud)"]


def test_split_view_shows_vertex_and_fragment_side_by_side(browser, page):
    set_through_controls(page, load_scene(SCENES / "vertex-coarse-sphere.json"))
    page.select_option("#view-mode", "split")
    page.select_option("#compare", "vertex-fragment")
    page.select_option("#split-layout", "wipe")       # the wipe: one object, each half its own
    px = browser.pixels()
    for name, cols in (("vertex-coarse-sphere", slice(0, 124)), ("fragment-coarse-sphere", slice(132, 256))):
        golden, mask = (read_png(p) for p in golden_paths(SCENES / f"{name}.json"))
        half = mask.copy()
        keep = np.zeros_like(mask, bool)
        keep[:, cols] = True
        half[~keep & (mask == COVERED)] = 128            # compare this half only
        fig = compare(px, golden, half)
        assert fig["max_error"] <= 2 and fig["share_within"] >= 0.999, (name, describe(fig))
    # the divider moves with the mouse
    page.locator("#view").scroll_into_view_if_needed()
    box = page.locator("#view").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + 10)
    divider = page.locator("#divider").bounding_box()
    page.mouse.move(divider["x"] + divider["width"] / 2, divider["y"] + 20)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * 0.25, box["y"] + 20, steps=4)
    page.mouse.up()
    page.wait_for_function("location.hash.includes('div=0.25')")    # written once the drag has stopped


# Every control the bar shows, with where it is on screen (the split's menus, its checkbox and button).
BAR_BOXES = """() => [...document.querySelectorAll('header.top button, header.top select, header.top input, header.top label')]
    .filter((e) => e.checkVisibility()).map((e) => { const r = e.getBoundingClientRect();
        return [e.id || e.tagName, Math.round(r.left), Math.round(r.right), Math.round(r.top), Math.round(r.bottom)]; })
    .filter((b) => b[2] - b[1] > 0)"""


@pytest.mark.parametrize("width, height", [(390, 844), (844, 390)])
def test_on_a_phone_the_split_bar_fits_the_screen(browser, width, height):
    """A student's phone (issue 18): the split's menus, its n x 4 box and the reset-camera button ran
    off the right edge (the bar scrolled sideways, the ? beyond the screen in landscape). Opened
    through the bar's menus and the lesson's own step, each comparison and layout: every control of
    the bar inside the screen."""
    context = browser.new_context(has_touch=True, is_mobile=True, viewport={"width": width, "height": height})
    page = context.new_page()
    try:
        page.goto(browser.url + "index.html#step=5&lang=it")
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
        for _ in range(8):                                      # past step 5's parts to step 6: Phong | Blinn-Phong
            if page.evaluate("window.lightingExplorer.step") == 6:
                break
            page.locator("#lesson-next").tap()
            page.wait_for_timeout(100)
        assert page.evaluate("window.lightingExplorer.step") == 6
        seen = [("step 6", page.evaluate(BAR_BOXES))]
        page.locator("#lesson-exit").tap()
        page.select_option("#view-mode", "split")
        for compare in page.eval_on_selector_all("#compare option", "os => os.map((o) => o.value)"):
            page.select_option("#compare", compare)
            for layout in ("side", "wipe"):
                page.select_option("#split-layout", layout)
                seen.append((compare + " " + layout, page.evaluate(BAR_BOXES)))
        for name, boxes in seen:
            assert len(boxes) >= 5, (name, boxes)
            out = [b for b in boxes if b[1] < 0 or b[2] > width or b[3] < 0 or b[4] > height]
            assert out == [], (name, out)
    finally:
        context.close()
