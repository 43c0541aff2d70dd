"""Defects of the trial class (issue 8), each through the page's real controls: the status line,
number boxes, the light's fields, the tennis-balls figure."""
import pytest

from conftest import open_all_groups

from reference.paths import SCENES


def open_en(browser, scene="all-terms.json", extra=""):
    browser.console_errors.clear()
    assert browser.open(f"{scene}#lang=en{extra}") is None
    page = browser.page
    open_all_groups(page)
    return page


def status(page):
    return page.locator("#status").inner_text()


def test_status_line_follows_the_state(browser, page):
    """Defect 3: it said 'sphere, fragment, blinn-phong' while a teapot was drawn per vertex."""
    page = open_en(browser)
    assert status(page).startswith("sphere, shading per fragment")
    page.select_option('select[data-path="mesh.shape"]', "teapot")
    page.select_option('select[data-path="shading"]', "vertex")
    page.select_option('select[data-path="specular_model"]', "phong")
    page.select_option('select[data-path="lights.0.type"]', "spot")
    page.wait_for_function("document.querySelector('#status').textContent.startsWith('teapot')")
    assert status(page) == "teapot, shading per vertex (Gouraud), Phong; lights: spot"
    page.select_option("#language", "it")
    page.wait_for_function("document.querySelector('#status').textContent.startsWith('teiera')")
    assert status(page) == "teiera, ombreggiatura per vertice (Gouraud), Phong; luci: spot (faretto)"


def box(page, key):
    return page.locator(f'[data-path="{key}"][data-role="number"]')


def not_cut(locator):
    return locator.evaluate("e => e.scrollWidth <= e.clientWidth")


@pytest.mark.parametrize("large", [False, True])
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


@pytest.mark.parametrize("tilt", [0, 45, 90])
def test_the_tennis_patch_stays_in_its_figure_and_the_tilt_shows_its_angle(browser, page, tilt):
    """Defect 8: at a steep tilt the patch ran out of the figure over its caption."""
    page = open_en(browser)
    page.locator("#tennis-tilt").fill(str(tilt))
    assert page.locator("#tennis-tilt-value").inner_text() == f"{tilt}°"
    fig = page.locator("#tennis-figure svg")
    inside = fig.evaluate("""svg => {
        const box = svg.viewBox.baseVal, caption = svg.querySelector('text').getBBox();
        return [...svg.querySelectorAll('line.patch, circle, line.ray')].every((e) => {
          const b = e.getBBox();
          return b.x >= box.x && b.y >= box.y && b.x + b.width <= box.x + box.width
            && b.y + b.height <= caption.y;
        });
    }""")
    assert inside
    assert f"θ = {tilt}°" in fig.locator("text").text_content()
