// math/bounds.js: the object's bounding sphere in world space (its mesh through the model matrix),
// which the camera never enters (view/orbit.js): from inside, the view would be black.
import { modelMatrix } from "./matrices.js";

// {center: [x, y, z], radius} of positions (Float64Array, 3n) moved by transform.
export function boundingSphere(positions, transform) {
  const m = modelMatrix(transform);
  const world = (i) => [0, 1, 2].map((r) => m[r][0] * positions[i] + m[r][1] * positions[i + 1] + m[r][2] * positions[i + 2] + m[r][3]);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    const p = world(i);
    for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], p[c]); hi[c] = Math.max(hi[c], p[c]); }
  }
  const center = lo.map((l, c) => (l + hi[c]) / 2);
  let r2 = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const p = world(i);
    r2 = Math.max(r2, (p[0] - center[0]) ** 2 + (p[1] - center[1]) ** 2 + (p[2] - center[2]) ** 2);
  }
  return { center, radius: Math.sqrt(r2) };
}

// The least distance r >= r0 along unit direction d from target t at which the eye t + r d lies
// at least `margin` outside the sphere.
export function outside(sphere, t, d, r0, margin) {
  const m = sphere.radius + margin;
  const tc = t.map((x, i) => x - sphere.center[i]);
  const b = d[0] * tc[0] + d[1] * tc[1] + d[2] * tc[2];
  const disc = b * b - (tc[0] ** 2 + tc[1] ** 2 + tc[2] ** 2 - m * m);
  if (disc <= 0) return r0;
  const far = -b + Math.sqrt(disc), near = -b - Math.sqrt(disc);
  return r0 > near && r0 < far ? far : r0;
}
