"""The drawer's controls show what is in use, through the page's own controls: every digit of a
number box's value (normal and large text), a clamped box saying so, a light showing the fields its
type uses, a colour swatch showing its colour, each colour channel's name beside its own box, and
the view-and-camera group showing the real drawing size and a short renderer name."""
import json
import re

import pytest

from conftest import drawer, open_all_groups
from helpers import open_at, open_en, state
from reference.paths import WEB



@pytest.mark.opens_page
def test_a_colour_swatch_shows_the_colour_itself(page):
    """The swatch showed the hue at full intensity: white for a black background, pure red for
    (0.3, 0, 0). It shows the colour in use, and picking one sets exactly that colour."""
    open_at(page, "s=%7B%7D&lang=en")
    drawer(page)
    page.locator("#controls details:has([data-path='image.background.0']) > summary").first.click()
    swatch = page.locator('input[type=color][data-path="image.background"]')
    assert swatch.input_value() == "#000000"
    box = page.locator('input[data-path="image.background.0"][data-role="number"]')
    box.fill("0.3")
    box.press("Enter")
    assert swatch.input_value() == "#4d0000"
    swatch.evaluate("(e) => { e.value = '#336699'; e.dispatchEvent(new Event('input', { bubbles: true })); }")   # a colour picked
    assert state(page)["image"]["background"] == pytest.approx([0x33 / 255, 0x66 / 255, 0x99 / 255])


@pytest.mark.parametrize("large", [False, True])
@pytest.mark.opens_page
def test_each_colour_channel_name_sits_beside_its_own_box(page, large):
    """"r [0] g / [0] b [0]": the row wrapped between a channel's name and its box, so that g
    seemed to name b's box. A name and its box stay together, in large text too."""
    open_at(page, "s=%7B%7D&lang=it" + ("&large=1" if large else ""))
    open_all_groups(page)
    for key in ("material.diffuse", "image.background", "lights.0.diffuse"):
        for i, channel in enumerate("rgb"):
            box = page.locator(f'input[data-path="{key}.{i}"][data-role="number"]')
            name = box.locator("xpath=preceding-sibling::span[1]")
            assert name.inner_text() == channel
            a, b = name.bounding_box(), box.bounding_box()
            assert abs((a["y"] + a["height"] / 2) - (b["y"] + b["height"] / 2)) <= 4, (key, channel, a, b)
            assert a["x"] + a["width"] <= b["x"] + 1, (key, channel, a, b)


def box(page, key):
    return page.locator(f'[data-path="{key}"][data-role="number"]')


def not_cut(locator):
    return locator.evaluate("e => e.scrollWidth <= e.clientWidth")


@pytest.mark.parametrize("large", [False, True])
@pytest.mark.opens_page
def test_number_boxes_show_every_digit_of_the_value_in_use(browser, page, large):
    """Defect 4: Gold's 0.60648 showed '0.60'; in large text Ruby's 0.04136 showed '0.0'."""
    page = open_en(browser, extra="&large=1" if large else "")
    page.select_option('select[data-path="material.preset"]', "Gold")
    assert box(page, "material.diffuse.1").input_value() == "0.60648"
    assert not_cut(box(page, "material.diffuse.1"))
    page.select_option('select[data-path="material.preset"]', "Ruby")
    assert box(page, "material.diffuse.1").input_value() == "0.04136"
    assert box(page, "material.specular.0").input_value() == "0.727811"
    for key in ("material.diffuse.1", "material.specular.0", "material.shininess"):
        assert not_cut(box(page, key)), key


@pytest.mark.opens_page
def test_a_clamped_number_box_shows_what_is_used_and_says_so(browser, page):
    """Defect 4: 1e6 stayed in the box while 10000 was used; -3 while 0 was."""
    page = open_en(browser)
    shininess = box(page, "material.shininess")
    shininess.fill("1e6")
    shininess.press("Enter")                          # the focus stays in the box
    assert page.evaluate("window.lightingExplorer.scene.material.shininess") == 10000
    assert shininess.input_value() == "10000"
    assert "clamped" in shininess.get_attribute("class")
    assert "1000000 is out of range: 10000 is used (allowed: 0 to 10000)" in page.evaluate("window.lightingExplorer.messages")
    shininess.fill("-3")
    shininess.press("Enter")
    assert shininess.input_value() == "0"
    assert page.evaluate("window.lightingExplorer.scene.material.shininess") == 0
    shininess.fill("12.5")
    shininess.press("Enter")
    assert shininess.input_value() == "12.5" and "clamped" not in shininess.get_attribute("class")


