"""A student by touch (issue 18): a phone (390x844) and a tablet (820x1180), each a touch screen
with no keyboard and no hover, one page load each for the module. What they met: the status line
over the bottom panels, keyboard hints where there is no keyboard, a help with no gestures, a top
bar of five rows, small spheres under a huge legend."""
import re

import numpy as np
import pytest

from helpers import pixels
from reference.contract import field_at

PHONE, TABLET = (390, 844), (820, 1180)


def touch_page(browser, size, address):
    """A new touch context (coarse pointer, no hover) at `size`, the page loaded once at `address`."""
    context = browser.new_context(has_touch=True, is_mobile=True, viewport={"width": size[0], "height": size[1]})
    page = context.new_page()
    page.errors = []
    page.on("console", lambda m: m.type == "error" and page.errors.append(m.text))
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    page.goto(browser.url + "index.html" + address)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return context, page


def touched(browser, size, address):
    """The touch page for a module's tests, then closed: no console error while they ran."""
    context, page = touch_page(browser, size, address)
    yield page
    errors = page.errors
    context.close()
    assert errors == []


@pytest.fixture(scope="module")
def phone(browser):
    yield from touched(browser, PHONE, "#lang=it")


@pytest.fixture(scope="module")
def tablet(browser):
    yield from touched(browser, TABLET, "#step=5&lang=it")


def finger(page):
    """touch(kind, points): one finger's CDP touch event ("touchStart", "touchMove", "touchEnd") at
    the points [(x, y)] in CSS px (none for touchEnd)."""
    cdp = page.context.new_cdp_session(page)
    return lambda kind, pts: cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": [
        {"x": x, "y": y, "id": 0, "radiusX": 4, "radiusY": 4, "force": 1} for x, y in pts]})


def box(page, selector):
    return page.locator(selector).bounding_box()


def overlaps(a, b):
    return a["x"] < b["x"] + b["width"] and b["x"] < a["x"] + a["width"] and \
        a["y"] < b["y"] + b["height"] and b["y"] < a["y"] + a["height"]


def test_on_a_phone_the_status_line_covers_no_panel_of_the_terms(phone):
    phone.select_option("#view-mode", "terms")
    phone.wait_for_function("document.querySelectorAll('.panel-label').length === 5")
    status, view = box(phone, "#status"), box(phone, "#view")
    assert phone.locator("#status").is_visible()
    assert not overlaps(status, view), (status, view)            # nothing a panel shows is under it
    phone.select_option("#view-mode", "single")


def test_a_touch_screen_shows_no_keyboard_hints_and_its_help_lists_the_gestures_first(phone):
    hints = phone.locator("header kbd, #drawer kbd")
    assert hints.count() >= 1
    assert [h.is_visible() for h in hints.all()] == [False] * hints.count()   # c, w, p: no keyboard here
    phone.locator("#help-button").tap()
    assert phone.locator("#help").is_visible()
    rows = phone.locator("#shortcut-list dt").all_inner_texts()
    words = phone.locator("#shortcut-list dd").all_inner_texts()
    first = " ".join(rows[:4] + words[:4]).lower()
    for gesture in ("un dito", "due dita", "tocc", "maniglia"):    # orbit, pinch, tap to probe, drag a handle
        assert gesture in first, (gesture, rows[:4], words[:4])
    phone.locator("#help-close").tap()


def rows_of(page, selector):
    """The number of rows the visible children of `selector` sit on."""
    tops = page.locator(selector).evaluate("""(bar) => [...bar.querySelectorAll('button, select, input, label')]
        .filter((e) => e.checkVisibility()).map((e) => e.getBoundingClientRect()).filter((r) => r.width > 0)
        .map((r) => r.top + r.height / 2)""")
    rows = []
    for t in sorted(tops):
        if not rows or t - rows[-1] > 12:
            rows.append(t)
    return len(rows)


