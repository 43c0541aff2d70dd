// mesh/file.js: a mesh file (OBJ, STL, PLY, OFF) -> the mesh mesh/shapes.js's builders give
// ({positions: Float64Array (3n), normals: Float64Array (3n), faces: Uint32Array (3m)}), by rules
// that reference/meshfile.py applies to what trimesh reads, so both sides draw the same mesh:
//
// 1. Triangles: polygons as fans (v0, vi, vi+1). A triangle whose cross product
//    (b - a) x (c - a) is exactly zero in float64 (zero area) is dropped; none left: an error.
// 2. Positions are matched by exact float64 equality of the parsed values (-0 equals 0): one
//    vertex per distinct position, whatever the file's numbering (an STL's corners merge).
// 3. Normals. The file's (OBJ vn when every corner names one, PLY nx ny nz), each divided by its
//    length, a zero-length one replaced as below. Else: at each position the sum, over the
//    triangles that use it, of (b - a) x (c - a) (twice the area times the unit normal), divided
//    by its length; a zero sum takes its first triangle's own normal. A position with two file
//    normals becomes two vertices.
// 4. Canonical order, so that neither side's file numbering or triangle order matters: vertices
//    sorted by (x, y, z) and then by normal (nx, ny, nz); each triangle rotated (winding kept) to
//    start at its lowest vertex index; triangles sorted by (first, second, third index).
// 5. Centring and scale: the bounding box centre c = (min + max) / 2 goes to the origin and
//    every position becomes (p - c) * s with s = 1 / max |p - c|: the farthest vertex lies on
//    the unit sphere, like the built-in shapes. Normals are unchanged.
// Formats and limits (bytes and triangles) come from the caller (the contract's mesh_file); see mesh/errors.js for errors.
import { boundingSphere } from "../math/bounds.js";
import { MeshFileError } from "./errors.js";
import { parseObj, parseOff, parseStl } from "./parse.js";
import { parsePly } from "./ply.js";

export function extensionOf(name) {
  const dot = name.lastIndexOf(".");
  return dot < 0 ? "" : name.slice(dot + 1).toLowerCase();
}

// bytes: Uint8Array of the whole file; name: its file name (the extension decides the format);
// limits: the contract's mesh_file {formats, max_bytes, max_triangles} (passed in, so that the
// worker needs no fetch of params.json); progress(phase, fraction) with phase "parse" or "build".
export function parseMeshFile(bytes, name, limits, progress = () => {}) {
  const ext = extensionOf(name);
  if (!limits.formats.includes(ext)) throw new MeshFileError("unknown_format", { ext: ext ? `.${ext}` : name });
  if (bytes.length > limits.max_bytes) {
    throw new MeshFileError("too_large_bytes", { bytes: bytes.length, max_bytes: limits.max_bytes });
  }
  const p = (f) => progress("parse", f);
  const text = () => new TextDecoder().decode(bytes);
  const raw = ext === "obj" ? parseObj(text(), p) : ext === "off" ? parseOff(text(), p)
    : ext === "ply" ? parsePly(bytes, p) : parseStl(bytes, p, limits.max_triangles);
  return buildMesh(raw, limits, (f) => progress("build", f));
}

// Rows of width w in `data` (Float64Array) at the row numbers `rows`: [rank of each listed row
// among the distinct rows sorted lexicographically (Uint32Array, by position in `rows`),
// the distinct rows in that order (their row numbers)].
function canonicalRows(data, w, rows) {
  const words = new Uint32Array(data.buffer, data.byteOffset, data.length * 2);
  let size = 1;
  while (size < 2 * rows.length) size *= 2;
  const table = new Int32Array(size).fill(-1), id = new Uint32Array(rows.length);
  const reps = [];
  for (let i = 0; i < rows.length; i++) {
    const r = rows[i];
    let h = 0x9e3779b9;
    for (let k = 2 * w * r; k < 2 * w * (r + 1); k++) h = Math.imul(h ^ words[k], 0x85ebca6b) ^ (h >>> 13);
    h ^= h >>> 16; h = Math.imul(h, 0xc2b2ae35); h ^= h >>> 16;       // mix the high bits into the slot
    let slot = h & (size - 1);
    for (;;) {
      const e = table[slot];
      if (e < 0) { table[slot] = reps.length; id[i] = reps.length; reps.push(r); break; }
      const q = reps[e];
      let same = true;
      for (let c = 0; c < w && same; c++) same = data[w * q + c] === data[w * r + c];
      if (same) { id[i] = e; break; }
      slot = (slot + 1) & (size - 1);
    }
  }
  const k = reps.length, R = new Float64Array(w * k), order = new Uint32Array(k);
  for (let e = 0; e < k; e++) {
    order[e] = e;
    for (let c = 0; c < w; c++) R[w * e + c] = data[w * reps[e] + c];
  }
  order.sort((a, b) => {
    for (let c = 0; c < w; c++) {
      const x = R[w * a + c], y = R[w * b + c];
      if (x !== y) return x < y ? -1 : 1;
    }
    return 0;
  });
  const rankOf = new Uint32Array(k), sortedRows = new Uint32Array(k);
  for (let i = 0; i < k; i++) { rankOf[order[i]] = i; sortedRows[i] = reps[order[i]]; }
  for (let i = 0; i < id.length; i++) id[i] = rankOf[id[i]];
  return [id, sortedRows];
}

