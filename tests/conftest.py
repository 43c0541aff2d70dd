"""Shared fixtures and helpers: the engines are started once per test session; one page fixture;
one golden-match assertion; the markers `browser` and `gl`, applied by fixture.

    python3 build.py test -m "not browser"     the quick loop: no Chromium
    python3 build.py test -m "not browser and not gl"
"""
import json
import os
import sys
from pathlib import Path
from urllib.parse import quote

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import pytest

from reference.paths import SCENES, WEB
from reference.tools.commands import scene_files

SCENE_FILES = scene_files()   # the golden scenes (web/scenes/), then the lesson's (web/lesson/)


def page_address(path):
    """What Browser.open takes for a scene file under web/: its name in web/scenes/, else its
    address from web/ (lesson/01-lambert.json)."""
    path = Path(path)
    return path.name if path.parent == SCENES else path.relative_to(WEB).as_posix()
FIGURES = {}   # (engine, scene) -> figures, for the summary at the end
SERVER = {}       # "url": where the session's browser finds web/ (the `browser` fixture sets it)
PAGE_LOADS = {}   # "session": the pages the session's browser loaded, for the summary at the end
MARKERS = {"browser": "draws in a browser: headless Chromium (the `browser` or `page` fixture; the `peer` fixture's "
                      "benchmark too, which also installs three.js with npm), Firefox or WebKit (the `xvfb` fixture)",
           "firefox": "draws in Firefox ESR under Xvfb (tests/test_engines.py; geckodriver built once by build.py test)",
           "webkit": "draws in WebKitGTK, Safari's engine, under Xvfb (tests/test_engines.py)",
           "gl": "draws through EGL: the app's shaders or the reference's visibility (the `egl` or "
                 "`app_renderer` fixture; marked by hand where a build.py command does it)"}
MARKED_BY = {"browser": {"browser", "peer", "xvfb"}, "gl": {"egl", "app_renderer"}}


def pytest_configure(config):
    for name, what in MARKERS.items():
        config.addinivalue_line("markers", f"{name}: {what}")
    config.addinivalue_line("markers", "opens_page: the `page` fixture leaves the loading to the test, "
                                       "which opens the address it needs (one page load, not two)")
    # build.py commands run as processes add their Browser's page loads here (reference/tools/browser.py)
    from reference.tools.browser import LOADS_FILE
    if not os.environ.get(LOADS_FILE):
        import tempfile
        os.environ[LOADS_FILE] = str(Path(tempfile.mkdtemp(prefix="page-loads-")) / "loads")


def pytest_collection_modifyitems(items):
    for item in items:
        used = set(getattr(item, "fixturenames", ()))
        for marker, fixtures in MARKED_BY.items():
            if used & fixtures:
                item.add_marker(marker)


# ---------------------------------------------------------------------------------------------
# Fixtures

@pytest.fixture(scope="session")
def egl():
    """The reference's EGL context (pyrender's), current."""
    from reference import visibility
    visibility.offscreen(8, 8)
    return visibility


@pytest.fixture(scope="session")
def app_renderer(egl):
    from reference.tools.egl_app import AppRenderer
    return AppRenderer()


@pytest.fixture(scope="session")
def browser():
    from reference.tools.browser import Browser
    from reference.tools.server import KEPT_BY_TESTS
    with Browser(SCENES, keep=KEPT_BY_TESTS) as b:
        SERVER["url"] = b.url
        yield b
    PAGE_LOADS["session"] = b.loads


@pytest.fixture(scope="session")
def xvfb():
    """The X display (":N") of an Xvfb started for the session and stopped at its end: Firefox and
    WebKitGTK draw WebGL2 only on one (tests/test_engines.py)."""
    from reference.tools.engines import Xvfb
    with Xvfb() as display:
        yield display