def test_on_a_phone_the_top_bar_is_at_most_two_rows_and_everything_is_reachable(phone):
    phone.select_option("#view-mode", "split")
    phone.select_option("#compare", "phong-blinn")               # the widest bar: compare, layout, n x 4, freeze
    phone.wait_for_function("document.querySelector('#blinn-match').checkVisibility()")
    bar = box(phone, "header.top")
    line = box(phone, "#view-mode")["height"]
    assert rows_of(phone, "header.top") <= 2 and bar["height"] <= 2 * line + 24, (rows_of(phone, "header.top"), bar)
    phone.locator("#blinn-match").tap()                          # still reachable by a finger
    assert phone.evaluate("window.lightingExplorer.ui.blinnMatch") is True
    phone.locator("#exercises-button").tap()
    assert phone.locator("#exercise").is_visible()
    phone.locator("#exercise-close").tap()
    phone.select_option("#view-mode", "single")


def test_on_a_tablet_the_four_spheres_fill_their_panels_and_the_legend_is_the_plots_size(tablet):
    assert tablet.locator(".panel-label").all_inner_texts() == ["n = 1", "n = 5", "n = 10", "n = 100"]
    view = box(tablet, "#view")
    px = pixels(tablet)
    k = px.shape[1] / view["width"]                               # drawing-buffer pixels per CSS pixel
    labels = tablet.locator(".panel-label").evaluate_all(
        "ls => ls.map((l) => { const r = l.getBoundingClientRect(); return [r.left, r.top]; })")
    labels = [(x - view["x"] - 4, y - view["y"] - 4) for x, y in labels]   # each panel's top left
    for x, y in labels:
        right = min([a for a, b in labels if abs(b - y) < 2 and a > x + 2], default=view["width"])
        bottom = min([b for a, b in labels if b > y + 2], default=view["height"])
        part = px[int(y * k):int(bottom * k), int(x * k):int(right * k)]
        rows = np.nonzero((part[..., 3] > 0).any(1))[0]
        assert rows.size and (rows[-1] - rows[0] + 1) >= 0.6 * part.shape[0], ((x, y, right, bottom), rows.size and rows[-1] - rows[0])
    legend = tablet.locator("#lesson svg.plot .legend").first
    title = tablet.locator("#lesson .plot-title").first
    legend_px = legend.evaluate("""(t) => { const svg = t.ownerSVGElement;     // its font size as drawn
        return parseFloat(getComputedStyle(t).fontSize) * svg.getBoundingClientRect().width / svg.viewBox.baseVal.width; }""")
    title_px = float(re.sub("px", "", title.evaluate("e => getComputedStyle(e).fontSize")))
    assert legend_px <= 1.5 * title_px, (legend_px, title_px)   # the legend's text is the plot's size


def test_on_a_phone_a_swipe_that_starts_on_a_slider_scrolls_and_moves_no_value(phone):
    """Touch trial 3: swiping the lesson's card up to read it moved whatever slider the finger
    landed on (the light's D.x from -1 to 0.53), and the scene changed unnoticed. A vertical swipe
    scrolls; a slider moves under a sideways drag."""
    page = phone
    touch = finger(page)
    page.evaluate("location.hash = '#step=1&lang=it'")
    page.wait_for_function("window.lightingExplorer.step === 1")
    slider = page.locator("#lesson-controls input[type=range]").first
    slider.evaluate("(e) => e.scrollIntoView({ block: 'center' })")
    page.wait_for_timeout(200)
    b = slider.bounding_box()
    value, x, y = slider.evaluate("(e) => e.value"), b["x"] + b["width"] * 0.8, b["y"] + b["height"] / 2
    where = page.evaluate("() => [scrollY, ...[...document.querySelectorAll('*')].filter((e) => e.scrollTop > 0).map((e) => e.scrollTop)]")
    touch("touchStart", [(x, y)])
    for i in range(1, 11):
        touch("touchMove", [(x, y - 12 * i)])
    touch("touchEnd", [])
    page.wait_for_timeout(300)
    assert slider.evaluate("(e) => e.value") == value
    assert page.evaluate("() => [scrollY, ...[...document.querySelectorAll('*')].filter((e) => e.scrollTop > 0).map((e) => e.scrollTop)]") != where
    slider.evaluate("(e) => e.scrollIntoView({ block: 'center' })")  # the swipe may have carried it
    page.wait_for_timeout(200)                                 # under the sheet's sticky step bar
    b = slider.bounding_box()                                  # sideways: the slider moves
    x, y = b["x"] + b["width"] * 0.5, b["y"] + b["height"] / 2
    assert page.evaluate("([x, y]) => document.elementFromPoint(x, y).matches('input[type=range]')", [x, y])
    touch("touchStart", [(x, y)])
    for i in range(1, 11):
        touch("touchMove", [(x + 8 * i, y)])
    touch("touchEnd", [])
    page.wait_for_timeout(300)
    assert slider.evaluate("(e) => e.value") != value
    assert page.evaluate("window.lightingExplorer.scene.lights[0].direction[0]") == float(slider.evaluate("(e) => e.value"))


