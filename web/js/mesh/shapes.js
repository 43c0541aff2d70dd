// mesh/shapes.js: the built-in meshes in object space, y up, exactly as reference/geometry.py
// builds them (same arithmetic, same order; tests/test_browser.py holds the two together).
// A mesh: {positions: Float64Array (3n), normals: Float64Array (3n), faces: Uint32Array (3m)}.
import { CONTRACT } from "../scene/contract.js";

function normalize3(x, y, z) {
  const length = Math.sqrt(x * x + y * y + z * z);
  return [x / length, y / length, z / length];
}

export function icosphere(detail) {
  const t = (1.0 + Math.sqrt(5.0)) / 2.0;
  let v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
    [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]].map((p) => normalize3(p[0], p[1], p[2]));
  let f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
    [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11],
    [6, 2, 10], [8, 6, 7], [9, 8, 1]];
  for (let level = 0; level < detail; level++) {
    // Every edge once, as (low, high), sorted: its midpoint becomes vertex v.length + rank.
    const n = v.length;
    const key = (a, b) => (a < b ? a * n + b : b * n + a);
    const keys = new Set();
    for (const [a, b, c] of f) { keys.add(key(a, b)); keys.add(key(b, c)); keys.add(key(c, a)); }
    const sorted = Array.from(keys).sort((p, q) => p - q);
    const rank = new Map(sorted.map((k, i) => [k, n + i]));
    const mid = sorted.map((k) => {
      const a = v[Math.floor(k / n)], b = v[k % n];
      return normalize3(a[0] + b[0], a[1] + b[1], a[2] + b[2]);
    });
    const next = [];
    for (const [a, b, c] of f) {
      const ab = rank.get(key(a, b)), bc = rank.get(key(b, c)), ca = rank.get(key(c, a));
      next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    f = next;
    v = v.concat(mid);
  }
  const positions = Float64Array.from(v.flat());
  return { positions, normals: positions.slice(), faces: Uint32Array.from(f.flat()) };
}

// Triangles of a (cells + 1)^2 vertex grid indexed i * (cells + 1) + j: per cell
// (v00, v10, v11) and (v00, v11, v01), all first triangles, then all second ones.
function gridFaces(cells) {
  const first = [], second = [];
  for (let i = 0; i < cells; i++) {
    for (let j = 0; j < cells; j++) {
      const v00 = i * (cells + 1) + j, v10 = (i + 1) * (cells + 1) + j;
      first.push(v00, v10, v10 + 1);
      second.push(v00, v10 + 1, v00 + 1);
    }
  }
  return Uint32Array.from(first.concat(second));
}

// A square [-1, 1]^2 of cells x cells quads spanned by u and v (u x v = normal), moved by
// offset * normal; triangles (v00, v10, v11) and (v00, v11, v01).
function grid(n, u, v, cells, offset) {
  const count = (cells + 1) * (cells + 1);
  const positions = new Float64Array(3 * count), normals = new Float64Array(3 * count);
  for (let i = 0; i <= cells; i++) {
    const si = -1.0 + 2.0 * i / cells;
    for (let j = 0; j <= cells; j++) {
      const sj = -1.0 + 2.0 * j / cells;
      const k = 3 * (i * (cells + 1) + j);
      for (let c = 0; c < 3; c++) {
        positions[k + c] = offset * n[c] + si * u[c] + sj * v[c];
        normals[k + c] = n[c];
      }
    }
  }
  return { positions, normals, faces: gridFaces(cells) };
}

function merge(parts) {
  const nv = parts.reduce((s, p) => s + p.positions.length, 0);
  const nf = parts.reduce((s, p) => s + p.faces.length, 0);
  const out = { positions: new Float64Array(nv), normals: new Float64Array(nv), faces: new Uint32Array(nf) };
  let pv = 0, pf = 0;
  for (const p of parts) {
    out.positions.set(p.positions, pv);
    out.normals.set(p.normals, pv);
    for (let i = 0; i < p.faces.length; i++) out.faces[pf + i] = p.faces[i] + pv / 3;
    pv += p.positions.length;
    pf += p.faces.length;
  }
  return out;
}

export function plane(detail) {
  return grid([0, 1, 0], [0, 0, 1], [1, 0, 0], 2 ** detail, 0.0);
}

