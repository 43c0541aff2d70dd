"""The defects a lecturer's walkthrough at 1280x720 found, each through the page's own controls:
the clicker's black screen ("b", "."), Phong / Blinn-Phong moved to "n", the side-by-side split
that cropped the object, the pitfalls' explanation (one notice, leaving the lesson), the Italian
words for the methods, and what says that a term is off (the status line, the equation)."""
import base64
import json
import re

import numpy as np
import pytest

from conftest import SERVER, drawer, open_all_groups
from reference.contract import CONTRACT
from reference.paths import WEB

PITFALLS = {p["key"]: p for p in CONTRACT["pitfalls"]}


def hook(page, name):
    return page.evaluate(f"window.lightingExplorer.{name}")


def state(page):
    return json.loads(page.evaluate("JSON.stringify(window.lightingExplorer.scene)"))


def pixels(page):
    px = page.evaluate("window.lightingExplorer.readPixels()")
    return np.frombuffer(base64.b64decode(px["base64"]), np.uint8).reshape(px["height"], px["width"], 4).copy()


def open_at(page, hash_text):
    page.goto("about:blank")                  # a new document, not a hash change of the old one
    page.goto(SERVER["url"] + "index.html#" + hash_text)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")


def black(page):
    """Whether the black layer covers the page: the element at the view's centre and at a corner."""
    return page.evaluate("""() => {
      const at = (x, y) => { const e = document.elementFromPoint(x, y); return e && e.id === 'blackout'
        && getComputedStyle(e).backgroundColor === 'rgb(0, 0, 0)'; };
      return at(innerWidth / 2, innerHeight / 2) && at(2, 2) && at(innerWidth - 2, innerHeight - 2);
    }""")


def click_pixel(page, x, y):
    box = page.locator("#view").bounding_box()
    w, h = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    page.mouse.click(box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h)
    page.wait_for_timeout(100)
    return hook(page, "probe")


# ---------------------------------------------------------------------------------------------
# 1. The clicker's black screen; Phong / Blinn-Phong on "n"

@pytest.mark.parametrize("key", ["b", "."])
def test_b_and_dot_black_the_screen_and_the_same_key_brings_it_back(page, key):
    scene = state(page)
    assert not black(page)
    page.keyboard.press(key)
    assert black(page)
    assert state(page) == scene                       # no Phong <-> Blinn-Phong, nothing changed
    page.keyboard.press(key)
    assert not black(page)
    assert state(page) == scene


def test_while_black_a_key_only_brings_the_page_back(page):
    scene = state(page)
    page.keyboard.press("b")
    page.keyboard.press("s")                          # a shortcut: un-blanks, does not switch specular off
    assert not black(page)
    assert state(page) == scene
    page.keyboard.press("s")                          # now it is a shortcut again
    assert state(page)["terms"]["specular"] is False


def test_a_click_brings_the_page_back_without_probing(page):
    page.keyboard.press("b")
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)   # over the object
    page.wait_for_timeout(100)
    assert not black(page)
    assert hook(page, "probe") is None


@pytest.mark.opens_page
def test_black_screen_keeps_the_lesson_step(page):
    open_at(page, "step=2&lang=en")
    caption = page.locator("#lesson-caption").inner_text()
    page.keyboard.press("b")
    assert black(page)
    page.keyboard.press("PageDown")                   # the clicker's "next" un-blanks only
    assert not black(page)
    assert hook(page, "step") == 2
    assert page.locator("#lesson-caption").inner_text() == caption
    page.keyboard.press("PageDown")
    assert hook(page, "step") == 3


def test_n_switches_phong_and_blinn_phong(page):
    model = state(page)["specular_model"]
    page.keyboard.press("n")
    assert state(page)["specular_model"] == ({"phong": "blinn-phong", "blinn-phong": "phong"}[model])
    page.keyboard.press("n")
    assert state(page)["specular_model"] == model


def test_the_help_lists_the_new_keys_in_both_languages(page):
    page.keyboard.press("h")
    entries = lambda: dict(zip(page.locator("#shortcut-list dt").all_inner_texts(), page.locator("#shortcut-list dd").all_inner_texts()))
    it = entries()
    assert "Phong" in it["n"] and "b" not in it
    assert "nero" in it["b, ."]
    assert "lezione" in it["PageDown / PageUp"]
    assert it["clic sull'oggetto"] == "sonda il pixel"
    assert it["v"] == "per fragment / per vertice / piatta"
    page.keyboard.press("l")
    en = entries()
    assert "black" in en["b, ."] and "lesson step" in en["PageDown / PageUp"]
    assert en["click the object"] == "probe the pixel"


