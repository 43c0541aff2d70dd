"""Does the frame-time readout tell the truth? What it shows (web/js/gl/frame-time.js: the GPU timer
where the browser offers one, else a frame's wall time synchronised by reading one pixel, sampled now
and then) against an independent synchronised measurement of the same scene, taken in turn with it in
the same page (a frame's wall time between two pixel reads, less the cost of a read of an idle GPU:
the round trip to the GPU process that no GPU timer sees). Two timings compared: a benchmark's
question (build.py bench), not a test's, for a busy machine moves them apart (it failed beside two
busy CPU loops)."""
import statistics

from ..paths import SCENES
from .browser import Browser

TOLERANCE = 0.25      # the readout within 25 % of the independent measurement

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


def readout_against_synchronised():
    """{readout_ms, synchronised_ms, within, method, text, readouts_ms, synchronised_runs_ms}: the
    medians of 7 rounds on several-lights.json fitted to a 1280x720 window, as a class sees it
    (frames of about 15 ms, which a millisecond of the machine's jitter moves less than the 5 ms
    frames of the scene's own 256x256)."""
    with Browser(SCENES) as b:
        b.page.set_viewport_size({"width": 1280, "height": 720})
        error = b.open("several-lights.json#res=fit")
        if error:
            raise RuntimeError(error)
        r = b.page.evaluate(MEASURE)
    shown, measured = statistics.median(r["readouts"]), statistics.median(r["independent"])
    return {"readout_ms": shown, "synchronised_ms": measured, "within": abs(shown - measured) <= TOLERANCE * measured,
            "tolerance": TOLERANCE, "method": r["method"], "text": r["text"],
            "readouts_ms": r["readouts"], "synchronised_runs_ms": r["independent"]}
