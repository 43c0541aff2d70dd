"""The pitfall menu (defect 9): each pitfall opens the scene where it shows, in the split view
"pitfall | correct" (left with the pitfall's defines, right without), and says in both languages
how much it changes the picture on this device; the line's numbers are held to this test's own
measurement of the two halves read back from the canvas. "None" brings back what was there."""
from helpers import hook, open_at
import json
import re

import numpy as np
import pytest

from conftest import drawer
from reference.contract import CONTRACT, load_words
from reference.paths import WEB
from reference.scene import validate

# each pitfall with its words (web/i18n/<lang>.json: "pitfall.<key>", "pitfallExplain.<key>")
PITFALLS = {p["key"]: {**p, **{part: {lang: load_words(lang)[f"{prefix}.{p['key']}"] for lang in ("it", "en")}
                                for part, prefix in (("label", "pitfall"), ("explain", "pitfallExplain"))}}
            for p in CONTRACT["pitfalls"]}
LINE = "#pitfall-line"


def choose(page, key):
    drawer(page).select_option("#pitfall", key)
    if key:
        page.wait_for_function(f"document.querySelector('{LINE}').dataset.changed !== undefined", timeout=30000)


def halves(browser):
    """The left and right panels' pixels of the side-by-side split, and their per-pixel difference."""
    px = browser.pixels().astype(int)
    half = px.shape[1] // 2
    left, right = px[:, :half, :3], px[:, half:2 * half, :3]
    return left, right, np.abs(left - right).max(-1)


def numbers(text):
    """(share %, max /255) from the line, in either language's decimal mark."""
    m = re.search(r"([\d.,]+) % .*?(\d+)/255", text)
    return float(m.group(1).replace(",", ".")), int(m.group(2))


@pytest.mark.parametrize("key", PITFALLS)
def test_each_pitfall_has_a_valid_scene_file(key):
    raw = json.loads((WEB / "pitfalls" / f"{key}.json").read_text(encoding="utf-8"))
    _, errors = validate(raw)
    assert errors == []


def test_each_pitfall_opens_its_scene_split_and_measured_in_both_languages(browser, page):
    for key, spec in PITFALLS.items():
        drawer(page).select_option("#language", "it")
        choose(page, key)
        assert page.locator("#view-mode").input_value() == "split"
        assert page.locator("#compare").input_value() == "pitfall"
        assert page.locator("#compare option:checked").text_content() == "errore tipico | corretto"
        raw = json.loads((WEB / "pitfalls" / f"{key}.json").read_text(encoding="utf-8"))
        assert page.evaluate("window.lightingExplorer.scene.mesh.shape") == raw["mesh"]["shape"]
        assert page.locator(".panel-label").all_text_contents() == [f"con l'errore tipico: {spec['label']['it']}", "corretto"]
        # The drawer closed (its column narrowed the view): the page measures the view's new size again,
        # once the wider view is drawn (until then the panel's rect is still the narrow one measured).
        narrow = page.evaluate("String(window.lightingExplorer.panels[0].rect)")
        page.keyboard.press("Escape")
        page.wait_for_function(f"""() => {{ const r = window.lightingExplorer.panels[0].rect;
            return String(r) !== '{narrow}' && document.querySelector('{LINE}').dataset.total == r[2] * r[3]; }}""", timeout=30000)
        it = page.locator(LINE).text_content()
        assert it.startswith(spec["explain"]["it"] + " Su questo dispositivo "), it   # what and why, then the figures
        _, _, diff = halves(browser)
        changed = int(page.locator(LINE).get_attribute("data-changed"))
        assert changed == int((diff > 0).sum()), key
        if changed:
            assert "cambia il" in it and f"fino a {diff.max()}/255" in it
        else:
            assert "non cambia nessun pixel (differenza massima 0/255)" in it
        drawer(page).select_option("#language", "en")
        en = page.locator(LINE).text_content()
        assert en.startswith(spec["explain"]["en"] + " On this device "), en
        assert ("changes no pixel" in en) == (changed == 0)
        assert page.locator(".panel-label").all_text_contents() == [f"with the pitfall: {spec['label']['en']}", "correct"]


@pytest.mark.parametrize("key", ["no-gate", "uncapped"])
def test_a_pitfall_that_shows_differs_as_the_line_says(browser, page, key):
    choose(page, key)
    left, right, diff = halves(browser)
    assert (diff > 8).sum() > 100                       # the pitfall shows: the halves part
    share, worst = numbers(page.locator(LINE).text_content())
    assert worst == diff.max() > 8
    assert share == pytest.approx(100 * (diff > 0).mean(), abs=0.051)
    assert share > 0


def test_none_brings_back_the_scene_and_view(browser, page):
    before = page.evaluate("window.lightingExplorer.scene")
    px = browser.pixels()
    choose(page, "no-gate")
    choose(page, "uncapped")                            # one pitfall after another: still back to the first scene
    assert page.evaluate("window.lightingExplorer.scene") != before
    choose(page, "")
    assert page.evaluate("window.lightingExplorer.scene") == before
    assert page.locator("#view-mode").input_value() == "single"
    assert page.locator(LINE).is_hidden()
    page.click("#drawer-button")                        # the drawer closed, as at the start (open, it takes a column from the view: issue 18)
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
    assert np.array_equal(browser.pixels(), px)


def test_other_comparisons_draw_neither_half_with_the_pitfall(browser, page):
    choose(page, "no-gate")
    _, correct, _ = halves(browser)                     # the right half: the scene without the pitfall
    page.select_option("#compare", "phong-blinn")       # the scene is Phong: its left half is the same picture
    left, _, _ = halves(browser)
    assert np.array_equal(left, correct)
    text = page.locator(LINE).text_content()
    assert "nessuna delle due metà disegna l'errore tipico" in text
    assert page.locator(".panel-label").all_text_contents() == ["Phong", "Blinn-Phong"]
    page.select_option("#view-mode", "single")
    assert "disegnato in tutta la vista" in page.locator(LINE).text_content()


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
