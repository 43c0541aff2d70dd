"""The probe with a pitfall on (issue 16, section 2): in the split "pitfall | correct", a click on
either half asks the shader that half draws with, so the probe panel's 8-bit colour is that half's
canvas pixel at the clicked point, read back from the canvas. Before, the probe always asked the
correct shader, and beside the pitfall's pixel it showed the correct pixel's numbers."""
import re

import numpy as np
import pytest

from conftest import drawer
from reference.contract import CONTRACT

PITFALLS = [p["key"] for p in CONTRACT["pitfalls"]]
LINE = "#pitfall-line"
# The panel's last line ends "... → 8 bit = (r, g, b)"; a vertex-shaded scene adds a note whose
# colour is the pixel's (Gouraud interpolates the vertices' colours, the probe shows the equation).
EIGHT_BIT = re.compile(r"8 bits?=\((\d+), (\d+), (\d+)\)")
NOTE = re.compile(r": \((\d+), (\d+), (\d+)\)\.$")


def choose(page, key):
    """The pitfall through the page's menu, which opens the split "pitfall | correct"."""
    drawer(page).select_option("#pitfall", key)
    page.wait_for_function(f"document.querySelector('{LINE}').dataset.changed !== undefined", timeout=30000)
    page.click("#drawer-button")                        # closed again: the whole canvas is in view
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def click(page, x, y):
    """A real click on pixel (x, y) of the canvas's drawing buffer, once the probe has answered."""
    box = page.locator("#view").bounding_box()
    w, h = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    page.mouse.click(box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h)
    page.wait_for_function(f"window.lightingExplorer.ui.probe === '{x},{y}' && window.lightingExplorer.probe !== null")
    page.wait_for_timeout(100)                          # the panel follows the store's change


def shown_colour(page):
    """The 8-bit colour the probe panel gives, as the user reads it: the equation's, or, for a
    vertex-shaded scene, the note's (the probe evaluates the equation where the pixel does not)."""
    lines = page.locator("#probe-values .probe-lines")
    if page.evaluate("window.lightingExplorer.scene.shading") == "vertex":
        m = NOTE.search(lines.locator("p.note").text_content())
    else:
        m = EIGHT_BIT.search(lines.text_content())
    assert m, lines.text_content()
    return [int(v) for v in m.groups()]


