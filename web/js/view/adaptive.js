// view/adaptive.js: the resolution while something moves. While the user drags (the camera, a light,
// the divider), turns the wheel, pinches, moves a slider or the animation plays, the frame draws at
// a scale of the canvas whose frame fits the budget (FRAME_BUDGET_MS, from the GPU timer's samples:
// gl/frame-time.js), and REST_MS after the last movement at full resolution again; during a drag or
// the animation the panels beside the view follow at most every store.js PACE_MS. A still picture,
// the probe, the goldens and a saved image are always drawn at full resolution (view/frame.js).

export const FRAMES_PER_SECOND = 30;
// The drawing's share of a frame's 1/30 s: the rest is the page's own work and the compositor's.
export const FRAME_BUDGET_MS = (1000 / FRAMES_PER_SECOND) * 0.7;
export const REST_MS = 150;             // full resolution again this long after the last movement
const MIN_SCALE = 0.2, STEP = 0.05;     // the smallest scale; scales in steps (the target is kept between sizes)

// The scale whose frame takes about the budget, from a frame of `ms` drawn at `scale`: a frame's time
// grows with its pixels, scale², so the full frame's is ms / scale² (its fixed part counted as pixels:
// an overestimate, which errs toward the budget).
export function scaleFor(ms, scale, budget = FRAME_BUDGET_MS) {
  const full = ms / (scale * scale);
  if (!(full > budget)) return 1;
  const k = Math.sqrt(budget / full);
  return Math.max(MIN_SCALE, Math.floor(k / STEP) * STEP);
}

// enabled(): whether the page may lower the resolution now (the setting `adapt`, no probe kept);
// onRest(): the movement has stopped (the frame draws at full resolution again if it was not).
export function createAdaptive({ enabled, onRest }) {
  let timer = 0, scale = 1, known = false, dragged = -Infinity;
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
    get scale() { return timer && enabled() ? (known ? scale : 0.5) : 1; },
    // A frame of `ms` (the timer's sample) drawn at `drawnScale`.
    learn(ms, drawnScale) { scale = scaleFor(ms, drawnScale); known = true; },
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