def contract_step(path):
    """The contract's step of the field a control's data-path names ("lights.0.ambient.1"), or None
    where the field has none (a colour: its slider is its intensity's)."""
    return field_at(path).get("step")


def decimals(text):
    return len(text.split(".")[1]) if "." in text else 0


def test_on_a_phone_a_sideways_drag_on_a_slider_leaves_its_numbers_rounded_to_its_step(phone):
    """Touch trial (issue 18): after a finger's drag on a slider the number boxes showed
    0.2825999999999999 (a colour's r after its intensity slider). Every slider of the step's card
    dragged sideways by touch (CDP touch events): each number box of the card has no more decimals
    than its field's step (the contract's; a colour's channels the intensity slider's)."""
    page = phone
    touch = finger(page)
    for step in (3, 4, 6, 10):
        page.evaluate(f"location.hash = '#step={step}&lang=it'")
        page.wait_for_function(f"window.lightingExplorer.step === {step}")
        sliders = page.locator("#lesson-controls input[type=range]")
        assert sliders.count() >= 1
        for i in range(sliders.count()):
            slider = sliders.nth(i)
            slider.evaluate("(e) => e.scrollIntoView({ block: 'center' })")
            page.wait_for_timeout(100)
            b = slider.bounding_box()
            x, y = b["x"] + 0.3 * b["width"], b["y"] + b["height"] / 2
            touch("touchStart", [(x, y)])
            for k in range(1, 8):
                touch("touchMove", [(x + 7.3 * k, y)])
            touch("touchEnd", [])
        page.wait_for_timeout(100)
        boxes = page.locator("#lesson-controls input[type=number]").evaluate_all("""(bs) => bs.map((b) => {
            const path = b.dataset.path, own = document.querySelector(`#lesson-controls input[type=range][data-path="${path}"]`);
            const colour = document.querySelector(`#lesson-controls input[data-role=intensity][data-path="${path.replace(/\\.\\d$/, '')}"]`);
            return [path, b.value, (own || colour || {}).step || null]; })""")
        assert boxes, step
        for path, value, slider_step in boxes:
            step_of = contract_step(path) or float(slider_step)
            allowed = decimals(repr(step_of).rstrip("0").rstrip(".") if step_of % 1 else "0")
            assert decimals(value) <= allowed, (step, path, value, step_of)


@pytest.mark.parametrize("step", [1, 10])        # a directional light's handle; a point light's
def test_on_a_phone_a_finger_dragging_a_lights_handle_leaves_its_numbers_at_their_steps(phone, step):
    """Touch trial (issue 18): after a finger dragged step 1's light handle, the direction's boxes
    showed -1.05992246, -0.13029190..., cut at the box's edge, and x = -1.06 beside its slider pinned
    at -1. The handle's numbers are its sliders' (the contract's step), a directional light's D a unit
    vector within its sliders' range."""
    page = phone
    touch = finger(page)
    page.evaluate(f"location.hash = '#step={step}&lang=it'")
    page.wait_for_function(f"window.lightingExplorer.step === {step}")
    page.evaluate("window.scrollTo(0, 0)")
    page.wait_for_timeout(300)
    handle = page.locator('.gizmo[data-light="0"][data-role="main"]').first
    b = handle.bounding_box()
    x, y = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
    touch("touchStart", [(x, y)])
    for k in range(1, 9):
        touch("touchMove", [(x - 9 * k, y + 5 * k)])
    touch("touchEnd", [])
    page.wait_for_timeout(300)
    light = page.evaluate("window.lightingExplorer.scene.lights[0]")
    field = "direction" if light["type"] == "directional" else "position"
    values = light[field]
    assert all(decimals(repr(v)) <= 2 for v in values), values           # the contract's step: 0.01
    assert contract_step(f"lights.0.{field}") == 0.01
    if field == "direction":
        assert abs(float(np.linalg.norm(values)) - 1) < 0.02 and all(-1 <= v <= 1 for v in values), values
    shown = page.locator(f'#controls input[type=number][data-path^="lights.0.{field}."], '
                         f'#lesson-controls input[type=number][data-path^="lights.0.{field}."]').evaluate_all("(bs) => bs.map((b) => b.value)")
    assert shown and all(decimals(v) <= 2 for v in shown), shown


