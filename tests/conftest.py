"""Shared fixtures and helpers: the engines are started once per test session; one page fixture;
one golden-match assertion; the markers `browser` and `gl`, applied by fixture.

    python3 build.py test -m "not browser"     the quick loop: no Chromium
    python3 build.py test -m "not browser and not gl"
"""
import os
import sys
from pathlib import Path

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
MARKERS = {"browser": "draws in headless Chromium (the `browser` or `page` fixture)",
           "gl": "draws through EGL: the app's shaders or the reference's visibility (the `egl` or "
                 "`app_renderer` fixture; marked by hand where a build.py command does it)"}
MARKED_BY = {"browser": {"browser"}, "gl": {"egl", "app_renderer"}}


def pytest_configure(config):
    for name, what in MARKERS.items():
        config.addinivalue_line("markers", f"{name}: {what}")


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
        yield b


@pytest.fixture
def page(browser):
    """The explorer, fresh, at projector size (1280x720); no console error and no uncaught
    exception may happen in a test that uses it."""
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.console_errors.clear()
    assert browser.open() is None
    yield browser.page
    assert browser.console_errors == []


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
    for engine in ("app", "specialized", "browser", "controls"):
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
