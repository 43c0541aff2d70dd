// math/bounds.js: the bounding sphere of a mesh, the one function for it: in object space for
// the renderer's culling (gl/culling.js) and a mesh file's centring and scale (mesh/file.js),
// in world space (the mesh through the model matrix) for the camera, which never enters it
// (view/orbit.js): from inside, the view would be black. And the distances from a light to the
// object's nearest and farthest points, the attenuation plot's range (panels/plots.js).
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

// [d_min, d_max]: the distance from `point` to the nearest and the farthest point of the mesh
// (positions 3n, faces 3m) moved by transform: the farthest is a vertex, the nearest the least of
// the triangles' closest points (Ericson, Real-Time Collision Detection, 5.1.5).
export function distanceRange(positions, faces, transform, point) {
  const p = transform ? moved(positions, modelMatrix(transform)) : positions;
  let far = 0, near = Infinity;
  for (let i = 0; i < p.length; i += 3) far = Math.max(far, Math.hypot(p[i] - point[0], p[i + 1] - point[1], p[i + 2] - point[2]));
  const at = (k) => [p[3 * k], p[3 * k + 1], p[3 * k + 2]];
  for (let t = 0; t < faces.length; t += 3) {
    const q = closestOnTriangle(point, at(faces[t]), at(faces[t + 1]), at(faces[t + 2]));
    near = Math.min(near, Math.hypot(q[0] - point[0], q[1] - point[1], q[2] - point[2]));
  }
  return [near === Infinity ? 0 : near, far];
}

function closestOnTriangle(P, a, b, c) {
  const sub = (u, v) => [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
  const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const along = (o, e, s) => [o[0] + s * e[0], o[1] + s * e[1], o[2] + s * e[2]];
  const ab = sub(b, a), ac = sub(c, a), ap = sub(P, a);
  const d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const bp = sub(P, b), d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return along(a, ab, d1 / (d1 - d3));
  const cp = sub(P, c), d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return along(a, ac, d2 / (d2 - d6));
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const den = 1 / (va + vb + vc), v = vb * den, w = vc * den;
  return [a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w];
}
