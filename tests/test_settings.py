"""The page's settings (web/js/scene/settings.js, one table): a link made through the page's own
controls reopens every setting of the table and the same picture, and no other module holds a copy
of the table."""
import base64
import json
import re

import numpy as np

from conftest import drawer
from reference.paths import WEB

SIZE = {"width": 1280, "height": 720}


def pixels_of(page):
    """(h, w, 4) uint8 of that page's canvas, row 0 at the top."""
    px = page.evaluate("window.lightingExplorer.readPixels()")
    return np.frombuffer(base64.b64decode(px["base64"]), np.uint8).reshape(px["height"], px["width"], 4)


def copied_link(page):
    """The address the page's copy-link button writes (and copies)."""
    drawer(page).click("#copy-link")
    return page.evaluate("location.href")


def reopened(browser, url):
    """A fresh page (a new browser context of the same Chromium) opened at url: (context, page)."""
    context = browser.new_context(viewport=SIZE)
    fresh = context.new_page()
    errors = []
    fresh.on("console", lambda m: m.type == "error" and errors.append(m.text))
    fresh.on("pageerror", lambda e: errors.append(str(e)))
    fresh.goto(url)
    fresh.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    assert fresh.evaluate("window.lightingExplorer.error") is None
    return context, fresh, errors


def test_a_link_to_a_wipe_comparison_reopens_as_a_wipe(browser, page):
    page.select_option("#view-mode", "split")
    page.select_option("#split-layout", "wipe")
    url = copied_link(page)
    context, fresh, errors = reopened(browser, url)
    try:
        assert fresh.evaluate("window.lightingExplorer.ui.split") == "wipe"
        assert fresh.locator("#split-layout").input_value() == "wipe"
        assert fresh.locator("#divider").is_visible()
        assert np.array_equal(pixels_of(fresh), pixels_of(page))
        assert errors == []
    finally:
        context.close()


def table(page):
    """The settings table as the page holds it (web/js/scene/settings.js, through the test hook)."""
    return page.evaluate("JSON.parse(JSON.stringify(window.lightingExplorer.settings))")


def ui(page):
    return page.evaluate("JSON.parse(JSON.stringify(window.lightingExplorer.ui))")


def close_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-button")
        page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def slider_up(page, sel):
    """One step up of a slider, by its arrow key."""
    page.focus(sel)
    page.keyboard.press("ArrowRight")


def drag_divider(page, share):
    close_drawer(page)
    page.locator("#view").scroll_into_view_if_needed()
    box = page.locator("#view").bounding_box()
    divider = page.locator("#divider").bounding_box()
    page.mouse.move(divider["x"] + divider["width"] / 2, divider["y"] + 20)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * share, box["y"] + 20, steps=4)
    page.mouse.up()


def click_the_object(page):
    """A click on the object, left of the divider, near the middle of what it covers there."""
    close_drawer(page)
    px = pixels_of(page)
    h, w = px.shape[:2]
    ys, xs = np.nonzero(px[..., 3] == 255)
    left = xs < ui(page)["divider"] * w - 4
    ys, xs = ys[left], xs[left]
    k = np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2)
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + (xs[k] + 0.5) * box["width"] / w, box["y"] + (ys[k] + 0.5) * box["height"] / h)
    page.wait_for_function("window.lightingExplorer.ui.probe !== null")


def play_a_moment(page):
    """The animation played and paused (a link opens still: the table gives `playing` no URL key)."""
    drawer(page).click("#play")
    page.wait_for_function("window.lightingExplorer.ui.playing === true")
    page.wait_for_timeout(200)
    drawer(page).click("#play")
    page.wait_for_function("window.lightingExplorer.ui.playing === false")


def add_a_light_and_plot_it(page):
    drawer(page).click('[data-action="add-light"]')
    close_drawer(page)
    page.select_option("#plot-light", "1")


# Each setting of the table, set to a value other than its default through the page's own controls
# (key -> what a person does), in two links: a pitfall leaves the lesson, so `step` has a link of its
# own. The probe comes last (the view, the resolution, the pitfall and the split style drop it).
ROUNDS = [
    {"view": lambda p: p.select_option("#view-mode", "split"),
     "compare": lambda p: p.select_option("#compare", "pitfall"),
     "pitfall": lambda p: (drawer(p).select_option("#pitfall", index=1),
                           p.wait_for_function("window.lightingExplorer.ui.pitfall !== ''")),
     "split": lambda p: (close_drawer(p), p.select_option("#split-layout", "wipe")),
     "res": lambda p: drawer(p).select_option("#resolution", "scene"),
     "lang": lambda p: drawer(p).select_option("#language", "en"),
     "large": lambda p: p.click("#large-text"),
     "handles": lambda p: drawer(p).uncheck("#show-handles"),
     "wire": lambda p: drawer(p).check("#show-wire"),
     "light": add_a_light_and_plot_it,
     "tennis": lambda p: slider_up(p, "#tennis-n"),
     "tilt": lambda p: slider_up(p, "#tennis-tilt"),
     "turn": lambda p: drawer(p).select_option("#turn", "object"),
     "speed": lambda p: (drawer(p), slider_up(p, "#turn-speed")),
     "playing": play_a_moment,
     "divider": lambda p: drag_divider(p, 0.3),
     "probe": click_the_object},
    {"step": lambda p: (p.click("#lesson-next"), p.click("#lesson-next"),
                        p.wait_for_function("window.lightingExplorer.ui.step === 3"))},
]


def test_every_setting_set_through_the_controls_comes_back_through_a_copied_link(browser, page):
    settings = table(page)
    driven = [k for r in ROUNDS for k in r]
    # every setting of the table is set here, once (a setting added to the table fails here until it is)
    assert sorted(driven) == sorted(s["key"] for s in settings), "set each setting of the table here"
    assert sorted(ui(page)) == sorted(s["key"] for s in settings)       # the store holds the table's settings
    for n, rounds in enumerate(ROUNDS):
        if n:
            page.goto(browser.url + "index.html")                      # the page as it opens: the lesson
            page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        for key, act in rounds.items():
            act(page)
        page.wait_for_timeout(100)
        now = ui(page)
        for s in settings:
            if s["key"] in rounds and s["url"]:
                assert now[s["key"]] != s["default"], (s["key"], now[s["key"]])
        url = copied_link(page)
        scene, picture = page.evaluate("JSON.stringify(window.lightingExplorer.scene)"), pixels_of(page)
        context, fresh, errors = reopened(browser, url)
        try:
            again = ui(fresh)
            for s in settings:   # the same settings; one a link leaves out opens at its default
                want = now[s["key"]] if s["url"] else s["default"]
                assert again[s["key"]] == want, (s["key"], again[s["key"]], want, url)
            assert fresh.evaluate("JSON.stringify(window.lightingExplorer.scene)") == scene
            assert np.array_equal(pixels_of(fresh), picture)
            assert errors == []
        finally:
            context.close()
