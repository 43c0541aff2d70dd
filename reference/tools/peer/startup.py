"""What a user waits for on the default page (web/index.html): navigation to the first drawn
frame, and a control change (a term's checkbox) to its pixels in the canvas."""
import shutil
import statistics
from pathlib import Path

from ..browser import CHROMIUM, CHROMIUM_ARGS
from .server import PeerServer

# Before the page's own scripts: keep the page's WebGL2 context (for the control-to-pixels poll).
WATCH = """(() => {
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    const c = getContext.call(this, type, attrs);
    if (type === "webgl2" && c && !window.__peerGL) window.__peerGL = c;
    return c;
  };
})();"""

# The page marks "first-frame" (main.js) once its first frame is drawn and read back, and on the
# way "modules-run", "files-read" and "context-made": the phases of the wait, each from the mark
# before it (navigation start first).
FIRST_FRAME = "performance.getEntriesByName('first-frame').length > 0"
PHASES = [("modules-run", "the HTML and the modules"), ("files-read", "the data, shaders and lesson"),
          ("context-made", "the WebGL2 context made"), ("first-frame", "the panels built, the first draw, read back")]
MARKS = "Object.fromEntries(performance.getEntriesByType('mark').map((e) => [e.name, e.startTime]))"

# Toggle the diffuse term's checkbox; poll, once per animation frame after the page's own draw,
# the pixel at the canvas's centre until it changes; milliseconds from the click.
TOGGLE = """async (n) => {
  const gl = window.__peerGL;
  const box = document.querySelector('input[data-path="terms.diffuse"]');
  if (!gl || !box) throw new Error("no WebGL2 context or no diffuse checkbox on the page");
  const x = Math.floor(gl.drawingBufferWidth / 2), y = Math.floor(gl.drawingBufferHeight / 2);
  const px = () => { const p = new Uint8Array(4); gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p); return p.join(","); };
  const frame = () => new Promise((r) => requestAnimationFrame(r));
  const times = [];
  for (let i = 0; i < n; i++) {
    await frame(); await frame();
    const before = px();
    const t0 = performance.now();
    box.click();
    const t1 = await new Promise((resolve, reject) => {
      const check = () => {
        if (px() !== before) resolve(performance.now());
        else if (performance.now() - t0 > 10000) reject(new Error("the canvas did not change within 10 s"));
        else requestAnimationFrame(check);
      };
      requestAnimationFrame(check);
    });
    times.push(t1 - t0);
  }
  return times;
}"""


def _launch(pw):
    return pw.chromium.launch(executable_path=shutil.which("chromium") or CHROMIUM, args=CHROMIUM_ARGS)


def _open_default(browser, url):
    page = browser.new_page(viewport={"width": 1280, "height": 720})
    page.add_init_script(WATCH)
    page.goto(url + "index.html")
    page.wait_for_function(FIRST_FRAME, timeout=60000)
    error = page.evaluate("window.lightingExplorer.error")
    if error:
        raise RuntimeError(f"the default page reports an error: {error}")
    return page


def _phases(marks):
    """{phase mark: ms since the mark before it} of one page's marks."""
    before, out = 0.0, {}
    for name, _ in PHASES:
        out[name] = marks[name] - before
        before = marks[name]
    return out


def first_frame(three_build, runs):
    """Each run a fresh browser (no compiled shader kept from before); ms from navigation start,
    split into the page's phases; then the page again in a second tab of that browser (a browser
    already running, whose GPU process has made a WebGL2 context before: a student's usual case)."""
    from playwright.sync_api import sync_playwright
    times, dcl, phases, again, again_phases = [], [], [], [], []
    with PeerServer(three_build) as url, sync_playwright() as pw:
        for _ in range(runs):
            browser = _launch(pw)
            try:
                page = _open_default(browser, url)
                marks = page.evaluate(MARKS)
                times.append(marks["first-frame"])
                phases.append(_phases(marks))
                dcl.append(page.evaluate("performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd"))
                marks = _open_default(browser, url).evaluate(MARKS)
                again.append(marks["first-frame"])
                again_phases.append(_phases(marks))
            finally:
                browser.close()
    return {"median_ms": statistics.median(times), "runs_ms": times, "dom_content_loaded_ms": dcl,
            "phases_median_ms": {name: statistics.median(p[name] for p in phases) for name, _ in PHASES},
            "phases_what": dict(PHASES), "phases_ms": phases,
            "second_tab_median_ms": statistics.median(again), "second_tab_runs_ms": again,
            "second_tab_phases_median_ms": {name: statistics.median(p[name] for p in again_phases) for name, _ in PHASES},
            "what": "navigation start to main.js's first draw() of web/index.html, synchronised by a pixel read; "
                    "a fresh browser each run, viewport 1280x720"}


def first_frame_single_file(bundle, runs):
    """The single file of build.py bundle (`bundle`, a path) opened from file://, as by double-click:
    each run a fresh browser; ms from navigation start to main.js's first frame, and its phases."""
    from playwright.sync_api import sync_playwright
    times, phases = [], []
    with sync_playwright() as pw:
        for _ in range(runs):
            browser = _launch(pw)
            try:
                page = browser.new_page(viewport={"width": 1280, "height": 720})
                page.goto(Path(bundle).resolve().as_uri())
                page.wait_for_function(FIRST_FRAME, timeout=60000)
                error = page.evaluate("window.lightingExplorer.error")
                if error:
                    raise RuntimeError(f"the single file reports an error: {error}")
                marks = page.evaluate(MARKS)
                times.append(marks["first-frame"])
                phases.append(_phases(marks))
            finally:
                browser.close()
    return {"median_ms": statistics.median(times), "runs_ms": times,
            "phases_median_ms": {name: statistics.median(p[name] for p in phases) for name, _ in PHASES},
            "phases_ms": phases,
            "what": "navigation start to main.js's first draw() of the single file (build.py bundle) opened from file://, "
                    "synchronised by a pixel read; a fresh browser each run, viewport 1280x720"}


def control_to_pixels(three_build, toggles):
    from playwright.sync_api import sync_playwright
    with PeerServer(three_build) as url, sync_playwright() as pw:
        browser = _launch(pw)
        try:
            page = _open_default(browser, url)
            times = page.evaluate(TOGGLE, toggles)
            size = page.evaluate("[window.__peerGL.drawingBufferWidth, window.__peerGL.drawingBufferHeight]")
        finally:
            browser.close()
    return {"median_ms": statistics.median(times), "runs_ms": times, "canvas": size,
            "what": "click on the diffuse term's checkbox of the default page until the canvas's centre pixel "
                    "changes (polled once per animation frame, after the page's own draw)"}
