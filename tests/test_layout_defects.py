"""Defects 6, 10, 13, 14 and 15 of the trial class (issue 8), each through the real controls:
handles inside the view and never in the probe's way; the wheel never traps the page and the
camera never enters the object; split view as two whole labelled copies; shortcuts after a menu
or a slider; the real drawing size and a short renderer name."""
import math
import re

import pytest


def state(page):
    return page.evaluate("JSON.parse(JSON.stringify(window.lightingExplorer.scene))")


def open_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") != "true":
        page.click("#drawer-button")
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def close_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-close")


def set_number(page, key, value):
    box = page.locator(f'[data-path="{key}"][data-role="number"]')
    box.fill(str(value))
    box.blur()


# -- 6: handles clipped to the view, never blocking a probe --------------------------------------

def test_handles_stay_inside_the_view_and_a_click_on_one_probes(browser, page):
    view = page.locator("#view").bounding_box()
    open_drawer(page)
    page.select_option('select[data-path="lights.0.type"]', "point")
    for position in ([0, 0, 3.5], [6, 6, 1], [-20, 0, 0]):       # in front, off the top right, far off
        for axis, v in enumerate(position):
            set_number(page, f"lights.0.position.{axis}", v)
        for g in page.locator(".gizmo").all():
            b = g.bounding_box()
            cx, cy = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
            assert view["x"] <= cx <= view["x"] + view["width"] and view["y"] <= cy <= view["y"] + view["height"]
    close_drawer(page)
    page.select_option("#view-mode", "single")
    open_drawer(page)
    for axis, v in enumerate([0.2, 0.1, 3.0]):                     # the handle over the sphere
        set_number(page, f"lights.0.position.{axis}", v)
    close_drawer(page)
    handle = page.locator('.gizmo[data-light="0"][data-role="main"]').bounding_box()
    before = state(page)["lights"][0]["position"]
    page.mouse.click(handle["x"] + handle["width"] / 2, handle["y"] + handle["height"] / 2)
    page.wait_for_timeout(100)
    assert page.evaluate("window.lightingExplorer.probe") is not None     # the click probed
    assert page.locator(".vector-label").count() >= 3
    assert state(page)["lights"][0]["position"] == before                 # and moved nothing
    page.keyboard.press("k")                                               # the switch hides them
    assert page.locator(".gizmo").count() == 0
    open_drawer(page)
    page.check("#show-handles")
    assert page.locator(".gizmo").count() >= 1


# -- 10: the wheel never traps the page; the camera stays out of the object ----------------------

def test_the_wheel_scrolls_the_page_and_zooms_only_when_asked(browser):
    browser.console_errors.clear()
    page = browser.page
    page.set_viewport_size({"width": 390, "height": 844})              # a page that scrolls
    page.goto("about:blank")
    page.goto(browser.url + "index.html")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    box = page.locator("#view").bounding_box()
    eye = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, 300)
    page.wait_for_timeout(200)
    assert page.evaluate("scrollY") > 0                                 # the page scrolled
    assert state(page)["camera"]["eye"] == eye                          # and the camera stayed
    assert browser.console_errors == []


def test_zooming_in_never_enters_the_object(browser, page):
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + 10, box["y"] + 10)                      # the view takes the focus
    assert page.evaluate("document.activeElement.id") == "view"
    eye0 = state(page)["camera"]["eye"]
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    for _ in range(40):
        page.mouse.wheel(0, -600)
    page.wait_for_timeout(200)
    eye = state(page)["camera"]["eye"]
    assert math.dist(eye, [0, 0, 0]) < math.dist(eye0, [0, 0, 0])      # it did zoom
    assert math.dist(eye, [0, 0, 0]) > 1.0                              # the unit sphere's outside
    px = browser.pixels()
    assert (px[..., :3].max(-1) > 30).mean() > 0.5                      # a lit surface, not black
    page.keyboard.down("Control")                                       # Ctrl+wheel (a pinch) zooms too
    page.locator("#drawer-button").focus()
    page.mouse.wheel(0, 600)
    page.keyboard.up("Control")
    page.wait_for_timeout(100)
    assert math.dist(state(page)["camera"]["eye"], [0, 0, 0]) > math.dist(eye, [0, 0, 0])


# -- 13: split view as two whole copies, labelled; before | after labelled -----------------------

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
    assert page.locator(".panel-label").all_text_contents() == ["dopo (ora)", "prima (bloccata)"]
    page.select_option("#split-layout", "wipe")
    assert page.locator("#divider").is_visible()
    assert len(page.locator(".panel-label").all_text_contents()) == 2


# -- 14: shortcuts after a menu or a slider ---------------------------------------------------------

def test_shortcuts_work_after_a_menu_or_a_slider_but_not_in_a_text_box(browser, page):
    page.locator("#view-mode").focus()                                   # a menu used by keyboard
    page.keyboard.press("ArrowDown")
    assert page.locator("#view-mode").input_value() == "split"
    assert page.evaluate("document.activeElement.id") == "view-mode"
    ambient = state(page)["terms"]["ambient"]
    page.keyboard.press("a")
    assert state(page)["terms"]["ambient"] != ambient
    assert page.locator("#view-mode").input_value() == "split"           # the menu did not jump
    open_drawer(page)
    slider = page.locator('[data-path="material.shininess"][data-role="slider"]')
    slider.focus()
    slider.press("ArrowRight")
    page.keyboard.press("v")
    assert state(page)["shading"] == "vertex"
    box = page.locator('[data-path="material.shininess"][data-role="number"]')
    box.focus()
    page.keyboard.press("v")                                             # a letter typed in a box
    assert state(page)["shading"] == "vertex"


# -- 15: the real drawing size; a short renderer name ------------------------------------------------

def test_view_and_camera_shows_the_real_drawing_size_and_a_short_renderer_name(browser, page):
    open_drawer(page)
    text = page.locator("#controls .group-view #drawing-size").text_content()
    w, h = page.evaluate("[document.querySelector('#view').width, document.querySelector('#view').height]")
    assert f"{w}×{h}" in text and "256×256" in text and (w, h) != (256, 256)
    frame = page.locator("#frame-time").text_content()
    name = re.search(r"\(\d+×, (.*)\)$", frame).group(1)                 # "(1×, <the device>)" at the end
    assert frame.count("(") == frame.count(")") and "0x" not in name and len(name) < 40, frame
    assert name == "SwiftShader Device (Subzero)", frame