// Triangles (Uint32Array 3t, distinct indices < k): each rotated to start at its lowest index,
// then a stable sort by (first, second, third). -> [sorted faces, order (Uint32Array t), rotation].
function canonicalFaces(faces, k) {
  const t = faces.length / 3, rotated = new Uint32Array(3 * t), rot = new Uint8Array(t);
  for (let f = 0; f < t; f++) {
    const a = faces[3 * f], b = faces[3 * f + 1], c = faces[3 * f + 2];
    const r = a < b ? (a < c ? 0 : 2) : (b < c ? 1 : 2);
    rot[f] = r;
    for (let j = 0; j < 3; j++) rotated[3 * f + j] = faces[3 * f + (r + j) % 3];
  }
  let order = iota(t), next = new Uint32Array(t);
  const count = new Uint32Array(k + 1);
  for (let col = 2; col >= 0; col--) {            // LSD radix: stable counting sorts
    count.fill(0);
    for (let f = 0; f < t; f++) count[rotated[3 * f + col] + 1]++;
    for (let i = 0; i < k; i++) count[i + 1] += count[i];
    for (const f of order) next[count[rotated[3 * f + col]]++] = f;
    [order, next] = [next, order];
  }
  const sorted = new Uint32Array(3 * t), rotation = new Uint8Array(t);
  for (let i = 0; i < t; i++) {
    const f = order[i];
    sorted[3 * i] = rotated[3 * f]; sorted[3 * i + 1] = rotated[3 * f + 1]; sorted[3 * i + 2] = rotated[3 * f + 2];
    rotation[i] = rot[f];
  }
  return [sorted, order, rotation];
}

function iota(n) {
  const a = new Uint32Array(n);
  for (let i = 0; i < n; i++) a[i] = i;
  return a;
}

// (b - a) x (c - a) of the triangles `faces` (indices into positions p) -> out (Float64Array 3t).
function crossAll(p, faces, out = new Float64Array(faces.length)) {
  for (let f = 0; f < faces.length; f += 3) {
    const a = 3 * faces[f], b = 3 * faces[f + 1], c = 3 * faces[f + 2];
    const e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
    const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
    out[f] = e1y * e2z - e1z * e2y; out[f + 1] = e1z * e2x - e1x * e2z; out[f + 2] = e1x * e2y - e1y * e2x;
  }
  return out;
}