def test_on_a_phone_the_lessons_captions_name_the_touch_way_where_they_name_a_click_or_a_key(phone):
    """Touch trial (issue 18): on a phone step 2 said "Accendi e spegni ogni termine con a, d, s, e"
    and steps 1, 7 and 11 "Clicca ...": a phone has no keys and no mouse. Where a caption names a
    click it names the tap too, and where it names the terms' keys, their boxes."""
    page = phone
    steps = page.evaluate("window.lightingExplorer.lesson.length")
    for n in range(1, steps + 1):
        page.evaluate(f"location.hash = '#step={n}&lang=it'")
        page.wait_for_function(f"window.lightingExplorer.step === {n}")
        caption = page.locator("#lesson-caption").text_content()
        if re.search(r"\b[Cc]licca", caption):
            assert "tocca" in caption, (n, caption)
        if re.search(r"\ba, d, s, e\b", caption):
            assert "casell" in caption, (n, caption)


# Every panel of the page under the lesson's sheet: each visible one (the view, the side column's
# sections, each plot) with its centre brought to the middle of the room above the sheet, or as near
# as the page scrolls; what lies at its centre.
UNDER_SHEET = """() => {
  const sheet = document.querySelector('#lesson').getBoundingClientRect().top, bad = [];
  for (const e of document.querySelectorAll('.stage, .side > :not(#lesson), .side figure')) {
    let r = e.getBoundingClientRect();
    if (!r.width || !r.height || e.closest('#lesson')) continue;
    window.scrollTo(0, scrollY + (r.top + r.bottom) / 2 - sheet / 2);
    r = e.getBoundingClientRect();
    const hit = document.elementFromPoint((r.left + r.right) / 2, (r.top + r.bottom) / 2);
    if (!e.contains(hit)) bad.push([e.id || e.className, Math.round((r.top + r.bottom) / 2), hit && (hit.id || hit.className || hit.tagName)]);
  }
  return bad; }"""


@pytest.mark.parametrize("step", [9, 11])
def test_on_a_phone_in_the_lesson_no_panel_stays_under_the_sheet(phone, step):
    """Touch trial (issue 18): on a phone in the lesson the side column's plots (attenuation, spot,
    lobes) scrolled under the step's sheet. Swiped up to the page's end (CDP touch on the sheet),
    the column's last panel ends above the sheet; and every visible panel can be brought where
    what lies at its centre is itself, not the sheet."""
    page = phone
    touch = finger(page)
    page.evaluate(f"location.hash = '#step={step}&lang=it'")
    page.wait_for_function(f"window.lightingExplorer.step === {step}")
    page.evaluate("window.scrollTo(0, 0)")
    where = "[scrollY, document.querySelector('#lesson').scrollTop]"
    for _ in range(30):                                  # swipes up until neither the sheet nor the page scrolls further
        before = page.evaluate(where)
        touch("touchStart", [(195, 800)])
        for i in range(1, 11):
            touch("touchMove", [(195, 800 - 30 * i)])
        touch("touchEnd", [])
        page.wait_for_timeout(150)
        if page.evaluate(where) == before:
            break
    assert page.evaluate("scrollY + innerHeight >= document.documentElement.scrollHeight - 1")
    last = page.evaluate("[...document.querySelectorAll('.side > :not(#lesson)')].filter((e) => e.getBoundingClientRect().height > 0).pop().getBoundingClientRect().bottom")
    assert last <= box(page, "#lesson")["y"] + 1, last
    assert page.evaluate(UNDER_SHEET) == []
    page.evaluate("window.scrollTo(0, 0)")