const CUBE_FACES = [
  [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
  [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
  [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
];

export function cube(detail) {
  return merge(CUBE_FACES.map(([n, u, v]) => grid(n, u, v, 2 ** detail, 1.0)));
}

export const TORUS_MAJOR = 1.0, TORUS_MINOR = 0.4;

export function torus(detail) {
  const big = 6 * 2 ** detail, small = 3 * 2 ** detail;
  const positions = new Float64Array(3 * big * small), normals = new Float64Array(3 * big * small);
  for (let i = 0; i < big; i++) {
    const u = 2.0 * Math.PI * i / big, cu = Math.cos(u), su = Math.sin(u);
    for (let j = 0; j < small; j++) {
      const w = 2.0 * Math.PI * j / small, cw = Math.cos(w), sw = Math.sin(w);
      const ring = TORUS_MAJOR + TORUS_MINOR * cw;
      const k = 3 * (i * small + j);
      positions[k] = ring * cu; positions[k + 1] = TORUS_MINOR * sw; positions[k + 2] = -ring * su;
      normals[k] = cw * cu; normals[k + 1] = sw; normals[k + 2] = -cw * su;
    }
  }
  const first = [], second = [];
  for (let i = 0; i < big; i++) {
    for (let j = 0; j < small; j++) {
      const a = i * small + j, b = ((i + 1) % big) * small + j;
      const c = ((i + 1) % big) * small + (j + 1) % small, d = i * small + (j + 1) % small;
      first.push(a, b, c);
      second.push(a, c, d);
    }
  }
  return { positions, normals, faces: Uint32Array.from(first.concat(second)) };
}

// Newell's teapot file: {patches: [[16 indices, 0-based]], points: [[x, y, z]]}, z up.
export function parseTeapot(text) {
  const lines = text.split("\n").map((l) => l.trim()).filter((l) => l && !l.startsWith("#"));
  const nPatches = parseInt(lines[0], 10);
  const patches = lines.slice(1, 1 + nPatches).map((l) => l.split(",").map((i) => parseInt(i, 10) - 1));
  const nPoints = parseInt(lines[1 + nPatches], 10);
  const points = lines.slice(2 + nPatches, 2 + nPatches + nPoints).map((l) => l.split(",").map(parseFloat));
  return { patches, points };
}

function bernstein(t) {
  const s = 1.0 - t;
  return [
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
    [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t],
  ];
}

// P, dP/du, dP/dv of a patch cp[i][j] = [x, y, z] at (u, v); row index i goes with u.
function patchEval(cp, u, v) {
  const [bu, dbu] = bernstein(u), [bv, dbv] = bernstein(v);
  const p = [0, 0, 0], du = [0, 0, 0], dv = [0, 0, 0];
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      for (let c = 0; c < 3; c++) {
        p[c] += bu[i] * bv[j] * cp[i][j][c];
        du[c] += dbu[i] * bv[j] * cp[i][j][c];
        dv[c] += bu[i] * dbv[j] * cp[i][j][c];
      }
    }
  }
  return [p, du, dv];
}

const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const TEAPOT_NUDGE = 1e-3;

export function teapot(detail, teapotData) {
  const { patches } = teapotData;
  const points = teapotData.points.map(([x, y, z]) => [x, z, -y]);   // z up -> y up
  const lo = [0, 1, 2].map((c) => Math.min(...points.map((p) => p[c])));
  const hi = [0, 1, 2].map((c) => Math.max(...points.map((p) => p[c])));
  const centre = [0, 1, 2].map((c) => (lo[c] + hi[c]) / 2.0);
  let radius = 0;
  for (const p of points) {
    const dx = p[0] - centre[0], dy = p[1] - centre[1], dz = p[2] - centre[2];
    radius = Math.max(radius, Math.sqrt(dx * dx + dy * dy + dz * dz));
  }
  const scale = 1.0 / radius;
  const steps = Math.max(detail, 1);
  const parts = [];
  for (const patch of patches) {
    const cp = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => points[patch[4 * i + j]].map((x, c) => (x - centre[c]) * scale)));
    const count = (steps + 1) * (steps + 1);
    const positions = new Float64Array(3 * count), normals = new Float64Array(3 * count);
    for (let i = 0; i <= steps; i++) {
      for (let j = 0; j <= steps; j++) {
        const u = i / steps, v = j / steps;
        const [p, du, dv] = patchEval(cp, u, v);
        let n = cross(du, dv);
        if (Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) < 1e-12) {
          // A collapsed patch row: take the normal a little way towards the patch centre.
          const [, du2, dv2] = patchEval(cp, u + (0.5 - u) * TEAPOT_NUDGE * 2, v + (0.5 - v) * TEAPOT_NUDGE * 2);
          n = cross(du2, dv2);
        }
        const nn = normalize3(n[0], n[1], n[2]);
        const k = 3 * (i * (steps + 1) + j);
        for (let c = 0; c < 3; c++) { positions[k + c] = p[c]; normals[k + c] = -nn[c]; }
      }
    }
    parts.push({ positions, normals, faces: gridFaces(steps) });
  }
  return merge(parts);
}

