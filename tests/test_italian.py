"""Defect 16: in Italian the page shows Italian. Every visible text, option label and tooltip is
collected in Italian mode and in English mode, over the lesson's steps with every panel open; a
word that the two modes share is English left over, unless it is one of the few names used as
they are (the issue's list) or a word Italian shares with English (below, each with its reason)."""
import json
import re

import pytest

from conftest import open_all_groups

from reference.paths import WEB

# The names used as they are.
NAMES = {"Phong", "Blinn", "Gouraud", "vertex", "fragment", "shader", "RGB", "PNG", "WebGL"}
# Words Italian and English share here, and why each is allowed.
SHARED = {
    "Lambert",            # a name
    "italiano", "English",  # the language menu names each language in its own words
    "spot",               # the lecture's word: luci spot (faretti)
    "pixel", "link", "bit",  # Italian uses these words
    "camera",             # the lecture's "camera" (the virtual camera)
    "per",                # Italian "per" (per vertice, per fragment)
    "pow", "normalize",   # GLSL functions, named in the pitfalls' menu as code
    "min", "cos",         # the formula's functions
    "formula", "zero", "tennis",  # Italian words too (una formula, zero, palline da tennis)
    "GPU",                # an acronym, as RGB
    "OpenGL",             # a name, as WebGL (I_ga, OpenGL's global scene ambient)
    "mesh",               # Italian computer graphics says "la mesh" (params.json's own "file della mesh")
    "file",               # Italian says "il file" ("file della mesh", "il file della scena")
    "cutoff",             # the lecture's term, beside its Italian: "angolo di taglio dello spot (cutoff: ...)"
    "slide",              # Italian lecturers say "la slide" (the lecture's slide of materials, step 8)
    "Polished", "Brass",  # the slide's own row name, quoted as it is written there (step 8: «Polished Brass»)
    "all",                # Italian's elided "alla" before a vowel: «porta all'esploratore libero» (step 12)
    "half", "way",        # the lecture's term: il vettore «half-way» (H), as the slide writes it (both its halves)
    "diff", "spec",       # the lecture's subscripts, as its slides write them: I_diff = I_luce diff · k_materiale diff, I_spec
}

def texts(lesson_texts, lang):
    """Everything a person reads in `lang`, over the lesson's steps with every panel open."""
    bench = json.loads((WEB / "bench" / "bench.json").read_text())["machine"]["renderer_full"]
    out = []
    for seen in lesson_texts(lang):
        found = seen["plain"]
        for d in (seen["device"], bench):              # the devices' own names
            found = [t.replace(d, "") for t in found]
        out += found
    return out


def words(items):
    return {w.lower() for t in items for w in re.findall(r"[A-Za-zÀ-ÿ]{3,}", t)}


@pytest.fixture(scope="module")
def both(lesson_texts):
    return texts(lesson_texts, "it"), texts(lesson_texts, "en")


def test_italian_mode_shows_no_english(both):
    it, en = both
    allowed = {w.lower() for w in NAMES | SHARED}
    left = sorted((words(it) & words(en)) - allowed)
    where = {w: sorted({t for t in it if w in t.lower()})[:3] for w in left}
    assert not left, f"English in Italian mode: {left}; where: {where}"


def test_the_lecture_words_are_there(both):
    it, _ = both
    shown = " ".join(it)
    for w in ("direzionale", "posizionale", "faretto", "sfera", "piano", "cubo", "toro", "teiera"):
        assert w in shown, w


@pytest.fixture(scope="module")
def measured(browser):
    """'Measure here' run once in Italian at the lesson's speed step: the verdict and the table as
    a person reads them in Italian, then in English after the key `l` (the panel words its result
    again), and the table's column heads in Italian."""
    page = browser.page
    page.goto(browser.url + "index.html#step=12&lang=it")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":   # the drawer lies over the side column
        page.click("#drawer-button")
    page.click("#measure")
    page.wait_for_function("document.querySelectorAll('#speed-table th').length > 0", timeout=120000)
    device = page.evaluate("window.lightingExplorer.rendererName")
    read = lambda: [page.locator(s).inner_text().replace(device, "") for s in ("#speed-result", "#speed-table")]
    it, heads = read(), page.evaluate("[...document.querySelectorAll('#speed-table th')].map((e) => e.textContent)")
    page.keyboard.press("l")
    page.wait_for_function("window.lightingExplorer.ui.lang === 'en'")
    return {"it": it, "en": read(), "heads": heads}