def visible_fields(page):
    return page.locator('.light[data-light="0"] > [data-field]').evaluate_all(
        "es => es.filter((e) => e.checkVisibility()).map((e) => e.dataset.field)")


@pytest.mark.opens_page
def test_a_light_shows_what_its_type_uses(browser, page):
    """Defect 11: attenuation's boxes said x/y/z, and every field showed for every type."""
    page = open_en(browser, "light-point.json")
    axes = page.locator('.light[data-light="0"] [data-field="attenuation"] .axis').all_inner_texts()
    assert axes == ["c1", "c2", "c3"]
    assert visible_fields(page) == ["type", "position", "ambient", "diffuse", "specular", "attenuation"]
    page.select_option('select[data-path="lights.0.type"]', "directional")
    assert visible_fields(page) == ["type", "direction", "ambient", "diffuse", "specular"]
    unused = page.locator('.light[data-light="0"] details.unused')
    assert unused.locator("summary").inner_text() == "not used by a light of type directional"
    page.select_option('select[data-path="lights.0.type"]', "spot")
    assert visible_fields(page) == ["type", "position", "direction", "ambient", "diffuse", "specular",
                                    "attenuation", "cutoff", "exponent"]
    assert not unused.is_visible()


def open_drawer(page):
    if page.get_attribute("#drawer-button", "aria-expanded") != "true":
        page.click("#drawer-button")
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")


def test_view_and_camera_shows_the_real_drawing_size_and_a_short_renderer_name(browser, page):
    open_drawer(page)
    text = page.locator("#controls .group-view #drawing-size").text_content()
    w, h = page.evaluate("[document.querySelector('#view').width, document.querySelector('#view').height]")
    assert f"{w}×{h}" in text and "256×256" in text and (w, h) != (256, 256)
    frame = page.locator("#frame-time").text_content()
    name = re.search(r"\(\d+×, (.*)\)$", frame).group(1)                 # "(1×, <the device>)" at the end
    assert frame.count("(") == frame.count(")") and "0x" not in name and len(name) < 40, frame
    assert name == "SwiftShader Device (Subzero)", frame


def test_symbols_read_as_the_lecture_writes_them_and_attenuation_names_each_c_once(page):
    """Issue 18: the panel showed "k_a", "I_s" raw, and the attenuation's label repeated
    "(c1, c2, c3)" on each of c1, c2, c3."""
    open_all_groups(page)
    symbols = page.locator("#controls .symbol")
    assert symbols.count() >= 8
    raw = [t for t in symbols.all_text_contents() if "_" in t]
    assert raw == []                                              # k with a subscript a, not k_a
    ka = page.locator('#controls [data-field], #controls .ctl').filter(has=page.locator('[data-path="material.ambient"]')).first
    assert ka.locator(".symbol sub").all_text_contents() == ["a"]
    page.select_option('#controls select[data-path="lights.0.type"]', "point")
    att = page.locator('.light[data-light="0"] [data-field="attenuation"]')
    text = att.inner_text()
    for c in ("c1", "c2", "c3"):
        assert text.count(c) == 1, text                           # each named once, by its own boxes
    names = att.locator('input[data-role="number"]').evaluate_all("es => es.map((e) => e.getAttribute('aria-label'))")
    assert [sum(n.count(c) for c in ("c1", "c2", "c3")) for n in names] == [1, 1, 1], names
    assert att.locator(".axis sub").all_text_contents() == ["1", "2", "3"]


def test_a_material_of_the_table_is_named_on_the_status_line_in_both_languages(page):
    """Issue 18, the lecturer's trial: "which material is this?" The material picked from the table
    is named under the view, in the page's language."""
    words = {lang: json.loads((WEB / "i18n" / f"{lang}.json").read_text()) for lang in ("it", "en")}
    open_all_groups(page)
    menu = page.locator('#controls select[data-path="material.preset"]')
    name = menu.evaluate("s => [...s.options].map((o) => o.value).find((v) => v)")
    assert words["it"][f"material.{name}"] not in page.locator("#status").inner_text()
    menu.select_option(name)
    assert words["it"][f"material.{name}"] in page.locator("#status").inner_text()
    page.select_option("#language", "en")
    assert words["en"][f"material.{name}"] in page.locator("#status").inner_text()
