"""Issue 8, what the view shows: the probe's vectors as thick arrows with heads, the 2D diagram
in the plane of N and L (and its download), the wireframe overlay (switch, `w` key, URL, lesson
step 12) and "save image" (opaque PNG, optionally with the overlays). Each through the page's
own controls: a click on the object, keys, the drawer's switches and buttons."""
import io
import json
import math
import re
import urllib.parse
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from PIL import Image

from conftest import drawer, open_all_groups
from helpers import next_step, pixels
from reference.tools.images import read_png

SVG = "{http://www.w3.org/2000/svg}"
VECTOR_RGB = {"N": (255, 255, 255), "L": (255, 217, 51), "V": (77, 204, 255), "R": (255, 77, 77), "H": (102, 255, 102)}


def hook(page, name):
    return page.evaluate(f"JSON.parse(JSON.stringify(window.lightingExplorer.{name}))")


def click_pixel(page, x, y):
    """A real click on pixel (x, y) of the canvas's drawing buffer; the probe's numbers after it."""
    box = page.locator("#view").bounding_box()
    w, h = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    page.mouse.click(box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h)
    page.wait_for_function("window.lightingExplorer.probe !== null")
    page.wait_for_timeout(100)       # the overlays and the diagram follow the store's change
    return hook(page, "probe")


def open_with(browser, hash_text):
    """The page opened with a link's hash (a scene and settings), as a shared link opens it."""
    page = browser.page
    page.goto("about:blank")                  # a new document, not a hash change of the old one
    page.goto(browser.url + "index.html#" + hash_text)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    page.wait_for_timeout(100)
    return page


def scene_hash(scene, **settings):
    return urllib.parse.urlencode({"s": json.dumps(scene), **settings})


SHINY = {"mesh": {"shape": "sphere", "detail": 4}, "material": {"shininess": 20},
         "lights": [{"type": "point", "position": [2, 2, 3]}]}


def colour_count(rgb_image, colour, tol=40):
    return int((np.abs(rgb_image[..., :3].astype(int) - np.array(colour)).max(-1) <= tol).sum())


def screenshot_of(page, selector):
    return np.asarray(Image.open(io.BytesIO(page.locator(selector).screenshot())).convert("RGB"))


def assert_labels_apart(page):
    """The five vector names are shown and no two of their boxes overlap."""
    boxes = page.locator(".vector-label").evaluate_all("ls => ls.map(l => { const r = l.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; })")
    assert len(boxes) == 5
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], (a, b)


@pytest.mark.opens_page
def test_the_probe_draws_thick_arrows_with_heads_and_apart_labels(browser, page):
    page = open_with(browser, scene_hash(SHINY, res="scene"))
    before = pixels(page)
    view_before = screenshot_of(page, ".view-wrap")
    probe = click_pixel(page, 90, 100)
    assert probe is not None and len(probe["lights"]) == 1
    arrows = page.locator(".vector-arrows g[data-vector]")
    assert sorted(arrows.evaluate_all("gs => gs.map(g => g.dataset.vector)")) == ["H", "L", "N", "R", "V"]
    # each arrow: a shaft and a head (a triangle); the SVG layer lies over the canvas in CSS pixels
    assert arrows.evaluate_all("gs => gs.every(g => g.querySelector('polygon').getAttribute('points').split(' ').length === 3)")
    layer = page.locator(".vector-arrows").bounding_box()
    view = page.locator("#view").bounding_box()
    assert abs(layer["width"] - view["width"]) < 1 and abs(layer["height"] - view["height"]) < 1
    shafts = lambda: page.evaluate("[...document.querySelectorAll('.vector-arrows g')].map(g => +g.querySelectorAll('line')[1].getAttribute('stroke-width'))")
    assert set(shafts()) == {4}
    # on the screen: the arrows' colours where they were not before (the canvas itself unchanged)
    view_after = screenshot_of(page, ".view-wrap")
    for name in ("L", "R", "H"):
        assert colour_count(view_after, VECTOR_RGB[name], 20) > colour_count(view_before, VECTOR_RGB[name], 20) + 40, name
    assert np.array_equal(pixels(page), before)
    assert_labels_apart(page)
    # large text (the g key, then the button): thicker shafts and bigger heads, names still apart
    heads = lambda: page.evaluate("[...document.querySelectorAll('.vector-arrows polygon')].map(p => p.getBBox().width + p.getBBox().height)")
    normal_heads = heads()
    page.keyboard.press("g")
    page.wait_for_timeout(150)
    assert min(shafts()) > 4
    assert sum(heads()) > sum(normal_heads)
    assert_labels_apart(page)
    page.click("#large-text")
    page.wait_for_timeout(150)
    assert set(shafts()) == {4}