# ---------------------------------------------------------------------------------------------
# 2. The side-by-side split shows the whole object in each half

def covered_columns(px):
    cols = np.flatnonzero((px[:, :, 3] > 0).any(axis=0))
    return cols.min(), cols.max()


def test_side_by_side_shows_the_whole_torus_in_each_half(page):
    while state(page)["mesh"]["shape"] != "torus":
        page.keyboard.press("m")
    single = pixels(page)
    lo, hi = covered_columns(single)
    assert 0 < lo and hi < single.shape[1] - 1            # the single view frames it whole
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


# ---------------------------------------------------------------------------------------------
# 3. The pitfalls: what the mistake is and why; one notice; out of the lesson

def choose(page, key):
    drawer(page).select_option("#pitfall", key)
    page.wait_for_function("document.querySelector('#pitfall-line').dataset.changed !== undefined", timeout=30000)


def test_each_pitfall_line_says_what_and_why_before_the_figures(page):
    for lang in ("it", "en"):
        for key, spec in PITFALLS.items():
            choose(page, key)
            text = page.locator("#pitfall-line").inner_text()
            assert text.startswith(spec["explain"][lang]), (key, text)
            assert re.search(r"\d+/255", text[len(spec["explain"][lang]):]), (key, text)
        page.keyboard.press("l")


def test_explanations_are_sentences_in_each_language():
    for key, spec in PITFALLS.items():
        it, en = spec["explain"]["it"], spec["explain"]["en"]
        assert "perché" in it and "because" in en, key
        assert it != en and 40 < len(it) < 400 and 40 < len(en) < 400, key


def test_choosing_pitfalls_leaves_one_notice_never_a_pile(page):
    for key in PITFALLS:
        choose(page, key)
        page.wait_for_timeout(50)
    notices = page.locator("#messages .msg").all_inner_texts()
    assert len(notices) == 1, notices
    assert list(PITFALLS.values())[-1]["explain"]["it"] in notices[0]


@pytest.mark.opens_page
def test_choosing_a_pitfall_leaves_the_lesson(page):
    open_at(page, "step=3&lang=en")
    assert page.locator("#lesson-caption").is_visible()
    choose(page, "no-gate")
    assert hook(page, "step") is None
    assert not page.locator("#lesson-caption").is_visible()
    assert hook(page, "ui")["compare"] == "pitfall"


# ---------------------------------------------------------------------------------------------
# 4. The Italian words for the methods; the plots' light named

def test_italian_methods_in_the_compare_menu_and_the_speed_table(page):
    options = page.locator("#compare option").all_inner_texts()
    assert "per vertice | per fragment" in options
    assert "piatta | per vertice" in options and "piatta | per fragment" in options
    assert not [o for o in options if re.search(r"(^|\| )(vertex|fragment)\b", o)], options


@pytest.mark.opens_page
def test_italian_methods_in_the_measured_table(page):
    open_at(page, "step=12&lang=it")                  # the lesson's speed step, as tests/test_italian.py
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-button")
    page.click("#measure")
    page.wait_for_function("document.querySelectorAll('#speed-table th').length > 0", timeout=120000)
    heads = page.evaluate("[...document.querySelectorAll('#speed-table th')].map((e) => e.textContent)")
    assert "per vertice: ms" in heads and "per fragment: ms" in heads, heads
    assert not [h for h in heads if re.match(r"^(vertex|fragment) ms$", h)], heads


def test_the_plot_light_menu_has_a_translated_name(page):
    name = lambda: page.locator("#plot-light").get_attribute("aria-label")
    assert name() == "luce dei grafici"
    assert page.get_by_role("combobox", name="luce dei grafici").count() == 1
    page.keyboard.press("l")
    assert name() == "the plots' light"


# ---------------------------------------------------------------------------------------------
# 5. What says a term is off: the status line and the equation