def probe_points(px, half):
    """Points (x, y) of the left half where both halves show the surface: where the halves part
    most, and the middle one of the surface's pixels."""
    left, right = px[:, :half], px[:, half:2 * half]
    both = (left[..., 3] == 255) & (right[..., 3] == 255)
    both[:, :8] = both[:, -8:] = False                  # clear of the divider and the edges
    ys, xs = np.nonzero(both)
    assert len(ys), "no surface in both halves"
    diff = np.where(both, np.abs(left[..., :3].astype(int) - right[..., :3]).max(-1), -1)
    worst = np.unravel_index(diff.argmax(), diff.shape)
    points = [(int(worst[1]), int(worst[0])), (int(xs[len(xs) // 2]), int(ys[len(ys) // 2]))]
    return list(dict.fromkeys(points))


def test_the_probe_on_each_half_gives_that_halfs_pixel(browser, page):
    wrong = []
    for key in PITFALLS:
        choose(page, key)
        px = browser.pixels()
        half = px.shape[1] // 2
        for x, y in probe_points(px, half):
            for name, cx in (("pitfall", x), ("correct", x + half)):
                click(page, cx, y)
                canvas = px[y, cx, :3].tolist()
                shown = shown_colour(page)
                if shown != canvas:
                    wrong.append(f"{key}, {name} half at ({cx}, {y}): the probe says {shown}, the canvas {canvas}")
    assert wrong == []


# ---------------------------------------------------------------------------------------------
# The specialized shader, shown: the "shader" button opens the source the page draws with, as the
# GPU gets it (the includes expanded, the contract's #defines, the scene's), with line numbers.

SOURCES = ("shade.vert", "shade.frag")


def numbered(source):
    """The source with line numbers as the GLSL compiler counts them, right-aligned."""
    lines = source.split("\n")
    width = len(str(len(lines)))
    return "\n".join(f"{i + 1:>{width}}: {line}" for i, line in enumerate(lines))


def shown_sources(page):
    """The dialog's programs, opened from the drawer through the keyboard: [{file: text}], one per
    program the view draws with."""
    drawer(page).locator("#shader-button").focus()
    page.keyboard.press("Enter")
    page.wait_for_selector("#shader-source:not([hidden])")
    programs = page.locator("#shader-source [data-program]")
    return [{f: programs.nth(i).locator(f'pre[data-file="{f}"]').text_content() for f in SOURCES}
            for i in range(programs.count())]


def close_sources(page):
    page.keyboard.press("Escape")
    page.wait_for_selector("#shader-source", state="hidden")
    assert page.evaluate("document.activeElement.id") == "shader-button"   # back where it was opened


def test_the_shader_button_shows_the_specialized_source_the_page_draws_with(page):
    from reference.tools.egl_app import shader_source
    from reference.transforms import shader_defines
    for added in (0, 1):
        if added:
            drawer(page).click('[data-action="add-light"]')
        [program] = shown_sources(page)
        scene = page.evaluate("window.lightingExplorer.scene")
        n = len(scene["lights"])
        for name in SOURCES:
            assert program[name] == numbered(shader_source(name, shader_defines(scene, specialized=True))), name
        # ADD_EACH_LIGHT's expansion: one call of lightColour per light, its index and type constants
        calls = re.findall(r"lightColour\((\d+), LIGHT_[A-Z]+, P, N, V\);", program["shade.frag"])
        assert calls == [str(i) for i in range(n)] and n == 1 + added
        close_sources(page)


def test_in_pitfall_and_correct_the_dialog_shows_each_halfs_program(page):
    choose(page, "no-gate")
    programs = shown_sources(page)
    assert len(programs) == 2
    for name in SOURCES:                                # the left half draws the pitfall, the right not
        assert ": #define PITFALL_NO_GATE\n" in programs[0][name]
        assert ": #define PITFALL_NO_GATE\n" not in programs[1][name]
    close_sources(page)


# Tab reaches nothing of the page outside the open dialog (past its last control the focus may leave
# the page for the browser's own bar, where document.activeElement is the body).
TAB_STAYS = """(dialog) => { const box = document.querySelector(dialog), e = document.activeElement;
  return !e || e === document.body || box.contains(e); }"""


def whole_in_view(page, selector):
    """The element is on screen and on top at its centre (nothing covers it, nothing scrolls it away)."""
    return page.evaluate("""(s) => { const e = document.querySelector(s), r = e.getBoundingClientRect();
      const x = r.left + r.width / 2, y = r.top + r.height / 2;
      return r.top >= 0 && r.bottom <= innerHeight && e.contains(document.elementFromPoint(x, y)); }""", selector)


@pytest.mark.parametrize("how", ["shader", "help"])
def test_a_dialog_opens_at_its_top_with_its_close_button_in_sight_and_keeps_the_tab(page, how):
    """At projector size, the shader's source (the drawer's button) and the help (its key) open with
    their title and their close button on screen, and Tab stays inside them while they are open."""
    if how == "shader":
        drawer(page).click("#shader-button")
        dialog, title, close = "#shader-source", "#shader-title", "#shader-close"
    else:
        page.keyboard.press("h")
        dialog, title, close = "#help", "#help-title", "#help-close"
    assert page.locator(dialog).is_visible()
    assert whole_in_view(page, title), "the dialog's title is scrolled away"
    assert whole_in_view(page, close), "the close button is off screen"
    for _ in range(12):
        page.keyboard.press("Tab")
        assert page.evaluate(TAB_STAYS, dialog), page.evaluate("document.activeElement.outerHTML.slice(0, 80)")
    page.click(close)
    assert page.locator(dialog).is_hidden()