# Every name over the view (the vectors' and the panels'): [text, left, top, right, bottom] in CSS px.
NAMES = """() => [...document.querySelectorAll('.vector-label, .panel-label')].map((l) => {
  const r = l.getBoundingClientRect(); return [l.textContent, r.left, r.top, r.right, r.bottom]; })"""


@pytest.mark.opens_page
def test_the_shininess_panels_show_one_arrow_set_each_and_no_name_over_another(browser, open_page):
    """Step 5 (n = 1, 5, 10, 100, one panel each, at 1280x720 in Italian): each panel's vectors at its
    highlight; a click at the n = 100 panel's highlight (where N, L, V, R, H crowd) probes it and that
    panel then shows the probe's five vectors instead, still one set a panel; no two names' boxes overlap
    (the sets' names avoid each other's and the panels' labels)."""
    page = open_page("#step=5&lang=it")
    page.wait_for_timeout(200)
    sets = page.locator("svg.vector-arrows")
    assert sets.count() == 4
    # where the n = 100 panel's arrows start: its highlight's point (the last panel's set)
    layer = sets.nth(3).bounding_box()
    x, y = sets.nth(3).locator("g[data-vector=N] line").first.evaluate("l => [+l.getAttribute('x1'), +l.getAttribute('y1')]")
    page.mouse.click(layer["x"] + x + 2, layer["y"] + y + 2)
    page.wait_for_function("window.lightingExplorer.probe !== null")
    page.wait_for_timeout(200)
    assert sets.count() == 4, "a panel shows two arrow sets"
    assert sorted(sets.nth(3).locator("g[data-vector]").evaluate_all("gs => gs.map(g => g.dataset.vector)")) == ["H", "L", "N", "R", "V"]
    for large in (False, True):
        if large:
            page.keyboard.press("g")
            page.wait_for_timeout(200)
        names = page.evaluate(NAMES)
        assert len(names) == 4 + 3 * 4 + 5
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                assert a[3] <= b[1] or b[3] <= a[1] or a[4] <= b[2] or b[4] <= a[2], (large, a, b)


def diagram_file(page, tmp_path):
    with page.expect_download() as d:
        page.click("#export-diagram")
    path = tmp_path / d.value.suggested_filename
    d.value.save_as(path)
    return path


@pytest.mark.opens_page
def test_the_diagram_in_the_plane_of_n_and_l(browser, page, tmp_path):
    page = open_with(browser, scene_hash(SHINY, res="scene"))
    assert page.locator("#probe-diagram").is_hidden()
    probe = click_pixel(page, 90, 100)
    box = page.locator("#probe-diagram")
    assert box.is_visible()
    figure = box.locator("svg")
    assert figure.get_attribute("role") == "img" and "θ" in figure.get_attribute("aria-label")
    assert sorted(box.locator("g[data-vector]").evaluate_all("gs => gs.map(g => g.dataset.vector)")) == ["H", "L", "N", "R", "V"]
    theta_text = box.locator("[data-angle=theta]").text_content()
    theta = float(re.search(r"([\d.]+)°", theta_text).group(1))
    light = probe["lights"][0]
    assert abs(theta - math.degrees(math.acos(light["NdotL"]))) <= 1, (theta_text, light["NdotL"])
    # alpha: Blinn-Phong by default here, between N and H
    alpha = float(re.search(r"([\d.]+)°", box.locator("[data-angle=alpha]").text_content()).group(1))
    assert abs(alpha - math.degrees(math.acos(light["NdotH"]))) <= 1
    assert box.locator("[data-arc=theta]").count() == 1 and box.locator("[data-arc=alpha]").count() == 1
    caption = box.locator("figcaption").text_content()
    assert "N e L" in caption and "proiettat" in caption           # V and H leave the plane off the silhouette's centre line
    # the download: an SVG with the five names, both angles and an opaque background
    path = diagram_file(page, tmp_path)
    assert path.suffix == ".svg"
    root = ET.parse(path).getroot()
    assert root.tag == SVG + "svg"
    texts = [t.text for t in root.iter(SVG + "text")]
    assert {"N", "L", "R", "V", "H"} <= set(texts) and any(t.startswith("θ = ") for t in texts) and any(t.startswith("α = ") for t in texts)
    first = next(iter(root.iter(SVG + "rect")))
    assert first.get("width") == root.get("viewBox").split()[2] and first.get("fill", "none") not in ("none", "transparent")
    # in English (the l key), in large text (bigger letters), and Phong: alpha between R and V
    page.keyboard.press("l")
    page.wait_for_timeout(100)
    assert "N and L" in box.locator("figcaption").text_content()
    size = lambda: float(box.locator("[data-label=N]").get_attribute("font-size"))
    normal = size()
    page.keyboard.press("g")
    page.wait_for_timeout(100)
    assert size() > normal
    page.keyboard.press("n")
    probe = click_pixel(page, 90, 100)
    alpha = float(re.search(r"([\d.]+)°", box.locator("[data-angle=alpha]").text_content()).group(1))
    RdotV = probe["lights"][0]["RdotV"]
    assert "R and V" in box.locator("figcaption").text_content()
    assert abs(alpha - math.degrees(math.acos(max(-1, min(1, RdotV))))) <= 1
    page.keyboard.press("Escape")
    page.wait_for_timeout(100)
    assert box.is_hidden()