@pytest.fixture(scope="session")
def lesson_texts(browser):
    """lesson_texts(lang): what a person reads over every lesson step in `lang`, with every panel of
    the controls open, walked once for the session (tests/test_italian.py and tests/test_words.py
    read the same walk): [{step, plain, labelled, device}], `plain` the visible text, menu options,
    titles and alt texts outside formulas and code the page marks untranslatable (a link's key:
    <code translate="no">), `labelled` every visible text with the aria-labels
    too, and at step 1 the help (opened by its key) as well; `device` the renderer's own name."""
    from helpers import visible_texts
    walks = {}

    def walk(lang):
        if lang in walks:
            return walks[lang]
        page, out = browser.page, []
        page.set_viewport_size({"width": 1280, "height": 720})
        page.goto("about:blank")       # a new document: not the last test's, whatever it left open (the help)
        steps = len(json.loads((WEB / "lesson" / "lesson.json").read_text())["steps"])
        for step in range(1, steps + 1):
            page.goto(browser.url + f"index.html#step={step}&lang={lang}")
            page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
            open_all_groups(page)
            # under the open drawer, and the drawer's form for a lecturer's step: read, not clicked
            page.evaluate("document.querySelectorAll('#bench-box, #lesson-maker').forEach((d) => { d.open = true; })")
            # what `plain` leaves out as code is code: a literal of one word, never a sentence
            assert page.evaluate("[...document.querySelectorAll('[translate=no]')].every((e) => "
                                 "e.tagName === 'CODE' && !/\\s/.test(e.textContent.trim()))")
            plain = visible_texts(page, skip="script, math, code[translate=no]", attributes=("title", "alt"))
            if step == 1:
                page.keyboard.press("h")                 # the help, generated from the key table
                assert page.locator("#help").is_visible()
            labelled = visible_texts(page)
            if step == 1:
                page.click("#help-close")                # the help closed: the next step's controls in reach
            out.append({"step": step, "plain": plain, "labelled": labelled,
                        "device": page.evaluate("window.lightingExplorer.rendererName")})
        walks[lang] = out
        return out
    return walk


@pytest.fixture
def open_page(browser):
    """The page factory: open_page(address="", width=1280, height=720) loads index.html + address
    (a hash "#step=2&lang=en", or a query "?scene=scenes/x.json#lang=en") as a new document at that
    window size, waits until it has drawn and returns the page. No console error and no uncaught
    exception may happen in a test that uses it."""
    def open_(address="", width=1280, height=720):
        browser.page.set_viewport_size({"width": width, "height": height})
        browser.page.goto("about:blank")          # a new document, not a hash change of the old one
        browser.page.goto(browser.url + "index.html" + address)
        browser.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
        return browser.page
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.console_errors.clear()
    yield open_
    assert browser.console_errors == []


@pytest.fixture
def page(request, browser, open_page):
    """The explorer, fresh, at projector size (1280x720); no console error and no uncaught
    exception may happen in a test that uses it. A test marked `opens_page` gets the tab at that
    size without the explorer loaded, for it opens the address it needs itself (one load, not two)."""
    if request.node.get_closest_marker("opens_page") is None:
        assert open_page() is not None and browser.page.evaluate("window.lightingExplorer.error") is None
    return browser.page


@pytest.fixture
def kept_page(browser, open_page):
    """kept_page(address="", reset=None): the page as open_page(address) gives it, but a run of
    consecutive tests that ask for the same address shares one document (one page load): the next
    test gets it as the last one left it, after `reset` (a hash typed into the address bar: the
    page's own hashchange path, no reload) where one is given. For tests whose assertions do not
    depend on what an earlier test changed: they set every input they read, or only call the page's
    modules. Any other test in between makes the next one load afresh. No console error and no
    uncaught exception may happen in a test that uses it (open_page's check)."""
    def get(address="", reset=None):
        kept = SERVER.pop("kept_document", None)
        if kept == (address, browser.page.url.split("#")[0]) and \
                browser.page.evaluate("!!(window.lightingExplorer && window.lightingExplorer.ready)"):
            if reset:
                if browser.page.evaluate("location.hash") == reset:
                    browser.page.evaluate(SCENE_HASH, "#-")        # a hash the page ignores: the reset is a change
                browser.page.evaluate(SCENE_HASH, reset)
        else:
            open_page(address)
        assert browser.page.evaluate("window.lightingExplorer.error") is None
        SERVER["kept_document"] = (address, browser.page.url.split("#")[0])
        return browser.page
    yield get


SCENE_HASH = """(h) => new Promise((done) => {
  window.addEventListener("hashchange", () => setTimeout(done, 0), { once: true });   // after the page's own
  location.hash = h;
})"""


