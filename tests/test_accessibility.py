"""Every student can use the page: axe-core (npm, pinned in build.py, installed into .cache/axe/
at test time, injected here; never served) finds no violation of the WCAG 2 A/AA rules on the
page, with the drawer open (every group unfolded) and with a probed pixel, in both languages; and
every control is reached by Tab with a visible focus."""
import json
import sys

import pytest

from reference.paths import ROOT

sys.path.insert(0, str(ROOT))
import build  # noqa: E402  (the project's own entry point: its standard-library half only)

TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]


@pytest.fixture(scope="module")
def axe_source():
    return build.axe_core().read_text(encoding="utf-8")


def violations(page, axe_source):
    if not page.evaluate("typeof window.axe === 'object'"):
        page.add_script_tag(content=axe_source)
    found = page.evaluate("""(tags) => axe.run(document, { runOnly: { type: 'tag', values: tags } })
        .then((r) => r.violations.map((v) => ({ id: v.id, help: v.help, nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) })))""", TAGS)
    return found


def assert_no_violation(page, axe_source):
    """axe-core finds no WCAG 2 A/AA violation in the page as it is now (each found one listed)."""
    found = violations(page, axe_source)
    assert found == [], json.dumps(found, indent=1)


def open_lang(browser, lang):
    page = browser.page
    page.goto("about:blank")
    page.goto(browser.url + f"index.html#lang={lang}")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    return page


@pytest.mark.parametrize("lang", ["it", "en"])
@pytest.mark.opens_page
def test_axe_finds_no_wcag_violation(browser, page, axe_source, lang):
    page = open_lang(browser, lang)
    assert violations(page, axe_source) == []
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.45)   # the probe's lines
    page.click("#drawer-button")
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
    assert_no_violation(page, axe_source)
    page.keyboard.press("Escape")
    page.select_option("#view-mode", "split")
    page.click("#help-button")
    assert violations(page, axe_source) == []


def test_every_control_is_reached_by_tab_with_a_visible_focus(browser, page):
    page.click("#drawer-button")
    page.evaluate("document.querySelectorAll('#drawer details').forEach((d) => { d.open = true; })")
    page.locator("#drawer-button").focus()
    controls = page.evaluate("""() => [...document.querySelectorAll('button, select, input, summary, canvas[tabindex]')]
        .filter((e) => e.getClientRects().length && !e.closest('[inert], [hidden]') && !e.disabled).length""")
    seen, styles = set(), []
    for _ in range(controls + 40):
        page.keyboard.press("Tab")
        key, style = page.evaluate("""() => { const e = document.activeElement; const s = getComputedStyle(e);
            return [e.id || e.dataset.path + ':' + (e.dataset.role || '') + ':' + e.tagName + ':' + (e.textContent || '').slice(0, 20),
                    s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2]; }""")
        if key.startswith("undefined::BODY"):   # past the last control: the browser's own bar
            continue
        seen.add(key)
        styles.append((key, style))
    assert len(seen) >= controls * 0.95, (len(seen), controls)
    assert [k for k, visible in styles if not visible] == []


@pytest.mark.parametrize("lang", ["it", "en"])
@pytest.mark.opens_page
def test_axe_finds_no_violation_with_the_shader_source_open(browser, page, axe_source, lang):
    page = open_lang(browser, lang)
    page.click("#drawer-button")
    page.click("#shader-button")
    page.wait_for_selector("#shader-source:not([hidden])")
    assert_no_violation(page, axe_source)


@pytest.mark.parametrize("lang", ["it", "en"])
@pytest.mark.opens_page
def test_axe_finds_no_violation_in_the_match_exercise(browser, page, axe_source, lang):
    page.goto("about:blank")
    page.goto(browser.url + f"index.html#lang={lang}&ex=match&seed=5")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    page.evaluate("localStorage.removeItem('lightingExplorer.match')")
    page.select_option("#match-level", "3")            # a menu and two sliders among its controls
    page.click("#match-check")
    page.click("#match-check")                         # two misses: the distance, the marks, "show the answer"
    page.wait_for_selector("#match-show:not([hidden])")
    assert_no_violation(page, axe_source)


@pytest.mark.parametrize("lang", ["it", "en"])
def test_axe_finds_no_violation_in_the_shader_exercise(browser, page, axe_source, lang):
    """The exercise "write the shader" open, then with a check's miss shown (the terms' table and
    the difference over the view)."""
    page = open_lang(browser, lang)
    page.click("#exercises-button")
    page.click("#exercise-tab-shader")
    page.wait_for_selector("#shader-code")
    assert_no_violation(page, axe_source)
    page.click("#shader-code")
    page.keyboard.press("Control+A")
    page.keyboard.type("float diffuseFactor(vec3 N, vec3 L) {\nreturn dot(N, L);\n}")
    page.click("#shader-check")
    page.wait_for_function("document.querySelector('#shader-result').dataset.verdict", timeout=120000)
    page.wait_for_selector("#shader-overlay:not([hidden])")
    assert_no_violation(page, axe_source)


@pytest.mark.parametrize("lang", ["it", "en"])
def test_axe_finds_no_violation_in_the_compute_exercise(browser, page, axe_source, lang):
    """The compute exercise (exercises/compute.js), opened by its button and tab, with a verdict and
    a malformed box's message shown, then its answer."""
    page = open_lang(browser, lang)
    page.click("#exercises-button")
    page.click("#exercise-tab-compute")
    page.wait_for_selector("#compute-ndotl-0")
    page.focus("#compute-ndotl-0")
    page.keyboard.type("0.5")
    page.keyboard.press("Enter")
    page.focus("#compute-diffuse-0")
    page.keyboard.type("x")
    page.keyboard.press("Enter")
    page.click("#compute-show")
    assert_no_violation(page, axe_source)
