"""The page tests' helpers, once (as trimesh's tests/generic.py): the explorer's state and canvas
read through its test hook (web/js/testhook.js), a real click on one pixel of the view, the page
opened as a new document at an address. The fixtures are in conftest.py."""
import base64
import json

import numpy as np

from conftest import SERVER, open_all_groups


def hook(page, name):
    """window.lightingExplorer.NAME as the page holds it now."""
    return page.evaluate(f"window.lightingExplorer.{name}")


def state(page):
    """The page's scene now, as plain data (what a scene file holds once validated)."""
    return json.loads(page.evaluate("JSON.stringify(window.lightingExplorer.scene)"))


def pixels(page):
    """(h, w, 4) uint8 of the canvas as the store is now, row 0 at the top."""
    px = page.evaluate("window.lightingExplorer.readPixels()")
    return np.frombuffer(base64.b64decode(px["base64"]), np.uint8).reshape(px["height"], px["width"], 4).copy()


def click_pixel(page, x, y, until=None, settle_ms=0):
    """A real click on pixel (x, y) of the canvas's drawing buffer; the probe's numbers after it
    (None where the click found no surface). until: a condition to wait for first (JavaScript);
    settle_ms: then a wait for what follows the store's change (the overlays, the diagram)."""
    box = page.locator("#view").bounding_box()
    w, h = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    page.mouse.click(box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h)
    if until:
        page.wait_for_function(until)
    if settle_ms:
        page.wait_for_timeout(settle_ms)
    return hook(page, "probe")


def open_at(page, hash_text):
    """The explorer opened as a new document at index.html#HASH_TEXT (a link's settings), drawn."""
    page.goto("about:blank")                  # a new document, not a hash change of the old one
    page.goto(SERVER["url"] + "index.html#" + hash_text)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return page


def open_en(browser, scene="all-terms.json", extra=""):
    """The explorer on a golden scene file in English (extra: more hash settings), errors cleared,
    every group of the controls open."""
    browser.console_errors.clear()
    assert browser.open(f"{scene}#lang=en{extra}") is None
    page = browser.page
    open_all_groups(page)
    return page
