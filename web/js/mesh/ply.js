// mesh/ply.js: PLY, ASCII or binary little-endian, into mesh/parse.js's raw form. The vertex
// element gives x y z (and nx ny nz when all three are there), the face element its list
// vertex_indices (or vertex_index); every other element and property is read past.
import { MeshFileError } from "./errors.js";

const TYPES = {
  char: [1, "getInt8"], int8: [1, "getInt8"], uchar: [1, "getUint8"], uint8: [1, "getUint8"],
  short: [2, "getInt16"], int16: [2, "getInt16"], ushort: [2, "getUint16"], uint16: [2, "getUint16"],
  int: [4, "getInt32"], int32: [4, "getInt32"], uint: [4, "getUint32"], uint32: [4, "getUint32"],
  float: [4, "getFloat32"], float32: [4, "getFloat32"], double: [8, "getFloat64"], float64: [8, "getFloat64"],
};

function readHeader(bytes) {
  const bad = () => new MeshFileError("malformed", { format: "PLY" });
  const probe = new TextDecoder("latin1").decode(bytes.subarray(0, Math.min(bytes.length, 1 << 16)));
  const m = /end_header[ \t]*\r?\n/.exec(probe);
  if (!probe.startsWith("ply") || !m) throw bad();
  const lines = probe.slice(0, m.index).split(/\r?\n/).map((l) => l.trim()).filter(Boolean);
  let format = null;
  const elements = [];
  for (const line of lines.slice(1)) {
    const t = line.split(/\s+/);
    if (t[0] === "format") format = t[1];
    else if (t[0] === "element") elements.push({ name: t[1], count: Number(t[2]), props: [] });
    else if (t[0] === "property") {
      const el = elements[elements.length - 1];
      if (!el) throw bad();
      const prop = t[1] === "list" ? { name: t[4], list: TYPES[t[2]], type: TYPES[t[3]] } : { name: t[2], type: TYPES[t[1]] };
      if (!prop.type || (t[1] === "list" && !prop.list)) throw bad();
      el.props.push(prop);
    } else if (t[0] !== "comment" && t[0] !== "obj_info") throw bad();
  }
  if (format !== "ascii" && format !== "binary_little_endian") {
    if (format) throw new MeshFileError("unknown_format", { ext: `PLY ${format}` });
    throw bad();
  }
  if (elements.some((e) => !Number.isInteger(e.count) || e.count < 0)) throw bad();
  return { format, elements, start: m.index + m[0].length };
}

// Readers that walk the body item by item: scalar() and list() -> the next value(s).
function binaryReader(bytes, start) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = start;
  const read = ([size, getter]) => {
    if (at + size > bytes.length) throw new MeshFileError("truncated", { format: "PLY" });
    const x = view[getter](at, true);
    at += size;
    return x;
  };
  return { read, fraction: () => at / bytes.length };
}

function asciiReader(bytes, start) {
  const tokens = new TextDecoder().decode(bytes.subarray(start)).trim().split(/\s+/);
  let at = 0;
  const read = () => {
    if (at >= tokens.length || tokens[at] === "") throw new MeshFileError("malformed", { format: "PLY" });
    const tok = tokens[at++];
    const x = Number(tok);
    if (x !== x && !/^[+-]?(nan|inf|infinity)$/i.test(tok)) throw new MeshFileError("malformed", { format: "PLY" });
    return x;
  };
  return { read, fraction: () => at / tokens.length };
}

export function parsePly(bytes, progress) {
  const { format, elements, start } = readHeader(bytes);
  const reader = format === "ascii" ? asciiReader(bytes, start) : binaryReader(bytes, start);
  let vertices = null, normals = null, nv = 0;
  const corners = [];
  for (const el of elements) {
    const names = el.props.map((p) => p.name);
    const col = (n) => names.indexOf(n);
    const isVertex = el.name === "vertex", isFace = el.name === "face";
    const xyz = [col("x"), col("y"), col("z")], nxyz = [col("nx"), col("ny"), col("nz")];
    const listAt = Math.max(col("vertex_indices"), col("vertex_index"));
    if (isVertex) {
      if (xyz.includes(-1)) throw new MeshFileError("malformed", { format: "PLY" });
      nv = el.count;
      vertices = new Float64Array(3 * nv);
      if (!nxyz.includes(-1)) normals = new Float64Array(3 * nv);
    }
    const row = new Array(el.props.length);
    for (let i = 0; i < el.count; i++) {
      for (let p = 0; p < el.props.length; p++) {
        const prop = el.props[p];
        if (prop.list) {
          const k = reader.read(prop.list);
          const items = new Array(k);
          for (let j = 0; j < k; j++) items[j] = reader.read(prop.type);
          row[p] = items;
        } else row[p] = reader.read(prop.type);
      }
      if (isVertex) {
        for (let c = 0; c < 3; c++) vertices[3 * i + c] = row[xyz[c]];
        if (normals) for (let c = 0; c < 3; c++) normals[3 * i + c] = row[nxyz[c]];
      } else if (isFace && listAt >= 0) {
        const ids = row[listAt];
        for (const v of ids) {
          if (!Number.isInteger(v) || v < 0 || v >= nv) throw new MeshFileError("index_out_of_range", { kind: "vertex", count: nv });
        }
        for (let j = 1; j + 1 < ids.length; j++) corners.push(ids[0], ids[j], ids[j + 1]);
      }
      if ((i & 0x3fff) === 0) progress(reader.fraction());
    }
  }
  if (!vertices) throw new MeshFileError("malformed", { format: "PLY" });
  const c = Uint32Array.from(corners);
  return { format: "PLY", vertices, corners: c, normals, cornerNormals: normals ? c : null };
}