COARSE = {"mesh": {"shape": "sphere", "detail": 1}, "shading": "vertex", "lights": [{"type": "point", "position": [2, 2, 3]}]}


def changed(a, b):
    return int((np.abs(a.astype(int) - b.astype(int)).max(-1) > 0).sum())


@pytest.mark.opens_page
def test_the_wireframe_through_the_key_the_switch_and_the_url(browser, page):
    page = open_with(browser, scene_hash(COARSE))
    off = pixels(page)
    page.keyboard.press("w")
    page.wait_for_timeout(100)
    assert hook(page, "ui")["wire"] is True
    on = pixels(page)
    mask = np.abs(on.astype(int) - off.astype(int)).max(-1) > 0
    assert mask.sum() > 500                                   # the edges
    covered = (off[..., 3] > 0).sum()
    assert mask.sum() < 0.6 * covered                         # lines, not a fill
    page.wait_for_function("location.hash.includes('wire=1')")
    page.keyboard.press("w")
    page.wait_for_timeout(100)
    assert np.array_equal(pixels(page), off)                 # off: exactly as before
    page.wait_for_function("!location.hash.includes('wire=')")
    # the drawer's switch, and what it shows
    drawer(page).check("#show-wire")
    assert page.is_checked("#show-wire")
    page.keyboard.press("Escape")                             # the drawer closed (open, it takes a column from the view: issue 18); the wire stays
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
    assert np.array_equal(pixels(page), on)
    # every view: split and terms differ with the wire on and off
    for key in ("2", "3"):
        page.keyboard.press(key)
        page.wait_for_timeout(100)
        with_wire = pixels(page)
        page.keyboard.press("w")
        page.wait_for_timeout(100)
        without = pixels(page)
        assert changed(with_wire, without) > 300, key
        page.keyboard.press("w")
        page.wait_for_timeout(100)
    # a link with wire=1 opens with it on
    url = page.evaluate("location.hash")
    assert "wire=1" in url
    page = open_with(browser, url[1:])
    assert hook(page, "ui")["wire"] is True and page.is_checked("#show-wire")


@pytest.mark.opens_page
def test_lesson_step_12_turns_the_wireframe_on(browser, page):
    page = open_with(browser, "step=11")
    assert hook(page, "ui")["wire"] is False
    next_step(page)
    page.wait_for_timeout(100)
    assert hook(page, "step") == 12 and hook(page, "ui")["wire"] is True
    assert page.is_checked("#show-wire")
    page.click("#lesson-prev")
    page.wait_for_timeout(100)
    assert hook(page, "ui")["wire"] is False


def test_the_w_key_is_in_the_help(page):
    page.keyboard.press("h")
    keys = page.locator("#shortcut-list kbd").all_text_contents()
    assert keys.count("w") == 1
    assert "spigoli" in page.locator("#shortcut-list").text_content()


