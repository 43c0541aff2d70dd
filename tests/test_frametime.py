"""The frame-time readout tells the truth: what it shows (web/js/gl/frame-time.js: the GPU timer where
the browser offers one, else a frame's wall time synchronised by reading one pixel, sampled now and
then) agrees within 25 % with an independent synchronised measurement of the same scene, taken in
turn with it in the same page (a frame's wall time between two pixel reads, less the cost of a read
of an idle GPU: the round trip to the GPU process that no GPU timer sees). Two measurements compared; no time asserted."""
import statistics

MEASURE = """async () => {
  const le = window.lightingExplorer, gl = le.renderer.gl, box = document.querySelector('#frame-time');
  const px = new Uint8Array(4), sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const nextFrame = () => new Promise((r) => requestAnimationFrame(r));
  const median = (a) => a.slice().sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const readouts = [], independent = [];
  for (let round = 0; round < 7; round++) {       // rounds in turn: the medians of 7 outlast a moment of load
    const until = performance.now() + 1300;            // the page redraws; its timer samples
    while (performance.now() < until) { le.draw(); await nextFrame(); }
    readouts.push(Number(box.dataset.ms));
    const times = [], reads = [];                      // each frame waited for by a pixel read,
    for (let k = 0; k < 7; k++) {                      // less what that read itself costs (a read of
      sync(); const r0 = performance.now(); sync(); reads.push(performance.now() - r0);   // an idle GPU)
      sync(); const t0 = performance.now(); le.draw(); sync(); times.push(performance.now() - t0);
    }
    independent.push(median(times) - median(reads));
  }
  return { readouts, independent, method: box.dataset.method, text: box.textContent };
}"""


def test_frame_time_readout_matches_a_synchronised_measurement(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    # fitted to the window, as a class sees it: frames of about 15 ms, which a millisecond of the
    # machine's jitter moves less than the 5 ms frames of the scene's own 256x256
    assert browser.open("several-lights.json#res=fit") is None
    r = browser.page.evaluate(MEASURE)
    words = {"gpu": "misurato dalla GPU", "sync": "tempo reale sincronizzato"}      # the page opens in Italian
    assert words[r["method"]] in r["text"] and "fotogrammi/s" in r["text"], r["text"]
    shown, measured = statistics.median(r["readouts"]), statistics.median(r["independent"])
    assert abs(shown - measured) <= 0.25 * measured, r


def test_frame_time_readout_names_its_method_in_english(browser):
    browser.page.set_viewport_size({"width": 1280, "height": 720})
    browser.page.goto(browser.url + "index.html#lang=en")
    browser.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    browser.page.wait_for_function("document.querySelector('#frame-time').textContent.includes('fps')")
    text = browser.page.locator("#frame-time").text_content()
    assert ("GPU timer" in text) or ("synchronised wall time" in text), text
