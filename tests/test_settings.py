"""The page's settings (web/js/scene/settings.js, one table): a link made through the page's own
controls reopens every setting of the table and the same picture, and no other module holds a copy
of the table."""
import base64

import numpy as np

from conftest import drawer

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
