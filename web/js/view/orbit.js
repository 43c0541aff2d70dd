// view/orbit.js: the camera by the pointer. Drag on the view to orbit the eye about the target; the
// wheel zooms where it has nothing to scroll (the presentation layout), else only with Ctrl held (a
// touchpad's pinch) or while the view has the focus (clicked or reached by Tab), so that the wheel
// scrolls the page; a press that does not
// move is a click (the probe). On a touch screen: one finger orbits, two fingers pinch to zoom,
// a tap probes. The eye never enters the object's bounding sphere (math/bounds.js).
// "Reset camera" goes back to the scene's own camera.
import { clone } from "../core/values.js";
import { followPointer, placeIn } from "./drag.js";
import { outside } from "../math/bounds.js";

const CLICK_SLOP = 4;          // pixels a press may move and still be a click
const TAP_SLOP = 10;           // pixels a finger may move and still be a tap
const RADIANS_PER_PIXEL = 0.01;
const ZOOM_PER_WHEEL = 0.001;  // the distance is multiplied by exp(this * deltaY)
const MAX_ELEVATION = 1.55;    // radians: just short of the pole, where "up" would be lost

// The eye turned by dAzimuth about the vertical, tilted by dElevation, its distance times zoom
// (kept within the near and far planes' reach, and out of `sphere`, {centre, radius}, if given).
export function orbitEye(camera, dAzimuth, dElevation, zoom, sphere = null) {
  const v = camera.eye.map((c, i) => c - camera.target[i]);
  let r = Math.hypot(...v);
  const az = Math.atan2(v[0], v[2]) + dAzimuth;
  const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, Math.asin(Math.max(-1, Math.min(1, v[1] / r))) + dElevation));
  r = Math.max(camera.near * 2, Math.min(camera.far * 0.5, r * zoom));
  const t = camera.target;
  const d = [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
  if (sphere) r = Math.min(outside(sphere, t, d, r, camera.near * 1.5), camera.far * 0.5);
  return t.map((x, i) => x + r * d[i]);
}

function orbit(store, dAzimuth, dElevation, zoom, sphere) {
  store.editScene(["camera", "eye"], orbitEye(store.scene.camera, dAzimuth, dElevation, zoom, sphere && sphere()));
  store.clearProbe();
}

export function resetCamera(store) {
  store.editScene(["camera"], clone(store.initialCamera));
  store.clearProbe();
}

// Fingers on the view: one drags (orbit(dx, dy) in pixels), two pinch (zoom(factor): the distance
// times factor, fingers apart bring the eye closer), one that lifts without moving taps (tap(event)).
function setupTouch(canvas, { orbit: turn, zoom, tap }) {
  const fingers = new Map();   // pointerId -> {x, y}
  let moved = false, pinched = false;
  const spread = () => { const [a, b] = [...fingers.values()]; return Math.hypot(a.x - b.x, a.y - b.y); };
  canvas.addEventListener("pointerdown", (e) => {
    if (e.pointerType !== "touch") return;
    if (fingers.size === 0) { moved = false; pinched = false; }
    fingers.set(e.pointerId, { x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY });
    if (fingers.size > 1) pinched = true;    // no tap, and no orbit until every finger is up
  });
  canvas.addEventListener("pointermove", (e) => {
    const f = fingers.get(e.pointerId);
    if (!f) return;
    const before = fingers.size === 2 ? spread() : 0;
    const dx = e.clientX - f.x, dy = e.clientY - f.y;
    f.x = e.clientX;
    f.y = e.clientY;
    if (fingers.size === 2) {
      const after = spread();
      if (before > 0 && after > 0) zoom(before / after);
    } else if (fingers.size === 1 && !pinched) {
      if (!moved && Math.hypot(f.x - f.x0, f.y - f.y0) < TAP_SLOP) return;
      moved = true;
      turn(dx, dy);
    }
  });
  const lift = (e) => {
    if (!fingers.delete(e.pointerId)) return;
    if (e.type === "pointerup" && fingers.size === 0 && !moved && !pinched) tap(e);
  };
  canvas.addEventListener("pointerup", lift);
  canvas.addEventListener("pointercancel", lift);
}

// Whether the wheel over `element` would scroll something: the page, or a box around it.
function scrolls(element) {
  const page = document.scrollingElement;
  if (page.scrollHeight > page.clientHeight + 1) return true;
  for (let e = element.parentElement; e && e !== page; e = e.parentElement) {
    if (e.scrollHeight > e.clientHeight + 1 && /auto|scroll/.test(getComputedStyle(e).overflowY)) return true;
  }
  return false;
}

// onClick(px, py): a click at that pixel of the view (size(): its [w, h] in pixels, the full
// picture's even while a smaller one is drawn: view/frame.js); sphere(): the object's bounding sphere now.
export function setupOrbit({ canvas, store, onClick, sphere, size }) {
  const click = (ev) => {
    const [u, v] = placeIn(canvas, ev), [w, h] = size();
    onClick(Math.floor(u * w), Math.floor(v * h));
  };
  setupTouch(canvas, {
    orbit: (dx, dy) => orbit(store, -dx * RADIANS_PER_PIXEL, dy * RADIANS_PER_PIXEL, 1, sphere),
    zoom: (factor) => orbit(store, 0, 0, factor, sphere),
    tap: click,
  });
  canvas.addEventListener("pointerdown", (e) => {
    if (e.button !== 0 || e.pointerType === "touch") return;
    let x = e.clientX, y = e.clientY, moved = false;
    followPointer((ev) => {
      const dx = ev.clientX - x, dy = ev.clientY - y;
      if (!moved && Math.hypot(dx, dy) < CLICK_SLOP) return;
      moved = true;
      x = ev.clientX;
      y = ev.clientY;
      orbit(store, -dx * RADIANS_PER_PIXEL, dy * RADIANS_PER_PIXEL, 1, sphere);
    }, (ev) => { if (!moved) click(ev); });
  });
  // A press focuses the view without the keyboard's outline (layout.css), even at the next key; Tab shows it.
  canvas.addEventListener("pointerdown", () => { canvas.dataset.pressed = ""; });
  canvas.addEventListener("blur", () => { delete canvas.dataset.pressed; });
  canvas.parentElement.addEventListener("wheel", (e) => {    // over the view and its handles alike
    if (!e.ctrlKey && document.activeElement !== canvas && scrolls(canvas)) return;    // the page scrolls
    e.preventDefault();
    orbit(store, 0, 0, Math.exp(e.deltaY * ZOOM_PER_WHEEL), sphere);
  }, { passive: false });
  return { orbit: (dAzimuth, dElevation, zoom) => orbit(store, dAzimuth, dElevation, zoom, sphere) };
}
