// scene.js: read a scene (JSON), validate it against data/params.json, fill in the defaults.
// reference/scene.py applies the same rules to the same file, with the same messages.

export class SceneError extends Error {}

// The names an enum field allows: the material table's, a list of the contract, or its own.
export function enumValues(spec, ctx) {
  if (spec.values_from === "materials") return Object.keys(ctx.materials);
  if (spec.values_from) {
    const v = ctx.params.contract[spec.values_from];
    return Array.isArray(v) ? v.slice() : Object.keys(v);
  }
  return spec.values;
}

// A value as the messages show it (reference/scene.py's _fmt writes it the same way).
function fmt(v) {
  if (Array.isArray(v)) return `[${v.map(fmt).join(", ")}]`;
  if (v !== null && typeof v === "object") return `{${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${fmt(x)}`).join(", ")}}`;
  if (typeof v === "number") return Number.isFinite(v) ? String(v) : "null";
  return JSON.stringify(v === undefined ? null : v);
}
const isNumber = (v) => typeof v === "number" && Number.isFinite(v);
const join = (where, key) => (where ? `${where}.${key}` : key);

function rangeText(spec) {
  const lo = spec.min, hi = spec.max;
  let text = "";
  if (lo !== undefined && hi !== undefined) text = `in [${fmt(lo)}, ${fmt(hi)}]`;
  else if (lo !== undefined) text = `>= ${fmt(lo)}`;
  else if (hi !== undefined) text = `<= ${fmt(hi)}`;
  for (const extra of spec.also || []) text += `, or exactly ${fmt(extra)}`;
  return text;
}

function checkNumber(value, spec, where, integer) {
  const kind = integer ? "an integer" : "a number";
  const allowed = `${kind} ${rangeText(spec)}`.trim();
  if (!isNumber(value) || (integer && !Number.isInteger(value))) {
    throw new SceneError(`${where}: ${fmt(value)} is not ${kind}; allowed: ${allowed}`);
  }
  if ((spec.also || []).includes(value)) return value;
  if ((spec.min !== undefined && value < spec.min) || (spec.max !== undefined && value > spec.max)) {
    throw new SceneError(`${where}: ${fmt(value)} is out of range; allowed: ${allowed}`);
  }
  return value;
}

function checkVec3(value, spec, where, rgb) {
  let what = rgb ? "an RGB triple [r, g, b] of numbers in [0, 1]" : "a list of 3 numbers [x, y, z]";
  if (spec.min !== undefined && !rgb) what = `a list of 3 numbers, each >= ${fmt(spec.min)}`;
  if (!(Array.isArray(value) && value.length === 3 && value.every(isNumber))) {
    throw new SceneError(`${where}: ${fmt(value)} is not ${what}`);
  }
  const lo = rgb ? 0 : spec.min, hi = rgb ? 1 : spec.max;
  for (const v of value) {
    if ((lo !== undefined && v < lo) || (hi !== undefined && v > hi)) {
      throw new SceneError(`${where}: ${fmt(value)} is out of range; allowed: ${what}`);
    }
  }
  if (spec.nonzero && value.every((v) => v === 0)) {
    throw new SceneError(`${where}: ${fmt(value)} has zero length; allowed: any non-zero vector`);
  }
  if (spec.nonzero_components && value.some((v) => v === 0)) {
    throw new SceneError(`${where}: ${fmt(value)} has a zero component; allowed: non-zero numbers`);
  }
  return value.slice();
}

function checkValue(value, spec, where, ctx) {
  switch (spec.type) {
    case "object": return checkObject(value, spec, where, ctx);
    case "list": {
      if (!Array.isArray(value)) {
        throw new SceneError(`${where}: ${fmt(value)} is not a list; allowed: a list of up to ${ctx.params.contract[spec.max_items_from]} objects`);
      }
      if (value.length > ctx.params.contract[spec.max_items_from]) {
        throw new SceneError(`${where}: ${value.length} items; allowed: at most ${ctx.params.contract[spec.max_items_from]}`);
      }
      return value.map((item, i) => checkValue(item, spec.item, `${where}[${i}]`, ctx));
    }
    case "number": return checkNumber(value, spec, where, false);
    case "int": return checkNumber(value, spec, where, true);
    case "vec3": return checkVec3(value, spec, where, false);
    case "rgb": return checkVec3(value, spec, where, true);
    case "bool":
      if (typeof value !== "boolean") throw new SceneError(`${where}: ${fmt(value)} is not a boolean; allowed: true or false`);
      return value;
    case "string":
      if (typeof value !== "string" || !value) throw new SceneError(`${where}: ${fmt(value)} is not a non-empty string`);
      return value;
    case "enum": {
      const values = enumValues(spec, ctx);
      if (!values.includes(value)) {
        throw new SceneError(`${where}: ${fmt(value)} is not allowed; allowed: ${values.map(fmt).join(", ")}`);
      }
      return value;
    }
    default: throw new Error(`params.json: unknown type ${spec.type}`);
  }
}

function defaultOf(spec, ctx) {
  if (spec.type === "object") return checkObject({}, spec, "", ctx);
  if (spec.type === "list") return (spec.default_items || []).map((item) => checkValue(item, spec.item, "", ctx));
  const d = spec.default === undefined ? null : spec.default;
  return Array.isArray(d) ? d.slice() : d;
}

function checkObject(value, spec, where, ctx) {
  if (value === null || typeof value !== "object" || Array.isArray(value)) {
    throw new SceneError(`${where || "scene"}: ${fmt(value)} is not an object`);
  }
  const keys = spec.fields.map((f) => f.key);
  for (const key of Object.keys(value)) {
    if (!keys.includes(key)) throw new SceneError(`${join(where, key)}: unknown key; allowed: ${keys.join(", ")}`);
  }
  const out = {};
  for (const field of spec.fields) {
    const given = Object.prototype.hasOwnProperty.call(value, field.key);
    if (given && !(value[field.key] === null && field.default === null)) {
      out[field.key] = checkValue(value[field.key], field, join(where, field.key), ctx);
    } else {
      out[field.key] = defaultOf(field, ctx);
    }
  }
  return out;
}

function field(spec, key) {
  return spec.fields.find((f) => f.key === key);
}

function crossChecks(scene, raw, ctx) {
  const detailSpec = field(field(ctx.params.scene, "mesh"), "detail");
  const mesh = scene.mesh, rawMesh = raw.mesh || {};
  if ("file" in rawMesh && "shape" in rawMesh) throw new SceneError("mesh: both 'shape' and 'file' given; allowed: one of them");
  if (mesh.file !== null) {
    mesh.shape = null;
  } else {
    const shape = ctx.params.contract.shapes[mesh.shape];
    const cap = shape.max_detail;
    if (mesh.detail === null) mesh.detail = shape.default_detail;
    else if (mesh.detail > cap) {
      throw new SceneError(`mesh.detail: ${mesh.detail} is out of range for a ${mesh.shape}; allowed: an integer in [0, ${cap}]`);
    }
  }
  const cam = scene.camera;
  const view = [0, 1, 2].map((i) => cam.target[i] - cam.eye[i]);
  if (view.every((v) => v === 0)) throw new SceneError("camera: eye and target are the same point; allowed: distinct points");
  const up = cam.up;
  const cross = [view[1] * up[2] - view[2] * up[1], view[2] * up[0] - view[0] * up[2], view[0] * up[1] - view[1] * up[0]];
  if (cross.every((c) => Math.abs(c) < 1e-12)) throw new SceneError("camera.up: parallel to the view direction; allowed: any other direction");
  if (!(cam.near < cam.far)) throw new SceneError(`camera: near ${fmt(cam.near)} is not less than far ${fmt(cam.far)}`);
  const rawMat = raw.material || {};
  const mat = scene.material;
  if (mat.preset !== null) {
    const preset = ctx.materials[mat.preset];
    for (const key of ["ambient", "diffuse", "specular", "shininess"]) {
      if (!(key in rawMat)) mat[key] = Array.isArray(preset[key]) ? preset[key].slice() : preset[key];
    }
  }
}

// Validate a decoded scene; ctx = {params, materials}. Throws SceneError naming `name`.
export function parseScene(raw, ctx, name = "scene") {
  try {
    const scene = checkObject(raw, ctx.params.scene, "", ctx);
    crossChecks(scene, raw, ctx);
    return scene;
  } catch (e) {
    if (e instanceof SceneError) throw new SceneError(`${name}: ${e.message}`);
    throw e;
  }
}

// The classic OpenGL material table (data/materials.tsv), as reference/materials.py reads it.
export function parseMaterials(text) {
  const rows = text.split("\n").filter((l) => l.trim() && !l.startsWith("#")).map((l) => l.replace(/\r$/, "").split("\t"));
  const header = rows[0];
  const out = {};
  for (const row of rows.slice(1)) {
    const rec = Object.fromEntries(header.map((h, i) => [h, row[i]]));
    const f = (k) => parseFloat(rec[k]);
    out[rec.name] = {
      ambient: [f("ambient_r"), f("ambient_g"), f("ambient_b")],
      diffuse: [f("diffuse_r"), f("diffuse_g"), f("diffuse_b")],
      specular: [f("specular_r"), f("specular_g"), f("specular_b")],
      shininess: f("shininess"),
      alpha: f("alpha"),
      lecture: rec.seed === "yes",
    };
  }
  return out;
}

export async function loadContext(base = "") {
  const [params, materialsText] = await Promise.all([
    fetch(`${base}data/params.json`).then((r) => r.json()),
    fetch(`${base}data/materials.tsv`).then((r) => r.text()),
  ]);
  return { params, materials: parseMaterials(materialsText) };
}
