// math/matrices.js: model, view and projection matrices (float64, row-major 4x4 arrays of rows,
// OpenGL conventions), their inverse and a point projected through them. reference/transforms.py
// computes the same ones; tests compare the two.

import { cross, dot, normalize, sub } from "./vectors.js";

const identity = () => [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
export const radians = (d) => d * Math.PI / 180.0;

export function multiply(a, b) {
  const out = [];
  for (let i = 0; i < a.length; i++) {
    out.push([]);
    for (let j = 0; j < b[0].length; j++) {
      let s = 0;
      for (let k = 0; k < b.length; k++) s += a[i][k] * b[k][j];
      out[i].push(s);
    }
  }
  return out;
}

function rotation(axis, degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const [i, j] = [[1, 2], [2, 0], [0, 1]][axis];
  const r = identity();
  r[i][i] = c; r[i][j] = -s; r[j][i] = s; r[j][j] = c;
  return r;
}

// object -> world: translate * Rz * Ry * Rx * scale (rotation about x first).
export function modelMatrix(transform) {
  const t = identity();
  for (let c = 0; c < 3; c++) t[c][3] = transform.translate[c];
  const s = identity();
  for (let c = 0; c < 3; c++) s[c][c] = transform.scale[c];
  const [rx, ry, rz] = [0, 1, 2].map((a) => rotation(a, transform.rotate[a]));
  return multiply(multiply(multiply(multiply(t, rz), ry), rx), s);
}

// The inverse transpose of the model matrix's 3x3: normals object -> world.
export function normalMatrix(model) {
  const m = [0, 1, 2].map((i) => [0, 1, 2].map((j) => model[i][j]));
  const cof = (r, c) => {
    const rows = [0, 1, 2].filter((x) => x !== r), cols = [0, 1, 2].filter((x) => x !== c);
    const d = m[rows[0]][cols[0]] * m[rows[1]][cols[1]] - m[rows[0]][cols[1]] * m[rows[1]][cols[0]];
    return (r + c) % 2 ? -d : d;
  };
  const det = m[0][0] * cof(0, 0) + m[0][1] * cof(0, 1) + m[0][2] * cof(0, 2);
  // inverse = adjugate / det = cofactor^T / det, so its transpose is cofactor / det
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => cof(i, j) / det));
}

// world -> eye space (the camera looks down -z).
export function viewMatrix(camera) {
  const f = normalize(sub(camera.target, camera.eye));
  const s = normalize(cross(f, camera.up));
  const u = cross(s, f);
  const rows = [s, u, f.map((x) => -x)];
  const v = identity();
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) v[i][j] = rows[i][j];
    v[i][3] = -dot(rows[i], camera.eye);
  }
  return v;
}

// eye -> clip space: the OpenGL perspective frustum.
export function projectionMatrix(camera, width, height) {
  const f = 1.0 / Math.tan(radians(camera.fov_y) / 2.0);
  const n = camera.near, far = camera.far;
  const p = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
  p[0][0] = f * height / width;
  p[1][1] = f;
  p[2][2] = (far + n) / (n - far);
  p[2][3] = 2.0 * far * n / (n - far);
  p[3][2] = -1.0;
  return p;
}

// The inverse of a 4x4 matrix (rows), by Gauss-Jordan elimination with partial pivoting.
export function invert4(m) {
  const a = m.map((row, i) => [...row, ...[0, 1, 2, 3].map((j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < 4; c++) {
    let p = c;
    for (let r = c + 1; r < 4; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]];
    const d = a[c][c];
    for (let j = 0; j < 8; j++) a[c][j] /= d;
    for (let r = 0; r < 4; r++) {
      if (r === c) continue;
      const f = a[r][c];
      for (let j = 0; j < 8; j++) a[r][j] -= f * a[c][j];
    }
  }
  return a.map((row) => row.slice(4));
}

// A world point through a 4x4 matrix with the perspective divide: [x, y, z] (NDC for a
// view-projection), w.
export function projectPoint(m, p) {
  const v = [0, 1, 2, 3].map((i) => m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3]);
  return { ndc: [v[0] / v[3], v[1] / v[3], v[2] / v[3]], w: v[3] };
}

export function viewProjection(camera, width, height) {
  return multiply(projectionMatrix(camera, width, height), viewMatrix(camera));
}
