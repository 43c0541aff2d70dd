// math/bounds.js: the bounding sphere of a mesh, the one function for it: in object space for
// the renderer's culling (gl/culling.js) and a mesh file's centring and scale (mesh/file.js),
// in world space (the mesh through the model matrix) for the camera, which never enters it
// (view/orbit.js): from inside, the view would be black.
import { modelMatrix } from "./matrices.js";

// {centre: [x, y, z], radius} of positions (Float64Array, 3n), moved by transform if one is
// given: c = (min + max) / 2, the bounding box's centre, and radius = the largest |p - c|.
export function boundingSphere(positions, transform = null) {
  const p = transform ? moved(positions, modelMatrix(transform)) : positions;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], p[i + c]); hi[c] = Math.max(hi[c], p[i + c]); }
  }
  const centre = [0, 1, 2].map((c) => (lo[c] + hi[c]) / 2);
  let r2 = 0;
  for (let i = 0; i < p.length; i += 3) {
    const dx = p[i] - centre[0], dy = p[i + 1] - centre[1], dz = p[i + 2] - centre[2];
    r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
  }
  return { centre, radius: Math.sqrt(r2) };
}

// positions (3n) through the 4x4 matrix m: m (x, y, z, 1), a new Float64Array.
function moved(positions, m) {
  const out = new Float64Array(positions.length);
  for (let i = 0; i < positions.length; i += 3) {
    for (let r = 0; r < 3; r++) out[i + r] = m[r][0] * positions[i] + m[r][1] * positions[i + 1] + m[r][2] * positions[i + 2] + m[r][3];
  }
  return out;
}

// The least distance r >= r0 along unit direction d from target t at which the eye t + r d lies
// at least `margin` outside the sphere.
export function outside(sphere, t, d, r0, margin) {
  const m = sphere.radius + margin;
  const tc = t.map((x, i) => x - sphere.centre[i]);
  const b = d[0] * tc[0] + d[1] * tc[1] + d[2] * tc[2];
  const disc = b * b - (tc[0] ** 2 + tc[1] ** 2 + tc[2] ** 2 - m * m);
  if (disc <= 0) return r0;
  const far = -b + Math.sqrt(disc), near = -b - Math.sqrt(disc);
  return r0 > near && r0 < far ? far : r0;
}