def test_the_speed_verdict_is_in_italian(measured):
    """'Measure here' says its choice in the page's language (it said 'fragment at detail 4')."""
    it, en = measured["it"], measured["en"]
    allowed = {w.lower() for w in NAMES | SHARED}
    assert not (words(it) & words(en)) - allowed, ((words(it) & words(en)) - allowed, it)
    assert "dettaglio" in it[0]


def test_italian_methods_in_the_compare_menu_and_the_speed_table(page):
    options = page.locator("#compare option").all_inner_texts()
    assert "per vertice | per fragment" in options
    assert "piatta | per vertice" in options and "piatta | per fragment" in options
    assert not [o for o in options if re.search(r"(^|\| )(vertex|fragment)\b", o)], options


def test_italian_methods_in_the_measured_table(measured):
    heads = measured["heads"]
    assert "per vertice: ms" in heads and "per fragment: ms" in heads, heads
    assert not [h for h in heads if re.match(r"^(vertex|fragment) ms$", h)], heads


def test_the_plot_light_menu_has_a_translated_name(page):
    name = lambda: page.locator("#plot-light").get_attribute("aria-label")
    assert name() == "luce dei grafici"
    assert page.get_by_role("combobox", name="luce dei grafici").count() == 1
    page.keyboard.press("l")
    assert name() == "the plots' light"


def test_the_lecture_star_is_explained(browser, page):
    open_all_groups(page)
    starred = [t for t in page.locator("[data-path='material.preset'] option").all_text_contents() if "★" in t]
    assert starred
    note = page.locator(".star-note")
    assert note.is_visible() and note.text_content() == "★ = materiale della tabella della lezione"
    page.select_option("#language", "en")
    assert page.locator(".star-note").text_content() == "★ = a material of the lecture's table"


def test_the_spot_cutoff_is_labelled_in_the_lectures_words(browser, page):
    open_all_groups(page)
    page.select_option("[data-path='lights.0.type']", "spot")
    label = page.locator(".light[data-light='0'] [data-field='cutoff'] label").first
    assert label.is_visible()
    assert label.text_content().startswith("angolo di taglio (semi-apertura del cono)")   # the caption's word (issue 17)
    page.select_option("#language", "en")
    open_all_groups(page)
    assert page.locator(".light[data-light='0'] [data-field='cutoff'] label").first.text_content().startswith("cutoff angle (half-angle of the cone)")


def test_a_first_visit_follows_the_browsers_language_and_a_choice_or_a_link_wins(browser):
    """A student abroad: the first visit opens in the browser's language where the page has it; the
    language chosen on the top bar is kept for the next visit; a link's lang= still wins."""
    context = browser.new_context(locale="en-US")
    try:
        page = context.new_page()
        open_here = lambda address: (page.goto(browser.url + address),
                                     page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready"))
        open_here("index.html")
        assert page.evaluate("window.lightingExplorer.ui.lang") == "en"
        assert page.locator("#lesson-prev").text_content().endswith("previous")
        # the switch is on the top bar, in sight without opening the drawer
        switch = page.locator("header.top #language")
        assert switch.is_visible()
        switch.select_option("it")
        page.goto("about:blank")
        open_here("index.html")                              # the next visit: the chosen language
        assert page.evaluate("window.lightingExplorer.ui.lang") == "it"
        open_here("index.html#step=2&lang=en")             # a link's language wins over the choice
        assert page.evaluate("window.lightingExplorer.ui.lang") == "en"
    finally:
        context.close()
    other = browser.new_context(locale="de-DE")             # a language the page does not have: the lecture's
    try:
        page = other.new_page()
        page.goto(browser.url + "index.html")
        page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
        assert page.evaluate("window.lightingExplorer.ui.lang") == "it"
    finally:
        other.close()
