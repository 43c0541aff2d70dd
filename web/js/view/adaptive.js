// view/adaptive.js: the resolution while something moves. While the user drags (the camera, a light,
// the divider), turns the wheel, pinches, moves a slider or the animation plays, the frame draws at
// a scale of the canvas whose frame fits the budget (FRAME_BUDGET_MS, from the GPU timer's samples:
// gl/frame-time.js) and whose frames come sooner than the full picture's (their intervals, which the
// GPU timer does not see), and REST_MS after the last movement at full resolution again; during a drag or
// the animation the panels beside the view follow at most every store.js PACE_MS. A still picture,
// the probe, the goldens and a saved image are always drawn at full resolution (view/frame.js).

export const FRAMES_PER_SECOND = 30;
// The drawing's share of a frame's 1/30 s: the rest is the page's own work and the compositor's.
export const FRAME_BUDGET_MS = (1000 / FRAMES_PER_SECOND) * 0.7;
export const REST_MS = 150;             // full resolution again this long after the last movement
const MIN_SCALE = 0.2, STEP = 0.05;     // the smallest scale; scales in steps (the target is kept between sizes)

// The scale whose frame takes about the budget, from a frame of `ms` drawn at `scale`, where nothing
// else is known: a frame's time grows with its pixels, scale², so the full frame's is ms / scale² (its
// fixed part counted as pixels: an overestimate, which errs toward the budget).
export function scaleFor(ms, scale, budget = FRAME_BUDGET_MS) {
  const full = ms / (scale * scale);
  if (!(full > budget)) return 1;
  return quantized(Math.sqrt(budget / full));
}

const quantized = (k) => (k >= 1 ? 1 : Math.max(MIN_SCALE, Math.floor(k / STEP) * STEP));
const median = (xs) => { const s = xs.slice().sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const PAYS = 0.15;   // a smaller picture must save at least this share of the full frame's time

// The scale to draw at from what the frames cost: `full`, the full frame's time (ms, the median of its
// samples), and `reduced`, {scale, ms} of the smaller frames tried, or null. A frame's time is a fixed
// part (the page's commands, the GPU process's own work, the stretch over the canvas) and a part that
// grows with the pixels, a + b·scale², the two fitted from the two sizes: where the smaller picture
// saves under PAYS of the frame (software WebGL, where the fixed part is most of it), drawing it
// smaller only blurs the view, and the full resolution stays; so too where the fixed part alone is
// over the budget (no scale meets it); else the scale whose frame fits the budget.
export function chooseScale(full, reduced, budget = FRAME_BUDGET_MS) {
  if (!(full > budget)) return 1;
  if (!reduced) return scaleFor(full, 1, budget);                     // a first try, from pixels alone
  const saved = full - reduced.ms, s2 = reduced.scale * reduced.scale;
  if (!(saved >= PAYS * full) || s2 >= 1) return 1;
  const perPixels = saved / (1 - s2), fixed = full - perPixels;
  // where the fixed part alone is over the budget no scale meets it: the full picture stays
  return fixed >= budget ? 1 : quantized(Math.sqrt((budget - fixed) / perPixels));
}

const KEEP = 5;        // samples kept at the full resolution and at the smaller one tried last
const GAPS = 3;        // intervals between frames at each size before they are compared
const TRIED = 3;       // samples of a smaller size before it is judged (its first frame also makes its framebuffer)
const AGAIN = 1.5;     // the smaller size is tried again once the full frame costs this much more than when it was

// enabled(): whether the page may lower the resolution now (the setting `adapt`, no probe kept);
// onRest(): the movement has stopped (the frame draws at full resolution again if it was not).
export function createAdaptive({ enabled, onRest }) {
  let timer = 0, scale = 1, known = false, dragged = -Infinity;
  // the samples: at full resolution, and at the smaller scale tried last (with the full frame's time then)
  let full = [], small = [], smallScale = 0, fullThen = 0;
  // the intervals between frames while something moves, at full resolution and at the smaller sizes
  // (kept from one movement to the next: each try of a smaller buffer costs the frames that resize it)
  let fullGaps = [], smallGaps = [];
  // The GPU timer sees the frame's own commands, not what the browser does with the picture after
  // (software WebGL composites and rasters the page on the same CPU): the frames' intervals do. A
  // smaller picture is kept only where its frames come at least PAYS sooner than the full one's;
  // once its intervals are known, the full picture's are measured for a few frames to compare.
  function judged(k) {
    if (k >= 1 || smallGaps.length < GAPS) return k;
    if (fullGaps.length < GAPS) return 1;                                   // the full picture's intervals, to compare
    return median(smallGaps) <= (1 - PAYS) * median(fullGaps) ? k : 1;
  }
  // continuous: a drag or the wheel (a stream of moves), not one step of a slider or a key
  function moved(continuous = false) {
    clearTimeout(timer);
    if (continuous) dragged = performance.now();
    timer = setTimeout(() => { timer = 0; onRest(); }, REST_MS);
  }
  return {
    moved,
    get moving() { return timer !== 0; },   // whatever the setting: something moved REST_MS ago or less
    get dragging() { return timer !== 0 && performance.now() - dragged <= REST_MS; },   // a drag or the wheel, REST_MS ago or less
    released() { dragged = -Infinity; },   // the pointer let go: what follows is no longer the drag
    // The scale to draw at now: 1 at rest.
    get scale() { return timer && enabled() ? judged(known ? scale : 0.5) : 1; },
    // The interval (ms) from a frame drawn while moving to the next one, and the first one's scale.
    gap(ms, drawnScale) {
      if (drawnScale >= 1) fullGaps = fullGaps.concat(ms).slice(-KEEP);
      else if (drawnScale > 0) smallGaps = smallGaps.concat(ms).slice(-KEEP);
    },
    // A frame of `ms` (the timer's sample) drawn at `drawnScale` (undefined: not known, not learnt).
    learn(ms, drawnScale) {
      if (!(drawnScale > 0)) return;
      if (drawnScale >= 1) full = full.concat(ms).slice(-KEEP);
      else {
        const k = Math.round(drawnScale * 100) / 100;
        if (k !== smallScale) { small = []; smallScale = k; }
        small = small.concat(ms).slice(-KEEP);
        fullThen = full.length ? median(full) : 0;
      }
      const fullMs = full.length ? median(full) : null;
      if (small.length && fullMs !== null && fullThen && fullMs > AGAIN * fullThen) { small = []; smallScale = 0; fullGaps = []; smallGaps = []; }   // the scene grew: try again
      if (fullMs === null) scale = scaleFor(ms, drawnScale);
      else if (small.length && small.length < TRIED) scale = smallScale;        // the size tried, until it is known
      else scale = chooseScale(fullMs, small.length ? { scale: smallScale, ms: median(small) } : null);
      known = true;
    },
  };
}

// What moves the picture, heard on `target` before the page's own handlers: a pointer moved with a
// button or a finger down, the wheel (a touchpad's pinch too), a slider; ended(): the pointer let go.
export function watchMovement(target, moved, ended = () => {}) {
  const options = { capture: true, passive: true };
  target.addEventListener("pointermove", (e) => { if (e.buttons || e.pointerType === "touch") moved(true); }, options);
  target.addEventListener("wheel", () => moved(true), options);
  target.addEventListener("input", (e) => { if (e.target.type === "range") moved(); }, options);
  for (const type of ["pointerup", "pointercancel"]) target.addEventListener(type, ended, options);
}