// The rules above, on mesh/parse.js's raw form.
export function buildMesh(raw, limits, progress = () => {}) {
  const { vertices, corners, normals: fileNormals, cornerNormals } = raw;
  const m = corners.length / 3;
  if (m === 0) throw new MeshFileError("empty");
  if (m > limits.max_triangles) throw new MeshFileError("too_many_triangles", { triangles: m, max_triangles: limits.max_triangles });
  for (let i = 0; i < corners.length; i++) {
    const v = 3 * corners[i];
    if (!Number.isFinite(vertices[v]) || !Number.isFinite(vertices[v + 1]) || !Number.isFinite(vertices[v + 2])) throw new MeshFileError("non_finite");
    if (cornerNormals) {
      const n = 3 * cornerNormals[i];
      if (!Number.isFinite(fileNormals[n]) || !Number.isFinite(fileNormals[n + 1]) || !Number.isFinite(fileNormals[n + 2])) throw new MeshFileError("non_finite");
    }
  }
  for (let i = 0; i < vertices.length; i++) vertices[i] += 0;    // -0 -> 0
  progress(0.1);
  // 2. distinct positions, sorted; corner -> position rank
  const [cornerPos, posRows] = canonicalRows(vertices, 3, corners);
  const k = posRows.length, upos = new Float64Array(3 * k);
  posRows.forEach((r, i) => upos.set(vertices.subarray(3 * r, 3 * r + 3), 3 * i));
  progress(0.4);
  // 1. drop zero-area triangles
  const area = crossAll(upos, cornerPos);
  let t = 0;
  const keep = new Uint32Array(m);
  for (let f = 0; f < m; f++) if (area[3 * f] !== 0 || area[3 * f + 1] !== 0 || area[3 * f + 2] !== 0) keep[t++] = f;
  if (t === 0) throw new MeshFileError("degenerate", { triangles: m });
  const kept = new Uint32Array(3 * t);
  for (let i = 0; i < t; i++) for (let j = 0; j < 3; j++) kept[3 * i + j] = cornerPos[3 * keep[i] + j];
  let [faces, order, rotation] = canonicalFaces(kept, k);
  progress(0.6);
  // 3. computed normals, summed in canonical triangle order
  const acc = new Float64Array(3 * k), first = new Int32Array(k).fill(-1), faceN = crossAll(upos, faces);
  for (let f = 0; f < t; f++) {
    for (let j = 0; j < 3; j++) {
      const v = faces[3 * f + j];
      if (first[v] < 0) first[v] = f;
      for (let c = 0; c < 3; c++) acc[3 * v + c] += faceN[3 * f + c];
    }
  }
  const computed = new Float64Array(3 * k);
  for (let v = 0; v < k; v++) {
    if (first[v] < 0) continue;
    let x = acc[3 * v], y = acc[3 * v + 1], z = acc[3 * v + 2];
    if (x === 0 && y === 0 && z === 0) { const f = first[v]; x = faceN[3 * f]; y = faceN[3 * f + 1]; z = faceN[3 * f + 2]; }
    const length = Math.sqrt(x * x + y * y + z * z);
    computed[3 * v] = x / length + 0; computed[3 * v + 1] = y / length + 0; computed[3 * v + 2] = z / length + 0;
  }
  progress(0.8);
  let positions, normals;
  if (!cornerNormals) {
    // only the positions some kept triangle uses, renumbered in the same order
    const newIndex = new Int32Array(k).fill(-1);
    let n = 0;
    for (let v = 0; v < k; v++) if (first[v] >= 0) newIndex[v] = n++;
    positions = new Float64Array(3 * n); normals = new Float64Array(3 * n);
    for (let v = 0; v < k; v++) {
      if (newIndex[v] < 0) continue;
      positions.set(upos.subarray(3 * v, 3 * v + 3), 3 * newIndex[v]);
      normals.set(computed.subarray(3 * v, 3 * v + 3), 3 * newIndex[v]);
    }
    for (let i = 0; i < faces.length; i++) faces[i] = newIndex[faces[i]];
  } else {
    // per corner (position rank, unit file normal): the distinct pairs become the vertices
    const rows = new Float64Array(4 * 3 * t);
    for (let i = 0; i < t; i++) {
      const f = keep[order[i]];
      for (let j = 0; j < 3; j++) {
        const corner = 3 * f + (rotation[i] + j) % 3, pos = faces[3 * i + j], q = 3 * cornerNormals[corner];
        let x = fileNormals[q], y = fileNormals[q + 1], z = fileNormals[q + 2];
        const length = Math.sqrt(x * x + y * y + z * z);
        if (length > 0) { x /= length; y /= length; z /= length; } else [x, y, z] = computed.subarray(3 * pos, 3 * pos + 3);
        rows.set([pos, x + 0, y + 0, z + 0], 4 * (3 * i + j));
      }
    }
    const [cornerVertex, vertexRows] = canonicalRows(rows, 4, iota(3 * t));
    positions = new Float64Array(3 * vertexRows.length); normals = new Float64Array(3 * vertexRows.length);
    vertexRows.forEach((r, i) => {
      positions.set(upos.subarray(3 * rows[4 * r], 3 * rows[4 * r] + 3), 3 * i);
      normals.set(rows.subarray(4 * r + 1, 4 * r + 4), 3 * i);
    });
    [faces] = canonicalFaces(cornerVertex, vertexRows.length);
  }
  progress(0.9);
  centreAndScale(positions);
  progress(1);
  return { positions, normals, faces, info: { format: raw.format, fileNormals: Boolean(cornerNormals), dropped: m - t } };
}

// 5. (p - c) * s, c the bounding box centre, s = 1 / (largest |p - c|), in place: c and that
// largest distance are the bounding sphere's (math/bounds.js).
function centreAndScale(p) {
  const { centre, radius } = boundingSphere(p);
  const scale = 1.0 / radius;
  for (let i = 0; i < p.length; i += 3) for (let c = 0; c < 3; c++) p[i + c] = (p[i + c] - centre[c]) * scale;
}

// The page's entry point: parse `bytes` (ArrayBuffer, handed over) in mesh/worker.js.
// -> Promise of the mesh; rejects with a MeshFileError. onProgress(phase, fraction).
export function loadMeshFile(bytes, name, limits, onProgress = () => {}) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
    const done = () => worker.terminate();
    worker.onmessage = ({ data }) => {
      if (data.type === "progress") onProgress(data.phase, data.fraction);
      else if (data.type === "mesh") { done(); resolve(data.mesh); }
      else { done(); reject(new MeshFileError(data.error.code, data.error.data)); }
    };
    worker.onerror = (e) => { done(); reject(new MeshFileError("malformed", { format: extensionOf(name).toUpperCase() || name })); e.preventDefault(); };
    worker.postMessage({ bytes, name, limits }, [bytes]);
  });
}
