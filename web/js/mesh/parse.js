// mesh/parse.js: OBJ, STL, PLY and OFF read into one raw form, before the rules of mesh/file.js:
//   {format, vertices: Float64Array (3n), corners: Uint32Array (3m, 0-based, in range),
//    normals: Float64Array (3k) | null, cornerNormals: Uint32Array (3m) | null}
// Polygons become fans (v0, vi, vi+1). Normals are the file's: OBJ `vn` when every face corner
// names one, PLY nx ny nz; STL facet normals are not vertex normals and are not used.
// progress(fraction) is called now and then; errors are MeshFileError (mesh/errors.js).
import { MeshFileError } from "./errors.js";

class Grow {
  constructor(Type) { this.Type = Type; this.a = new Type(4096); this.n = 0; }
  push(x) {
    if (this.n === this.a.length) { const b = new this.Type(2 * this.n); b.set(this.a); this.a = b; }
    this.a[this.n++] = x;
  }
  done() { return this.a.slice(0, this.n); }
}

const NON_FINITE_WORD = /^[+-]?(nan|inf|infinity)$/i;
// A number token; NaN for "nan"/"inf" (the rules reject those), undefined for anything else.
function num(tok) {
  const x = Number(tok);
  if (tok === undefined || tok === "") return undefined;
  if (x === x) return x;
  return NON_FINITE_WORD.test(tok) ? NaN : undefined;
}

const WS = /\s+/, INTEGER = /^[+-]?\d+$/;
function* lines(text, progress) {
  let pos = 0, next = 0;
  const len = text.length, step = Math.max(1 << 20, len / 50);
  while (pos < len) {
    let end = text.indexOf("\n", pos);
    if (end < 0) end = len;
    const line = text.slice(pos, end).trim();
    pos = end + 1;
    if (pos > next) { progress(Math.min(pos / len, 1)); next += step; }
    if (line && line[0] !== "#") yield line;
  }
}

function fan(ids, corners) {
  for (let i = 1; i + 1 < ids.length; i++) { corners.push(ids[0]); corners.push(ids[i]); corners.push(ids[i + 1]); }
}

export function parseObj(text, progress) {
  const v = new Grow(Float64Array), vn = new Grow(Float64Array);
  const corners = new Grow(Uint32Array), cornerNormals = new Grow(Uint32Array);
  let everyCorner = true;
  const bad = () => new MeshFileError("malformed", { format: "OBJ" });
  const resolve = (tok, count, kind) => {
    if (!INTEGER.test(tok)) throw bad();
    const i = Number(tok);
    const r = i > 0 ? i - 1 : count + i;         // negative: counted back from the last one read
    if (i === 0 || r < 0 || r >= count) throw new MeshFileError("index_out_of_range", { kind, count });
    return r;
  };
  for (const line of lines(text, progress)) {
    const t = line.split(WS);
    if (t[0] === "v" || t[0] === "vn") {
      const x = num(t[1]), y = num(t[2]), z = num(t[3]);
      if (x === undefined || y === undefined || z === undefined) throw bad();
      const out = t[0] === "v" ? v : vn;
      out.push(x); out.push(y); out.push(z);
    } else if (t[0] === "f") {
      if (t.length < 4) continue;                 // a face of fewer than 3 corners draws nothing
      const ids = [], nids = [];
      for (let k = 1; k < t.length; k++) {
        const parts = t[k].split("/");
        ids.push(resolve(parts[0], v.n / 3, "vertex"));
        if (parts.length > 2 && parts[2] !== "") nids.push(resolve(parts[2], vn.n / 3, "normal"));
        else everyCorner = false;
      }
      fan(ids, corners);
      if (nids.length === ids.length) fan(nids, cornerNormals);
    }
  }
  const withNormals = everyCorner && vn.n > 0 && corners.n > 0;
  return { format: "OBJ", vertices: v.done(), corners: corners.done(),
    normals: withNormals ? vn.done() : null, cornerNormals: withNormals ? cornerNormals.done() : null };
}

// Binary when the size is exactly 84 + 50 n (n from the header); else ASCII if it begins with
// "solid" and holds "facet" or "endsolid" (binary headers often begin with "solid" too); else a
// binary file shorter than its header says (truncated) or longer (malformed).
export function parseStl(bytes, progress, maxTriangles) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const n = bytes.length >= 84 ? view.getUint32(80, true) : -1;
  const head = new TextDecoder("latin1").decode(bytes.subarray(0, 5));
  if (n >= 0 && bytes.length === 84 + 50 * n) {
    if (n > maxTriangles) throw new MeshFileError("too_many_triangles", { triangles: n, max_triangles: maxTriangles });
    const vertices = new Float64Array(9 * n);
    for (let i = 0; i < n; i++) {
      const at = 84 + 50 * i + 12;
      for (let c = 0; c < 9; c++) vertices[9 * i + c] = view.getFloat32(at + 4 * c, true);
      if ((i & 0xffff) === 0) progress(i / n);
    }
    return { format: "STL", vertices, corners: identity(3 * n), normals: null, cornerNormals: null };
  }
  const text = head.toLowerCase() === "solid" ? new TextDecoder().decode(bytes) : "";
  if (!text.includes("facet") && !text.includes("endsolid")) {   // not ASCII: a binary of the wrong size
    if (n < 0 || bytes.length < 84 + 50 * n) throw new MeshFileError("truncated", { format: "STL" });
    throw new MeshFileError("malformed", { format: "STL" });
  }
  const v = new Grow(Float64Array);
  for (const line of lines(text, progress)) {
    if (!line.startsWith("vertex")) continue;
    const t = line.split(WS);
    for (let c = 1; c <= 3; c++) {
      const x = num(t[c]);
      if (x === undefined) throw new MeshFileError("malformed", { format: "STL" });
      v.push(x);
    }
  }
  if (v.n % 9 !== 0) throw new MeshFileError("malformed", { format: "STL" });
  return { format: "STL", vertices: v.done(), corners: identity(v.n / 3), normals: null, cornerNormals: null };
}

function identity(count) {
  const a = new Uint32Array(count);
  for (let i = 0; i < count; i++) a[i] = i;
  return a;
}

export function parseOff(text, progress) {
  const it = lines(text, progress);
  const bad = () => new MeshFileError("malformed", { format: "OFF" });
  const next = () => { const r = it.next(); if (r.done) throw bad(); return r.value.split("#")[0].trim().split(WS); };
  let t = next();
  if (t[0] !== "OFF") throw bad();
  t = t.length > 1 ? t.slice(1) : next();
  const nv = Number(t[0]), nf = Number(t[1]);
  if (!Number.isInteger(nv) || !Number.isInteger(nf) || nv < 0 || nf < 0) throw bad();
  const vertices = new Float64Array(3 * nv);
  for (let i = 0; i < nv; i++) {
    t = next();
    for (let c = 0; c < 3; c++) {
      const x = num(t[c]);
      if (x === undefined) throw bad();
      vertices[3 * i + c] = x;
    }
  }
  const corners = new Grow(Uint32Array);
  for (let f = 0; f < nf; f++) {
    t = next();
    const k = Number(t[0]);
    if (!Number.isInteger(k) || t.length < k + 1) throw bad();
    const ids = t.slice(1, k + 1).map(Number);
    for (const i of ids) {
      if (!Number.isInteger(i)) throw bad();
      if (i < 0 || i >= nv) throw new MeshFileError("index_out_of_range", { kind: "vertex", count: nv });
    }
    fan(ids, corners);
  }
  return { format: "OFF", vertices, corners: corners.done(), normals: null, cornerNormals: null };
}

export { parsePly } from "./ply.js";
