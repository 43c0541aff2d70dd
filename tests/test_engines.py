"""The page in Firefox ESR and in WebKitGTK (Safari's engine), as in Chromium: every golden scene
to the golden tolerance, the lesson's walk with PageDown, controls that read, the renderer named
honestly; no console error in either (reference/tools/engines.py: Selenium under Xvfb).

One page load per engine for the golden scenes: the next scene arrives through the hash a pasted
link gives (#s=<the file's text>), as tests/test_goldens.py does in Chromium."""
import io
import json
from pathlib import Path
from urllib.parse import quote

import numpy as np
import pytest

from conftest import SCENE_FILES, assert_matches_golden, page_address
from reference.paths import LESSON_FILE, OUTPUT

STEPS = json.loads(LESSON_FILE.read_text("utf-8"))["steps"]
ENGINES = ("firefox", "webkit")


def per_engine(values=(None,), ids=None):
    """pytest params (engine, value) for each engine, marked with the engine's marker."""
    return [pytest.param(e, v, marks=getattr(pytest.mark, e), id=e + (f"-{i}" if ids else ""))
            for e in ENGINES for v, i in zip(values, ids or [None] * len(values))]


@pytest.fixture(scope="module")
def engines(xvfb):
    """engines(name) -> EnginePage, started once per module and engine, closed at its end."""
    from reference.tools.engines import EnginePage
    started = {}

    def get(name):
        if name not in started:               # both kept open: the tests come engine by engine, test by test
            started[name] = EnginePage(name, xvfb).__enter__()
        return started[name]
    yield get
    for page in started.values():
        page.__exit__(None, None, None)


SCENE_DOCUMENT = {}   # engine -> True while its page shows the last golden scene it drew


@pytest.mark.parametrize("engine, path", per_engine(SCENE_FILES, [p.stem for p in SCENE_FILES]))
def test_engine_matches_golden(engines, engine, path):
    page = engines(engine)
    text = Path(path).read_text()
    if SCENE_DOCUMENT.get(engine) and "file" not in json.loads(text).get("mesh", {}):
        page.set_hash("#s=" + quote(text, safe=""))
    else:                                  # the first, or a scene with a mesh file beside it
        address = page_address(path)
        assert page.open(f"?scene={address}" if "/" in address else f"?scene=scenes/{address}") is None
    SCENE_DOCUMENT[engine] = True
    assert page.hook("error") is None
    actual = page.pixels()
    assert page.errors() == []
    assert_matches_golden(actual, path, engine)


@pytest.mark.parametrize("engine, _", per_engine())
def test_pagedown_walks_the_whole_lesson(engines, engine, _):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys
    page = engines(engine)
    SCENE_DOCUMENT.pop(engine, None)
    assert page.open() is None
    for n in range(1, len(STEPS) + 1):
        page.wait(f"window.lightingExplorer.step === {n} && location.href.includes('step={n}')", timeout=30)
        assert page.hook("scene")["mesh"]["shape"] == json.loads((LESSON_FILE.parent / STEPS[n - 1]["scene"])
                                                                 .read_text())["mesh"]["shape"]
        assert page.js("return document.querySelector('#lesson-title').textContent").startswith(f"{n}. ")
        if n == len(STEPS):
            break
        for _press in range(20):       # a step's parts first (its questions and answers), then the next step
            ActionChains(page.driver).send_keys(Keys.PAGE_DOWN).perform()
            if page.hook("step") != n:
                break
    assert page.hook("step") == len(STEPS)
    assert page.hook("error") is None
    assert page.errors() == []


def shown(page):
    """The page as the last test left it (any step or scene: one page load fewer), else opened."""
    if not page.js("return !!(window.lightingExplorer && window.lightingExplorer.ready)"):
        assert page.open() is None
    return page


def luminance(rgb):
    c = np.asarray(rgb[:3], float) / 255
    c = np.where(c <= 0.03928, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def contrast(a, b):
    la, lb = sorted((luminance(a), luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


@pytest.mark.parametrize("engine, _", per_engine())
def test_a_select_reads_in_every_engine(engines, engine, _):
    """The view's select as the engine draws it: its text against its background >= 4.5:1 (WCAG
    AA), in the pixels (WebKit drew its native box light grey on white whatever the page said)
    and in the computed colours; the page declares its colour scheme."""
    from PIL import Image
    page = shown(engines(engine))
    # the window's screenshot, cut to the select (WebKit's element screenshot comes back black)
    x, y, w, h = page.js("""const r = document.querySelector('#view-mode').getBoundingClientRect(), d = devicePixelRatio;
        return [r.x, r.y, r.width, r.height].map((v) => Math.round(v * d));""")
    window = np.asarray(Image.open(io.BytesIO(page.driver.get_screenshot_as_png())).convert("RGB"))
    shot = window[y:y + h, x:x + w]
    text_part = shot[3:-3, 3:int(shot.shape[1] * 0.6)].reshape(-1, 3)      # the option's name, not the arrow
    colours, counts = np.unique(text_part, axis=0, return_counts=True)
    background = colours[counts.argmax()]
    ink = max(colours, key=lambda c: contrast(c, background))
    (OUTPUT / "screenshots").mkdir(parents=True, exist_ok=True)
    Image.fromarray(shot).save(OUTPUT / "screenshots" / f"select-{engine}.png")
    Image.fromarray(window).save(OUTPUT / "screenshots" / f"engine-{engine}.png")     # to look at
    assert contrast(ink, background) >= 4.5, (engine, background, ink)
    assert page.js("return getComputedStyle(document.documentElement).colorScheme") == "dark"
    style = page.js("const s = getComputedStyle(document.querySelector('#view-mode')); return [s.color, s.backgroundColor]")
    fg, bg = ([int(float(v)) for v in c[c.index("(") + 1:-1].split(",")] for c in style)
    assert contrast(fg, bg) >= 4.5, style
    assert page.errors() == []


@pytest.mark.parametrize("engine, _", per_engine())
def test_the_renderer_is_named_honestly(engines, engine, _):
    """Firefox: its own gl.RENDERER ("llvmpipe, or similar"), never the deprecated debug extension,
    named whole; WebKit: not "Apple GPU" on a machine that has none (it names every GPU so)."""
    page = shown(engines(engine))
    name, asked = page.driver.execute_async_script("""const done = arguments[0];
        import('./js/view/frame.js').then(({ rendererName }) => {
          const gl = document.createElement('canvas').getContext('webgl2');
          let asked = false;
          const get = gl.getExtension.bind(gl);
          gl.getExtension = (n) => { asked ||= n === 'WEBGL_debug_renderer_info'; return get(n); };
          done([rendererName(gl), asked]);
        }, (e) => done([String(e), null]));""")
    print(f"{engine} renderer: {name}")
    assert page.hook("rendererName") == name                 # what the speed panel says
    if engine == "firefox":
        assert name.startswith("llvmpipe"), name
        assert asked is False
    else:
        assert "Apple" not in name, name
    assert page.errors() == []
