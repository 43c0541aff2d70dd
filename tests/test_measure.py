"""'Measure here' (defect 17) and the big mesh build: the measurement runs one point per task, shows
its progress, leaves the page answering (animation frames keep coming, keys work) and can be
cancelled by its button or Esc, with nothing applied; a large mesh says it is being built before
the page blocks on it; the frame-time line says "idle" instead of "0 frames/s". Through the page's
own buttons and keys; no time is asserted."""
from conftest import drawer, open_all_groups
from reference.contract import CONTRACT

BUSY = "#measure-busy"
PROGRESS = "#measure-progress"

# Counts animation frames and records the progress bar's value at each, from now on.
WATCH = """() => {
  window.__frames = 0; window.__values = [];
  const p = document.querySelector('#measure-progress');
  const tick = () => { window.__frames++; if (!p.closest('[hidden]')) window.__values.push(p.value); requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
}"""


def side_column(page):
    """The side column in reach (the drawer lies over it)."""
    if page.get_attribute("#drawer-button", "aria-expanded") == "true":
        page.click("#drawer-button")


def wait_progress(page, at_least):
    page.wait_for_function(f"document.querySelector('{PROGRESS}').value >= {at_least}", timeout=60000)


def test_measure_shows_progress_answers_keys_and_ends_with_the_table(browser, page):
    side_column(page)
    details = CONTRACT["shapes"][page.evaluate("window.lightingExplorer.scene.mesh.shape")]["study_details"]
    page.evaluate(WATCH)
    page.click("#measure")
    assert page.locator(BUSY).is_visible()
    assert page.locator(PROGRESS).get_attribute("max") == str(len(CONTRACT["shading_methods"]) * len(details))
    wait_progress(page, 2)
    frames = page.evaluate("window.__frames")
    handles = page.locator("#show-handles").is_checked()
    page.keyboard.press("k")                           # a shortcut, answered while measuring
    assert page.evaluate("window.lightingExplorer.ui.handles") != handles
    wait_progress(page, 4)
    assert page.locator(BUSY).is_visible()             # still measuring
    assert page.evaluate("window.__frames") > frames   # frames kept coming meanwhile
    assert "misura" in page.locator("#measure-step").text_content()
    page.wait_for_selector(BUSY, state="hidden", timeout=120000)
    values = page.evaluate("window.__values")
    assert len(set(values)) > 3 and values == sorted(values)   # it advanced, never back
    assert page.locator("#speed-table tr").count() == 1 + len(details)
    assert page.locator("#speed-result").text_content().startswith("scelto: ")
    assert page.evaluate("window.lightingExplorer.speed")["points"]


def test_cancel_by_button_or_escape_applies_nothing(browser, page):
    side_column(page)
    scene = page.evaluate("window.lightingExplorer.scene")
    page.click("#auto")
    wait_progress(page, 1)
    page.click("#measure-cancel")
    page.wait_for_selector(BUSY, state="hidden", timeout=60000)
    assert page.locator("#speed-result").text_content() == "misura annullata: nessun risultato applicato"
    assert page.evaluate("window.lightingExplorer.auto") is None
    assert page.evaluate("window.lightingExplorer.speed") is None
    assert page.locator("#speed-table tr").count() == 0
    assert page.evaluate("window.lightingExplorer.scene") == scene
    page.click("#measure")
    wait_progress(page, 1)
    page.keyboard.press("Escape")
    page.wait_for_selector(BUSY, state="hidden", timeout=60000)
    assert "annullata" in page.locator("#speed-result").text_content()
    assert page.evaluate("window.lightingExplorer.speed") is None
    assert not page.locator("#measure").is_disabled()


def test_the_hook_measure_returns_a_promise_of_the_choice(browser, page):
    chosen = page.evaluate("window.lightingExplorer.measure()")   # awaited by the harness
    assert chosen["best"]["meets"] and chosen["best"]["shading"] in CONTRACT["shading_methods"]
    assert page.locator("#speed-table tr").count() > 1


def test_a_large_mesh_says_it_is_being_built_first(browser, page):
    open_all_groups(page)
    page.evaluate("""() => { window.__status = [];
      new MutationObserver(() => window.__status.push(document.querySelector('#status').textContent))
        .observe(document.querySelector('#status'), { childList: true, characterData: true, subtree: true }); }""")
    page.select_option("[data-path='mesh.shape']", "sphere")
    box = page.locator("[data-path='mesh.detail'][data-role='number']")
    box.fill("7")
    box.press("Enter")
    page.wait_for_function("window.lightingExplorer.mesh && window.lightingExplorer.mesh.faces.length === 3 * 20 * 4 ** 7", timeout=60000)
    page.wait_for_function("!document.querySelector('#status').textContent.includes('costruzione')")
    seen = page.evaluate("window.__status")
    assert "costruzione della mesh…" in seen, seen
    assert seen[-1] != "costruzione della mesh…"


def test_the_frame_time_says_idle_when_nothing_is_drawn(browser, page):
    drawer(page)
    page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fermo')", timeout=10000)
    text = page.locator("#frame-time").text_content()
    assert "fotogrammi/s" not in text and " ms" in text, text
    page.keyboard.press("a")                            # a change: a frame drawn
    page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fotogrammi/s')")
    assert " 0 fotogrammi/s" not in page.locator("#frame-time").text_content()
    page.select_option("#language", "en")
    page.wait_for_function("document.querySelector('#frame-time').textContent.includes('idle')", timeout=10000)


def test_the_bench_charts_are_named_for_users(browser, page):
    summary = page.locator("#bench-box summary")
    assert "build" not in summary.text_content() and "misurate" in summary.text_content()
    drawer(page).select_option("#language", "en")
    assert "build" not in summary.text_content() and "measured" in summary.text_content()