def test_the_probe_keeps_its_point_of_the_object_when_the_drawer_opens_beside_the_view(page):
    """At 1280 wide the open drawer is a column of its own and the view narrows (issue 18): the probe
    stays, with its numbers, at the pixel where its point P of the object is drawn now, so that they
    stay in sight while the drawer's controls are used; a link copied then names the pixel of the
    view a fresh page opens; the drawer closed again, the probe is back at its pixel."""
    size = "[document.getElementById('view').width, document.getElementById('view').height]"
    w, h = page.evaluate(size)
    first = click_pixel(page, w // 2, h // 2)                 # the sphere's middle, facing the eye
    assert first is not None
    clicked = hook(page, "ui")["probe"]
    page.click("#drawer-button")
    page.wait_for_function(f"document.getElementById('view').width < {w}")
    page.wait_for_function(f"window.lightingExplorer.ui.probe !== {json.dumps(clicked)}")
    assert hook(page, "probe") == first                       # the same point's numbers
    moved = hook(page, "ui")["probe"]
    assert moved.split(",")[1] == clicked.split(",")[1]       # the view narrower, as high: the object's middle moved left
    assert int(moved.split(",")[0]) < int(clicked.split(",")[0])
    page.wait_for_function(f"location.hash.includes('probe={urllib.parse.quote(clicked)}')")   # the link: as a fresh page opens
    page.click("#drawer-button")                              # closed: back at the pixel clicked
    page.wait_for_function(f"window.lightingExplorer.ui.probe === {json.dumps(clicked)}")
    assert page.evaluate(size) == [w, h] and hook(page, "probe") == first
    # opened again, a click at the probe's pixel finds its point P: within the pixel's width on the
    # object (the pixel's centre is at most half its diagonal from P's image, on a surface facing the eye)
    page.click("#drawer-button")
    page.wait_for_function(f"window.lightingExplorer.ui.probe === {json.dumps(moved)}")
    camera = hook(page, "scene")["camera"]
    again = click_pixel(page, *map(int, moved.split(",")))
    P, P0 = np.array(again["P"]), np.array(first["P"])
    footprint = 2 * np.linalg.norm(P0 - camera["eye"]) * math.tan(math.radians(camera["fov_y"]) / 2) / h
    assert np.linalg.norm(P - P0) <= footprint


def saved_image(page, tmp_path, name):
    with page.expect_download() as d:
        drawer(page).click("#save-image")
    path = tmp_path / name
    d.value.save_as(path)
    return read_png(path)


BACKGROUND = [0.2, 0.35, 0.6]     # no channel at a rounding tie (x.5 of 255)


@pytest.mark.opens_page
def test_save_image_is_opaque_and_can_hold_the_overlays(browser, page, tmp_path):
    scene = {**SHINY, "image": {"background": BACKGROUND}}
    page = open_with(browser, scene_hash(scene))
    click_pixel(page, 340, 250)
    plain = saved_image(page, tmp_path, "plain.png")
    assert plain.shape == pixels(page).shape
    assert (plain[..., 3] == 255).all()
    expected = [int(255 * c + 0.5) for c in BACKGROUND]
    assert plain[2, 2, :3].tolist() == expected
    canvas = pixels(page)
    assert (canvas[2, 2, 3] == 0)                            # the canvas: alpha 0 there, as before
    surface = canvas[..., 3] == 255
    assert np.array_equal(plain[surface][:, :3], canvas[surface][:, :3])   # the picture itself untouched
    for name in ("L", "R", "H"):
        assert colour_count(plain, VECTOR_RGB[name], 12) < 10, name
    # with the option: the arrows' colours and their names are in the image
    drawer(page).check("#save-overlays")
    assert page.locator("label:has(#save-overlays)").text_content().strip() != ""
    slide = saved_image(page, tmp_path, "slide.png")
    assert slide.shape == plain.shape and (slide[..., 3] == 255).all()
    assert changed(slide, plain) > 200
    for name in ("L", "R", "H"):
        assert colour_count(slide, VECTOR_RGB[name], 12) > 20, name


def test_the_background_chosen_in_the_controls_shows_in_the_view(browser, page):
    """The canvas is cleared with alpha 0 where no surface is (the goldens' coverage), and the
    page showed its own black behind it: the background control changed nothing on screen. The
    view on screen shows the scene's background, as the saved image does."""
    open_all_groups(page)
    for i, c in enumerate(BACKGROUND):
        box = page.locator(f'input[data-path="image.background.{i}"][data-role="number"]')
        box.fill(str(c))
        box.press("Enter")
    page.keyboard.press("Escape")                       # the drawer closed: the view in sight
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
    assert hook(page, "scene")["image"]["background"] == BACKGROUND
    assert pixels(page)[2, 2, 3] == 0                   # no surface at the corner
    view = page.locator("#view").bounding_box()
    shot = np.asarray(Image.open(io.BytesIO(page.screenshot(clip=view))).convert("RGB"))
    expected = [int(255 * c + 0.5) for c in BACKGROUND]
    assert np.abs(shot[4, 4].astype(int) - expected).max() <= 1, (shot[4, 4].tolist(), expected)


@pytest.mark.opens_page
def test_save_image_with_overlays_in_the_lesson_holds_its_title(browser, page, tmp_path):
    page = open_with(browser, "step=12")
    drawer(page)
    plain = saved_image(page, tmp_path, "plain.png")
    assert (plain[..., 3] == 255).all()
    drawer(page).check("#save-overlays")
    slide = saved_image(page, tmp_path, "slide.png")
    assert (slide[..., 3] == 255).all()
    assert slide.shape[1] == plain.shape[1] and slide.shape[0] > plain.shape[0]   # a band above for the title
    band = slide[: slide.shape[0] - plain.shape[0]]
    assert (band[..., :3].max(-1) > 200).sum() > 100       # its words, light on the background
    assert changed(slide[slide.shape[0] - plain.shape[0]:], plain) > 50     # the panels' labels over the picture