@pytest.fixture
def scene_page(browser):
    """scene_page(path) -> (h, w, 4) uint8: the page's canvas for the scene file at path, drawn at
    the scene's own size. The first scene of a run of tests that use this fixture is opened as a
    new document (index.html?scene=...); the next, in that same document, through the hash a pasted
    link gives (#s=<the file's own text>: the page's hashchange path, no reload), unless it names a
    mesh file (fetched beside the scene file, so opened as a new document again). Each test leaves
    that document as the scene's own: any other test in between makes the next one load afresh."""
    def draw(path):
        address = page_address(path)
        text = Path(path).read_text()
        reuse = SERVER.pop("scene_document", None) == browser.page.url.split("#")[0] and \
            "file" not in json.loads(text).get("mesh", {})
        if reuse:
            browser.page.evaluate(SCENE_HASH, "#s=" + quote(text, safe=""))
            assert browser.page.evaluate("window.lightingExplorer.error") is None
            actual = browser.pixels()
        else:
            actual = browser.render(address)
        SERVER["scene_document"] = browser.page.url.split("#")[0]
        return actual
    yield draw


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    if (yield).get_result().failed:
        SERVER.pop("kept_document", None)      # a failed test may have left the page anyhow


def pytest_runtest_teardown(item):
    for fixture, kept in (("scene_page", "scene_document"), ("kept_page", "kept_document")):
        if fixture not in getattr(item, "fixturenames", ()):
            SERVER.pop(kept, None)     # another test may have changed what the page shows


# ---------------------------------------------------------------------------------------------
# The golden match

def record(engine, scene, fig):
    FIGURES[(engine, scene)] = fig


def assert_matches_golden(actual, scene_path, engine):
    """Hold actual (h, w, 4) uint8 to the golden image and mask beside scene_path, within the
    golden tolerance (reference/tolerance.py). Records and prints the figures; on a failure
    writes actual, expected, mask and amplified difference images to output/failures/ and fails
    with the figures. Returns the figures."""
    from reference.tools.compare import compare, describe, golden_paths, write_failure
    from reference.tools.images import read_png
    name = Path(scene_path).stem
    golden, mask = (read_png(p) for p in golden_paths(scene_path))
    fig = compare(actual, golden, mask)
    record(engine, name, fig)
    print(f"{name} [{engine}]: {describe(fig)}")
    if not fig["ok"]:
        base = write_failure(name, engine, actual, golden, mask, fig)
        pytest.fail(f"{name} [{engine}]: {describe(fig)}; images in {base}.*.png")
    return fig


def pytest_terminal_summary(terminalreporter):
    from reference.tools.browser import LOADS_FILE
    loads = Path(os.environ[LOADS_FILE])
    lines = [line.split() for line in loads.read_text().splitlines()] if loads.exists() else []
    by_commands = sum(int(n) for pid, n in lines if int(pid) != os.getpid())
    if PAGE_LOADS or by_commands:
        terminalreporter.write_line(f"page loads: {PAGE_LOADS.get('session', 0)} by the tests' browser, "
                                    f"{by_commands} by build.py commands")
    for engine in ("app", "specialized", "browser", "controls", "firefox", "webkit"):
        figs = {s: f for (e, s), f in FIGURES.items() if e == engine and "max_error" in f}
        if not figs:
            continue
        worst_max = max(figs, key=lambda s: (figs[s]["max_error"], -figs[s]["share_within"]))
        worst_share = min(figs, key=lambda s: figs[s]["share_within"])
        worst_iou = min(figs, key=lambda s: figs[s]["iou"])
        terminalreporter.write_line(
            f"{engine}: {len(figs)} scenes; worst max error {figs[worst_max]['max_error']}/255 ({worst_max}); "
            f"lowest share within 1/255 {100 * figs[worst_share]['share_within']:.3f}% ({worst_share}); "
            f"lowest IoU {100 * figs[worst_iou]['iou']:.3f}% ({worst_iou})")


# ---------------------------------------------------------------------------------------------
# The page's controls, reached as a user reaches them

def drawer(page):
    """The page with its controls' drawer open (through its button), for a control in it."""
    if page.get_attribute("#drawer-button", "aria-expanded") != "true":
        page.click("#drawer-button")
        page.wait_for_function("document.getAnimations().every((a) => a.playState === 'finished')")
    return page


def open_all_groups(page):
    drawer(page)
    while page.locator("#controls details:not([open]) > summary").count():
        page.locator("#controls details:not([open]) > summary").first.click()
