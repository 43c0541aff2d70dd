"""The page opened from a folder or as one file (issue 20, part 1): web/index.html opened by
double-click (a file:// address, where the browser runs no module) says in one line, in the
reader's language, how to open it; `python3 build.py bundle` writes one self-contained HTML file
that works from file://, offline: the golden scenes drawn to the goldens' tolerance, the lesson
walked with PageDown, no console error.

The single file is not committed (about 2 MB, rewritten by every change of web/): the tests make
it afresh from the sources with the command itself, so what they hold is what the command writes."""
import json
import re

import pytest

from conftest import assert_matches_golden
from helpers import clicker_next
from reference.paths import LESSON_FILE, OUTPUT, WEB
from reference.scene import load_scene

import build

STEPS = json.loads(LESSON_FILE.read_text("utf-8"))["steps"]
WORDS = {lang: json.loads((WEB / "i18n" / f"{lang}.json").read_text("utf-8")) for lang in ("it", "en")}
READY = "window.lightingExplorer && window.lightingExplorer.ready"


def lesson_scene(name):
    scene = load_scene(WEB / "lesson" / name)
    scene.pop("name", None)
    return scene


def hook(page, name):
    return page.evaluate(f"JSON.parse(JSON.stringify(window.lightingExplorer.{name}))")


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    """The single file, written by `build.py bundle --out` from the sources now."""
    out = tmp_path_factory.mktemp("bundle") / "lighting-explorer.html"
    assert build.main(["bundle", "--out", str(out)]) in (0, None)
    assert out.is_file()
    return out


def test_index_html_says_the_file_note_from_the_word_files():
    """The one-line note of index.html's classic script is the word files' fileNote, as
    `build.py bundle` writes it there (run it after changing the words)."""
    from reference.tools.bundle import file_note_block
    html = (WEB / "index.html").read_text("utf-8")
    assert file_note_block() in html, "index.html's file note is stale: python3 build.py bundle"
    for lang in ("it", "en"):
        assert json.dumps(WORDS[lang]["fileNote"], ensure_ascii=False) in file_note_block()


@pytest.mark.parametrize("locale, lang", [("it-IT", "it"), ("en-GB", "en")])
def test_index_html_from_a_file_says_how_to_open_it(browser, locale, lang):
    context = browser.new_context(locale=locale, viewport={"width": 1280, "height": 720})
    try:
        page = context.new_page()
        page.goto((WEB / "index.html").as_uri())
        note = page.locator("#file-note")
        note.wait_for(state="visible", timeout=10000)
        assert note.inner_text().strip() == WORDS[lang]["fileNote"]
        assert "python3 build.py serve" in note.inner_text() and "python3 build.py bundle" in note.inner_text()
        lines = note.evaluate("(e) => { const r = document.createRange(); r.selectNodeContents(e); return r.getClientRects().length; }")
        assert lines == 1, lines                                 # one line at 1280 px
        # the page's own hash language wins over the browser's
        other = "en" if lang == "it" else "it"
        page.goto((WEB / "index.html").as_uri() + f"#lang={other}")
        page.reload()
        note.wait_for(state="visible", timeout=10000)
        assert note.inner_text().strip() == WORDS[other]["fileNote"]
    finally:
        context.close()


def test_bundle_is_one_file_that_fetches_nothing(bundle):
    html = bundle.read_text("utf-8")
    assert not re.search(r'<(?:script|link)[^>]+(?:src|href)="(?!data:)', html.replace('rel="preload" href="i18n/', "")), \
        "the single file names a file beside it"
    assert 'type="module" src=' not in html and "file-note-script" not in html


def test_bundle_from_a_file_draws_the_golden_scenes(browser, bundle):
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    browser.console_errors.clear()
    # the five in other engines, a mesh file beside its scene (read in the page's worker),
    # and a lesson step
    for name in ("scenes/all-terms.json", "scenes/shape-teapot.json", "scenes/spot-cutoff-25.json",
                 "scenes/attenuation-quadratic.json", "scenes/flat-teapot.json",
                 "scenes/vertex-coarse-sphere.json", "scenes/mesh-torus-obj.json", "lesson/10-attenuation.json"):
        page.goto("about:blank")
        page.goto(f"{bundle.as_uri()}?scene={name}")
        page.wait_for_function(READY, timeout=60000)
        assert hook(page, "error") is None, name
        assert_matches_golden(browser.pixels(), WEB / name, "bundle")
    assert browser.console_errors == []


def test_bundle_from_a_file_walks_the_lesson_with_page_down(browser, bundle):
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    browser.console_errors.clear()
    page.goto("about:blank")
    page.goto(bundle.as_uri() + "#step=1&lang=it")
    page.wait_for_function(READY, timeout=60000)
    assert hook(page, "error") is None and hook(page, "step") == 1
    assert STEPS[0]["title"]["it"] in page.locator("#lesson-title").inner_text()
    for i, step in enumerate(STEPS[1:], start=2):
        clicker_next(page)                       # a step's parts first
        assert hook(page, "step") == i
        assert hook(page, "scene") == lesson_scene(step["scene"])
    page.screenshot(path=str(OUTPUT / "screenshots" / "bundle-last-step.png"))
    # the pitfalls' scenes and the bench's charts come from the file too
    page.wait_for_function("[...document.querySelectorAll('#bench-charts img')].every((i) => i.complete)")
    charts = page.evaluate("[...document.querySelectorAll('#bench-charts img')].map((i) => i.naturalWidth)")
    assert charts and all(w > 0 for w in charts)
    page.click("#drawer-button")
    page.select_option("#pitfall", index=1)
    page.locator("#pitfall-line").wait_for(state="visible", timeout=30000)
    assert hook(page, "error") is None
    assert browser.console_errors == []
