// orbit.js: the camera by the pointer. Drag on the view to orbit the eye about the target, the
// wheel to zoom; a press that does not move is a click (the probe). "Reset camera" goes back to
// the scene's own camera.
import { clone } from "./state.js";
import { followPointer, placeIn } from "./drag.js";

const CLICK_SLOP = 4;          // pixels a press may move and still be a click
const RADIANS_PER_PIXEL = 0.01;
const ZOOM_PER_WHEEL = 0.001;  // the distance is multiplied by exp(this * deltaY)
const MAX_ELEVATION = 1.55;    // radians: just short of the pole, where "up" would be lost

// The eye turned by dAzimuth about the vertical, tilted by dElevation, its distance times zoom
// (kept within the near and far planes' reach).
export function orbitEye(camera, dAzimuth, dElevation, zoom) {
  const v = camera.eye.map((c, i) => c - camera.target[i]);
  let r = Math.hypot(...v);
  const az = Math.atan2(v[0], v[2]) + dAzimuth;
  const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, Math.asin(Math.max(-1, Math.min(1, v[1] / r))) + dElevation));
  r = Math.max(camera.near * 2, Math.min(camera.far * 0.5, r * zoom));
  const t = camera.target;
  return [t[0] + r * Math.cos(el) * Math.sin(az), t[1] + r * Math.sin(el), t[2] + r * Math.cos(el) * Math.cos(az)];
}

function orbit(store, dAzimuth, dElevation, zoom) {
  store.editScene(["camera", "eye"], orbitEye(store.scene.camera, dAzimuth, dElevation, zoom));
  store.clearProbe();
}

export function resetCamera(store) {
  store.editScene(["camera"], clone(store.initialCamera));
  store.clearProbe();
}

// onClick(px, py): a click at that pixel of the canvas's drawing buffer.
export function setupOrbit({ canvas, store, onClick }) {
  canvas.addEventListener("pointerdown", (e) => {
    if (e.button !== 0) return;
    let x = e.clientX, y = e.clientY, moved = false;
    followPointer((ev) => {
      const dx = ev.clientX - x, dy = ev.clientY - y;
      if (!moved && Math.hypot(dx, dy) < CLICK_SLOP) return;
      moved = true;
      x = ev.clientX;
      y = ev.clientY;
      orbit(store, -dx * RADIANS_PER_PIXEL, dy * RADIANS_PER_PIXEL, 1);
    }, (ev) => {
      if (moved) return;
      const [u, v] = placeIn(canvas, ev);
      onClick(Math.floor(u * canvas.width), Math.floor(v * canvas.height));
    });
  });
  canvas.addEventListener("wheel", (e) => { e.preventDefault(); orbit(store, 0, 0, Math.exp(e.deltaY * ZOOM_PER_WHEEL)); }, { passive: false });
}
