"""Small wording defects a walkthrough found: split-view labels in the page's words, the material
menu's star explained, the bench charts named for users (no build command), the spot's cutoff
labelled in the lecture's words. Each read from the page, in both languages."""
from conftest import drawer, open_all_groups


def test_split_labels_are_the_pages_words(browser, page):
    page.select_option("#view-mode", "split")
    page.select_option("#compare", "vertex-fragment")
    assert page.locator(".panel-label").all_text_contents() == ["per vertice (Gouraud)", "per fragment"]
    page.select_option("#compare", "flat-vertex")
    assert page.locator(".panel-label").all_text_contents() == ["piatta (una volta per triangolo)", "per vertice (Gouraud)"]
    drawer(page).select_option("#language", "en")
    assert page.locator(".panel-label").all_text_contents() == ["flat (once per triangle)", "per vertex (Gouraud)"]


def test_the_lecture_star_is_explained(browser, page):
    open_all_groups(page)
    starred = [t for t in page.locator("[data-path='material.preset'] option").all_text_contents() if "★" in t]
    assert starred
    note = page.locator(".star-note")
    assert note.is_visible() and note.text_content() == "★ = materiale della tabella della lezione"
    page.select_option("#language", "en")
    assert page.locator(".star-note").text_content() == "★ = a material of the lecture's table"


def test_the_bench_charts_are_named_for_users(browser, page):
    summary = page.locator("#bench-box summary")
    assert "build" not in summary.text_content() and "misurate" in summary.text_content()
    drawer(page).select_option("#language", "en")
    assert "build" not in summary.text_content() and "measured" in summary.text_content()


def test_the_spot_cutoff_is_labelled_in_the_lectures_words(browser, page):
    open_all_groups(page)
    page.select_option("[data-path='lights.0.type']", "spot")
    label = page.locator(".light[data-light='0'] [data-field='cutoff'] label").first
    assert label.is_visible()
    assert label.text_content().startswith("angolo di apertura dello spot (cutoff)")
    page.select_option("#language", "en")
    open_all_groups(page)
    assert page.locator(".light[data-light='0'] [data-field='cutoff'] label").first.text_content().startswith("spot cone angle (cutoff)")
