// gl/frame-time.js: how long a frame really takes. gl.finish() returns before Chromium's GPU process
// has drawn, so timing it says almost nothing. Instead:
//   "gpu":  the GPU's own time for the frame's commands (EXT_disjoint_timer_query_webgl2), read a
//           frame or two later when the query's answer is available, where the browser offers it;
//   "sync": otherwise the wall time of a frame made synchronous by reading one pixel back before
//           it (the previous frame's work is then done) and after it (this one's is), sampled at
//           most every SAMPLE_MS so that the stall does not slow every frame.
// The readout is the median of the last few samples; frames per second count the frames the page
// drew in the last second.
const SAMPLE_MS = 250, KEEP = 7, FPS_WINDOW_MS = 1000;

// onSample(ms, tag): each sample as it is taken, with the tag its frame's begin(tag) was given (a GPU
// query answers a frame or two later: view/adaptive.js learns the resolution from the frame measured).
export function createFrameTimer(gl, onSample = () => {}) {
  const ext = gl.getExtension("EXT_disjoint_timer_query_webgl2");
  const method = ext ? "gpu" : "sync";
  const px = new Uint8Array(4);
  const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const samples = [], drawn = [];
  let lastSample = -Infinity, t0 = 0, sampling = false, query = null, pending = null, tag, pendingTag, syncTag;

  function collect() {             // a GPU query's answer, once it has one
    if (!pending || !gl.getQueryParameter(pending, gl.QUERY_RESULT_AVAILABLE)) return;
    const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT);
    if (!disjoint) push(gl.getQueryParameter(pending, gl.QUERY_RESULT) / 1e6, pendingTag);
    gl.deleteQuery(pending);
    pending = null;
  }

  function push(ms, measured) {
    samples.push(ms);
    if (samples.length > KEEP) samples.shift();
    onSample(ms, measured);
  }

  return {
    method,
    // Around the frame's GL commands; `frameTag` comes back with the frame's sample.
    begin(frameTag) {
      const now = performance.now();
      drawn.push(now);
      while (drawn.length && drawn[0] < now - FPS_WINDOW_MS) drawn.shift();
      if (ext) {
        collect();
        if (!pending) { query = gl.createQuery(); gl.beginQuery(ext.TIME_ELAPSED_EXT, query); tag = frameTag; }
        return;
      }
      sampling = now - lastSample >= SAMPLE_MS;
      if (!sampling) return;
      sync();
      syncTag = frameTag;
      t0 = performance.now();
    },
    end() {
      if (ext) {
        if (query) { gl.endQuery(ext.TIME_ELAPSED_EXT); pending = query; pendingTag = tag; query = null; }
        return;
      }
      if (!sampling) return;
      sync();
      const t1 = performance.now();
      push(t1 - t0, syncTag);
      lastSample = t1;
      sampling = false;
    },
    // {ms (null before the first sample), method, fps, samples}
    get reading() {
      if (ext) collect();
      const sorted = samples.slice().sort((a, b) => a - b);
      const now = performance.now();
      const fps = drawn.filter((t) => t >= now - FPS_WINDOW_MS).length * (1000 / FPS_WINDOW_MS);
      return { ms: sorted.length ? sorted[Math.floor(sorted.length / 2)] : null, method, fps, samples: samples.slice() };
    },
  };
}
