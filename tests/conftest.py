"""Shared fixtures: the engines are started once per test session."""
import os
import sys
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import pytest

from reference.paths import SCENES

SCENE_FILES = sorted(SCENES.glob("*.json"))
FIGURES = {}   # (engine, scene) -> figures, for the summary at the end


@pytest.fixture(scope="session")
def app_renderer():
    from reference.tools.egl_app import AppRenderer
    return AppRenderer()


@pytest.fixture(scope="session")
def browser():
    from reference.tools.browser import Browser
    with Browser(SCENES) as b:
        yield b


def record(engine, scene, fig):
    FIGURES[(engine, scene)] = fig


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
