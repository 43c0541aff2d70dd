"""The frame-time readout names its method in the page's language. Whether what it shows agrees
with an independent synchronised measurement (two timings compared) is build.py bench's question
(reference/tools/frametime.py; bench.json's frame_time_readout): beside two busy CPU loops the
comparison failed here, so it is no test; tests/test_bench.py checks the bench records it."""

import re

from conftest import drawer
from helpers import click_pixel, explorer_document, hook
from reference.paths import WEB


def test_frame_time_readout_names_its_method_in_italian(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    # fitted to the window, as a class sees it, as the bench measures it
    assert browser.open("several-lights.json#res=fit") is None
    browser.page.evaluate("""async () => {     // the page redraws a while, so that its timer samples
      const until = performance.now() + 1300;
      while (performance.now() < until) { window.lightingExplorer.draw(); await new Promise(requestAnimationFrame); }
    }""")
    # the text and its method read together, when it shows a rate: on a loaded machine (frames over a
    # second apart) the readout's once-a-second update says "fermo" again between two separate reads
    method, text = browser.page.wait_for_function("""() => { const box = document.querySelector('#frame-time');
      return box.textContent.includes('fotogrammi/s') && [box.dataset.method, box.textContent]; }""").json_value()
    words = {"gpu": "misurato dalla GPU", "sync": "tempo reale sincronizzato"}      # the page opens in Italian
    assert words[method] in text and "fotogrammi/s" in text, text


def test_frame_time_readout_names_its_method_in_english(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.page.goto(browser.url + "index.html#lang=en")
    browser.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    browser.page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fps')")
    text = browser.page.locator("#frame-time").text_content()
    assert ("GPU timer" in text) or ("synchronised wall time" in text), text


# What the readout said after each frame (#frame-time, ui/panels/speed.js), recorded in the page; at
# the first frame it calls reduced, the canvas as that frame left it against a still frame drawn at once.
WATCH_READOUT = """() => {
  const box = document.querySelector('#frame-time'), he = window.lightingExplorer;
  window.readouts = [];
  window.reducedDiffers = null;
  new MutationObserver(() => {
    window.readouts.push({ text: box.textContent, reduced: box.dataset.reduced || '' });
    if (box.dataset.reduced && window.reducedDiffers === null) {
      const shown = he.renderer.readPixels().data;       // as drawn, not drawn again
      he.draw();                                         // a still frame of the same camera
      const still = he.renderer.readPixels().data;
      window.reducedDiffers = shown.some((v, i) => v !== still[i]);
    }
  }).observe(box, { childList: true, characterData: true, subtree: true, attributes: true });
}"""

# The canvas as it is now (not drawn again) against a still frame drawn now: how many bytes differ.
RESTED_AGAINST_STILL = """() => {
  const he = window.lightingExplorer;
  const shown = he.renderer.readPixels().data;
  he.draw();
  const still = he.renderer.readPixels().data;
  return shown.reduce((n, v, i) => n + (v !== still[i]), 0);
}"""


def orbit_drag(page, dx=90, steps=9):
    """A real mouse drag across the view (the camera orbits), let go where it ends."""
    box = page.locator("#view").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y + dx / 3, steps=steps)
    page.mouse.up()


def test_a_drag_draws_at_a_lower_resolution_and_the_full_one_comes_back_at_rest(open_page):
    # four lights over a full-HD view, in Italian: over the budget in software (SwiftShader) however quiet the machine
    page = open_page("?scene=scenes/several-lights.json", 1920, 1080)
    page.evaluate(WATCH_READOUT)
    orbit_drag(page)
    # at rest: the readout no longer says reduced, and the picture is a still frame's, pixel for pixel
    page.wait_for_function("window.readouts.some((r) => r.reduced) && !document.querySelector('#frame-time').dataset.reduced")
    reduced = [r for r in page.evaluate("window.readouts") if r["reduced"]]
    assert "risoluzione ridotta" in reduced[0]["text"], reduced[0]
    assert page.evaluate("window.reducedDiffers") is True      # the frame while moving was not the full one
    assert "risoluzione ridotta" not in page.locator("#frame-time").text_content()
    assert page.evaluate(RESTED_AGAINST_STILL) == 0
    # switched off (the benchmark's comparison): the same drag stays at full resolution
    drawer(page).uncheck("#adaptive")
    page.click("#drawer-button")
    page.evaluate("window.readouts = []")
    orbit_drag(page, dx=-90)
    page.wait_for_timeout(400)
    assert page.evaluate("window.readouts.length") > 0
    assert [r for r in page.evaluate("window.readouts") if r["reduced"]] == []
    assert page.evaluate(RESTED_AGAINST_STILL) == 0


# Each replacement of the probe's numbers (#probe-values, panels/probe.js) while it is watched: its
# time, taken as the panel puts its new numbers in (a mutation observer hears them later, after
# whatever else the same task does, and that wait differs from one update to the next).
WATCH_PROBE_NUMBERS = """() => {
  window.probeShown = [];
  const box = document.querySelector('#probe-values');
  box.replaceChildren = function (...nodes) { window.probeShown.push(performance.now()); return Element.prototype.replaceChildren.apply(this, nodes); };
}"""

# The probed pixel's 8-bit colour as the probe tells it, and the canvas's own pixel there, as drawn now.
PROBE_AGAINST_CANVAS = """() => {
  const he = window.lightingExplorer, [x, y] = he.ui.probe.split(',').map(Number);
  const p = he.renderer.readPixels(), k = 4 * (y * p.width + x);
  return [he.probe.pixel8, [p.data[k], p.data[k + 1], p.data[k + 2]]];
}"""


def pace_ms():
    """store.js's PACE_MS: the least interval of a panel beside the view while something moves."""
    return int(re.search(r"export const PACE_MS = (\d+);", (WEB / "js" / "store.js").read_text()).group(1))


def test_a_click_just_after_a_drag_probes_the_pixel_under_the_pointer(open_page):
    """While something moves the canvas's drawing buffer is smaller (the browser stretches it over the
    view): a click within REST_MS of a drag, on that smaller buffer, still probes the pixel under the
    pointer in the full picture's pixels, as the probe and the link count them. Four lights over a
    full-HD view (res=fit: a scene link alone opens at the scene's 256 x 256, cheap, drawn at full
    size). Which size a moving frame has is the adaptive rule's choice from the GPU timer and the
    frames' intervals, and on a busy machine they may say the smaller picture does not pay: here
    the rule is replaced by "half the size while moving" (its own choices are tested with FED_GAPS
    and FED_COSTS below), the frames, the pointer and the probe the page's own. The user's movement goes
    on from the drag to the click, as the page hears it (moves with a button down, every 20 ms), for
    a busy machine delays Playwright's steps past REST_MS."""
    page = open_page("?scene=scenes/several-lights.json#res=fit", 1920, 1080)
    page.evaluate("""() => { window.downAt = null; document.querySelector('#view').addEventListener('pointerdown',
      (e) => { window.downAt = [e.target.width, window.lightingExplorer.viewSize[0]]; }, { capture: true }); }""")
    page.evaluate("""() => { const a = window.lightingExplorer.adaptive;
      Object.defineProperty(a, 'scale', { get: () => (a.moving ? 0.5 : 1) }); }""")
    w, h = hook(page, "viewSize")
    target = (w // 2, h // 2)
    page.evaluate("() => { window.stillMoving = setInterval(() => window.dispatchEvent(new PointerEvent('pointermove', { buttons: 1 })), 20); }")
    orbit_drag(page, dx=30, steps=3)
    click_pixel(page, *target, until="window.lightingExplorer.ui.probe")
    page.evaluate("clearInterval(window.stillMoving)")
    buffer_w, view_w = page.evaluate("window.downAt")
    assert buffer_w < view_w, "the click came on a full frame: nothing of the smaller buffer tried"
    assert hook(page, "ui.probe") == f"{target[0]},{target[1]}"


def test_the_panels_beside_the_view_follow_the_animation_paced_and_catch_up_when_it_stops(open_page):
    page = open_page("#lang=it")
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)   # a pixel of the object probed
    page.wait_for_function("window.lightingExplorer.probe !== null")
    page.evaluate(WATCH_PROBE_NUMBERS)
    page.locator("#view").focus()
    page.keyboard.press("p")                       # the light turns about the object
    page.wait_for_function("window.probeShown.length >= 4", timeout=60000)   # the numbers follow it
    times = page.evaluate("window.probeShown.slice()")   # while it plays (not the catch-up at the stop)
    page.keyboard.press("p")                       # and stops
    # the numbers are the pixel's as it stopped, the frame it was drawing done (on a busy machine the
    # frame under way when the key came is drawn after it)
    page.wait_for_function(f"(() => {{ const [a, b] = ({PROBE_AGAINST_CANVAS})(); return a.every((v, i) => v === b[i]); }})()", timeout=5000)
    gaps = [b - a for a, b in zip(times, times[1:])]
    assert min(gaps) >= pace_ms() - 1, gaps        # ten times a second at most: the frames go to the view


# Frames of a scripted cost fed to the page's own adaptive resolution (view/adaptive.js): `cost(scale)`
# the time in ms of a frame drawn at that scale; the scale it draws at after each of `frames` frames,
# as the frame does it (each sample learnt with the scale of the frame it measured).
FED_COSTS = """async ([fixed, perPixels, frames]) => {
  const a = await import('./js/view/adaptive.js');
  const adaptive = a.createAdaptive({ enabled: () => true, onRest: () => {} });
  const scales = [];
  for (let i = 0; i < 6; i++) adaptive.learn(fixed + perPixels, 1);    // at rest, full resolution
  for (let i = 0; i < frames; i++) {
    adaptive.moved(true);                                            // a drag goes on
    const k = adaptive.scale;
    scales.push(k);
    adaptive.learn(fixed + perPixels * k * k, k);
  }
  return { scales, budget: a.FRAME_BUDGET_MS };
}"""


# As FED_COSTS, with each frame's interval to the next also fed, as the frame does (view/frame.js):
# `gap(scale)` = fixed + perPixels·scale² ms, while the GPU timer says the frame is pixel-bound.
FED_GAPS = """async ([fixed, perPixels, frames]) => {
  const a = await import('./js/view/adaptive.js');
  const adaptive = a.createAdaptive({ enabled: () => true, onRest: () => {} });
  const scales = [];
  for (let i = 0; i < 6; i++) adaptive.learn(60, 1);                  // the GPU timer: 60 ms at full size
  for (let i = 0; i < frames; i++) {
    adaptive.moved(true);
    const k = adaptive.scale;
    scales.push(k);
    adaptive.learn(60 * k * k, k);                                    // pixel-bound, as the timer sees it
    adaptive.gap(fixed + perPixels * k * k, k);                       // what the frames really take
  }
  return { scales };
}"""


def test_a_smaller_picture_whose_frames_come_no_sooner_is_not_kept(browser):
    """The GPU timer of software WebGL sees the frame's commands shrink with the pixels, not the
    browser's compositing and raster that the next frame waits for: at 1280x720 here the reduced
    animation drew 23.7 frames a second against 28.7 at full size. Frames 50 ms apart whatever
    their size: the smaller size is tried, the full one measured, and the full picture kept."""
    got = explorer_document(browser).evaluate(FED_GAPS, [50.0, 0.0, 16])
    assert min(got["scales"]) < 1                     # it tried
    assert got["scales"][-5:] == [1] * 5, got         # no sooner: the full picture


def test_a_smaller_picture_whose_frames_come_sooner_is_kept(browser):
    """Frames whose intervals shrink with their pixels (a GPU-bound machine): the smaller size stays,
    after a few full frames measured to compare."""
    got = explorer_document(browser).evaluate(FED_GAPS, [5.0, 60.0, 16])
    assert got["scales"][-5:] == [got["scales"][-1]] * 5 and got["scales"][-1] < 1, got


def test_a_smaller_picture_that_saves_no_time_is_not_kept(browser):
    """Software WebGL (SwiftShader here): a frame's time is mostly a fixed part that a smaller picture
    does not save. The resolution went down at each frame to its least (the frame's time divided by
    scale² read as a full frame ever dearer) and stayed there, blurred, no faster. Fed frames of a
    fixed 40 ms and 2 ms of pixels, it tries a smaller size and goes back to the full one."""
    got = explorer_document(browser).evaluate(FED_COSTS, [40.0, 2.0, 12])
    assert min(got["scales"]) < 1                     # it tried
    assert got["scales"][-3:] == [1, 1, 1], got       # and, saving nothing, kept the full picture


def test_a_picture_bound_by_its_pixels_is_drawn_at_the_scale_that_fits_the_budget(browser):
    """Pixels dear (the GPU's work grows with them): the scale settles where the frame fits the budget
    and not far under it (a + b·scale² from two sizes, not the pixels alone)."""
    fixed, per_pixels = 4.0, 60.0
    got = explorer_document(browser).evaluate(FED_COSTS, [fixed, per_pixels, 20])
    last = got["scales"][-1]
    assert last < 1 and fixed + per_pixels * last * last <= got["budget"], got
    assert fixed + per_pixels * (last + 0.1) ** 2 > got["budget"], got      # not needlessly small