// Each shape of the contract: how to build its mesh, and how many triangles that makes, counted
// without making them (each level halves a grid's step or splits a triangle in four).
export const SHAPES = {
  sphere: { build: (detail) => icosphere(detail), triangles: (detail) => 20 * 4 ** detail },
  plane: { build: (detail) => plane(detail), triangles: (detail) => 2 * 4 ** detail },
  cube: { build: (detail) => cube(detail), triangles: (detail) => 6 * 2 * 4 ** detail },
  torus: { build: (detail) => torus(detail), triangles: (detail) => 2 * (6 * 3) * 4 ** detail },
  teapot: { build: (detail, teapotData) => teapot(detail, teapotData),
    triangles: (detail, teapotData) => teapotData.patches.length * 2 * Math.max(detail, 1) ** 2 },
};
// (Its shapes are the contract's, in its order: tests/test_contract.py holds them to it.)

// The shapes whose mesh is closed and wound counter-clockwise seen from outside, which the
// renderer may cull (gl/culling.js): the contract's closed_shapes, tested with each shape's topology.
export const CLOSED_SHAPES = CONTRACT.closed_shapes.shapes;

function shapeMesh(meshSpec, teapotData) {
  const shape = Object.hasOwn(SHAPES, meshSpec.shape) ? SHAPES[meshSpec.shape] : null;
  if (!shape) throw new Error("mesh files are drawn by build.py (render --engine reference|app); the page draws the built-in shapes");
  return shape.build(meshSpec.detail, teapotData);
}

// How many triangles buildMesh(meshSpec) makes, counted without making them (the page says it is
// building a large mesh before it blocks: mesh/meshes.js); 0 for a mesh file.
export function triangleCount(meshSpec, teapotData) {
  const shape = Object.hasOwn(SHAPES, meshSpec.shape) ? SHAPES[meshSpec.shape] : null;
  return shape ? shape.triangles(meshSpec.detail, teapotData) : 0;
}

// The mesh of a validated scene's `mesh` section (teapotData from parseTeapot), with `closed`.
export function buildMesh(meshSpec, teapotData) {
  const mesh = shapeMesh(meshSpec, teapotData);
  mesh.closed = CLOSED_SHAPES.includes(meshSpec.shape);
  return mesh;
}

// The mesh as flat shading draws it (reference/geometry.py flat_mesh agrees): every triangle its
// own three vertices, each with the triangle's geometric normal, the cross product
// (b - a) x (c - a) divided by its length and turned round where it points against the sum of
// the three vertex normals (so that it faces outwards as they do; a zero-area triangle takes that
// sum's direction), and the triangle's centroid (a + b + c) / 3 in `centroids`.
export function flatMesh(mesh) {
  const { positions: p, normals: n, faces: f } = mesh;
  const m = f.length / 3;
  const positions = new Float64Array(9 * m), normals = new Float64Array(9 * m), centroids = new Float64Array(9 * m);
  const faces = new Uint32Array(3 * m);
  for (let t = 0; t < m; t++) {
    const ia = 3 * f[3 * t], ib = 3 * f[3 * t + 1], ic = 3 * f[3 * t + 2];
    const e1 = [p[ib] - p[ia], p[ib + 1] - p[ia + 1], p[ib + 2] - p[ia + 2]];
    const e2 = [p[ic] - p[ia], p[ic + 1] - p[ia + 1], p[ic + 2] - p[ia + 2]];
    let c = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const around = [0, 1, 2].map((k) => n[ia + k] + n[ib + k] + n[ic + k]);
    if (c[0] * around[0] + c[1] * around[1] + c[2] * around[2] < 0) c = c.map((x) => -x);
    if (c[0] === 0 && c[1] === 0 && c[2] === 0) c = around;
    const N = normalize3(c[0], c[1], c[2]);
    for (let corner = 0; corner < 3; corner++) {
      const i = 3 * f[3 * t + corner], o = 9 * t + 3 * corner;
      for (let k = 0; k < 3; k++) {
        positions[o + k] = p[i + k];
        normals[o + k] = N[k];
        centroids[o + k] = (p[ia + k] + p[ib + k] + p[ic + k]) / 3.0;
      }
      faces[3 * t + corner] = 3 * t + corner;
    }
  }
  return { positions, normals, centroids, faces, closed: mesh.closed };
}