def test_a_term_off_is_said_in_the_status_line_and_dimmed_in_the_equation(page):
    status = page.locator("#status")
    specular = page.locator('#equation [data-term="specular"]')
    assert "spenti" not in status.inner_text()
    assert "term-off" not in (specular.get_attribute("class") or "")
    page.keyboard.press("s")
    assert re.search(r"spenti: riflessione speculare$", status.inner_text()), status.inner_text()
    assert specular.get_attribute("class") == "term-off"
    assert page.locator('#equation [data-term="diffuse"]').get_attribute("class") is None
    assert float(page.evaluate("getComputedStyle(document.querySelector('#equation .term-off')).opacity")) < 1
    page.keyboard.press("a")
    assert status.inner_text().endswith("spenti: ambiente, riflessione speculare")
    assert page.locator('#equation [data-term="ambient"].term-off').count() == 2   # I_ga k_a and I_a k_a
    page.keyboard.press("l")
    assert status.inner_text().endswith("off: ambient, specular reflection")
    page.keyboard.press("a")
    page.keyboard.press("s")
    assert "off:" not in status.inner_text()
    assert page.locator("#equation .term-off").count() == 0


# ---------------------------------------------------------------------------------------------
# A second walkthrough (a lecturer new to the page, keys and clicks only)

@pytest.mark.opens_page
def test_a_light_turned_directional_still_lights_the_plane_and_stays_in_the_step(page):
    """Step 9 asks to change the light's type and compare: the directional light came in along
    the plane (D = (0, 0, -1)), leaving it black, and its type menu left the step's controls. A
    light whose type now uses a direction is aimed at the object from where it was."""
    open_at(page, "step=9")
    lit_point = pixels(page)[..., :3].astype(float)
    drawer(page)
    step_box = page.locator("#lesson-controls")
    step_box.locator('select[data-path="lights.0.type"]').select_option("directional")
    light = state(page)["lights"][0]
    assert light["type"] == "directional"
    position = np.array(light["position"], float)
    assert np.allclose(light["direction"], -position / np.linalg.norm(position), atol=1e-4)   # to the plane's centre
    page.keyboard.press("Escape")
    lit = pixels(page)
    covered = lit[..., 3] == 255
    assert lit[covered][:, :3].mean() > 0.5 * lit_point[covered].mean()      # lit, as under the bulb
    assert step_box.locator('select[data-path="lights.0.type"]').count() == 1  # still among the step's controls
    assert step_box.locator('[data-path="lights.0.position.0"]').count() >= 1


@pytest.mark.parametrize("step, says", [(6, ["Phong | Blinn-Phong"]), (12, ["per vertice (Gouraud) | per fragment"])])
@pytest.mark.opens_page
def test_the_status_line_names_both_halves_of_a_comparison(page, step, says):
    """In step 6 the status line said "Phong" over a Phong | Blinn-Phong split, in step 12 one
    shading over two: it names both halves, as their labels do, and one model again outside it."""
    open_at(page, f"step={step}")
    status = page.locator("#status").inner_text()
    for words in says:
        assert words in status, status
    page.select_option("#view-mode", "single")
    status = page.locator("#status").inner_text()
    assert " | " not in status, status


@pytest.mark.opens_page
def test_step_6_is_blinn_phong_in_its_equation_and_its_controls_all_act(page):
    """Step 6 is titled Blinn-Phong while its scene was Phong (the equation said (R·V)^n), and it
    offered the specular model's menu, which a Phong | Blinn-Phong split ignores; step 12 offered
    the shading's beside vertex | fragment. Each step's controls change its picture."""
    open_at(page, "step=6")
    assert state(page)["specular_model"] == "blinn-phong"
    equation = page.locator("#equation").inner_text()
    assert "\N{MATHEMATICAL ITALIC CAPITAL H}" in equation and "\N{MATHEMATICAL ITALIC CAPITAL R}" not in equation
    lesson = json.loads((WEB / "lesson" / "lesson.json").read_text(encoding="utf-8"))
    for n, s in enumerate(lesson["steps"], 1):
        forced = {"vertex-fragment": "shading", "flat-vertex": "shading", "flat-fragment": "shading",
                  "phong-blinn": "specular_model"}.get((s.get("ui") or {}).get("compare"))
        assert forced not in s["controls"], (n, forced)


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
