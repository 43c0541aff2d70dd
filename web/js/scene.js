// scene.js: read a scene (JSON), validate it against data/params.json, fill in the defaults.
// Validation is data, not text: validate() walks the whole scene once, puts the default where a
// value is wrong and returns every mistake as {path, code, value, allowed}; formatError() makes
// the one-line message in the page's language from the words in params.json ("messages").
// reference/scene.py walks the same file the same way and returns the same errors (a test
// compares the two). checkLimits() refuses a value nested too deep or too large first, without
// recursion.
import { CONTRACT, PARAMS } from "./contract.js";

const LIMITS = CONTRACT.input_limits;
const GEOMETRY = CONTRACT.geometry_limits;

export class SceneError extends Error {
  constructor(errors, name = "scene", lang = "en") {
    const more = errors.length > 1 ? ` (+${errors.length - 1})` : "";
    super(`${name}: ${formatError(errors[0], lang)}${more}`);
    this.errors = errors;
    this.sceneName = name;
  }
}

// ------------------------------------------------------------------------------------------
// Messages

// ["lights", 0, "cutoff"] -> "lights[0].cutoff"; [] -> "scene". A key that is empty or holds a
// control character, ".", "[", "]" or '"' is shown in JSON's quotes, so that a message stays one
// line and its path reads one way (as reference/scene.py does).
const QUOTED_KEY = /^$|[\u0000-\u001f\u007f\u2028\u2029.[\]"]/;
export function whereText(path) {
  let out = "";
  for (let p of path) {
    if (typeof p === "string" && QUOTED_KEY.test(p)) p = JSON.stringify(p);
    out += typeof p === "number" ? `[${p}]` : out ? `.${p}` : String(p);
  }
  return out || "scene";
}

// A number in a message, as reference/scene.py writes it: integers as such, the shortest digits
// that read back the same, an exponent below 1e-4 and from 1e16 ("1e-6", "1.5e+20").
export function numberText(v) {
  if (Number.isNaN(v)) return "NaN";
  if (!Number.isFinite(v)) return v > 0 ? "Infinity" : "-Infinity";
  if (Number.isInteger(v) && Math.abs(v) < 1e16) return String(v);
  if (v !== 0 && !(Math.abs(v) >= 1e-4 && Math.abs(v) < 1e16)) return v.toExponential();
  return String(v);
}

// A value as a message shows it: JSON-like, NaN and Infinity by name, cut to `limit` characters.
// Iterative, so that no value can exhaust the stack.
export function valueText(value, limit = 60) {
  const TOKEN = Symbol("token");
  const tok = (text) => ({ [TOKEN]: text });
  let out = "";
  const stack = [value];
  while (stack.length && out.length <= limit) {
    const v = stack.pop();
    if (v !== null && typeof v === "object" && TOKEN in v) out += v[TOKEN];
    else if (v === null || v === undefined || typeof v === "boolean") out += String(v === undefined ? null : v);
    else if (typeof v === "number") out += numberText(v);
    else if (typeof v === "string") out += JSON.stringify(v);
    else if (Array.isArray(v)) {
      const parts = [tok("[")];
      v.forEach((item, i) => { if (i) parts.push(tok(", ")); parts.push(item); });
      parts.push(tok("]"));
      stack.push(...parts.reverse());
    } else {
      const parts = [tok("{")];
      Object.entries(v).forEach(([k, item], i) => { if (i) parts.push(tok(", ")); parts.push(tok(`${JSON.stringify(k)}: `), item); });
      parts.push(tok("}"));
      stack.push(...parts.reverse());
    }
  }
  return out.length <= limit && !stack.length ? out : `${out.slice(0, limit)}…`;
}

const words = (group, key, lang) => PARAMS.messages[group][key][lang];
const fill = (text, fields) => text.replace(/\{(\w+)\}/g, (m, k) => (k in fields ? fields[k] : m));

// What is allowed, in words: {kind: "number", min: 0, max: 90, also: [180]} ->
// "a number in [0, 90], or exactly 180".
export function allowedText(allowed, lang = "en") {
  const w = (key) => words("allowed", key, lang);
  const kind = allowed.kind;
  if (kind === "number" || kind === "integer" || kind === "vector") {
    let text = w(kind);
    if (allowed.min !== undefined && allowed.max !== undefined) text += " " + fill(w("range"), { min: numberText(allowed.min), max: numberText(allowed.max) });
    else if (allowed.min !== undefined) text += " " + fill(w("at_least"), { min: numberText(allowed.min) });
    if (allowed.min_abs !== undefined) text += " " + fill(w("min_abs"), { min_abs: numberText(allowed.min_abs) });
    for (const extra of allowed.also || []) text += fill(w("or_exactly"), { also: numberText(extra) });
    return text;
  }
  if (kind === "keys" || kind === "one_of") {
    return fill(w(kind), { values: allowed.values.map((v) => (kind === "keys" ? v : JSON.stringify(v))).join(", ") });
  }
  if (kind === "list") return fill(w("list"), { max_items: allowed.max_items });
  if (kind === "string") return fill(w("string"), { max_length: allowed.max_length });
  return w(kind);
}

// The one-line message of a structured error, in "it" or "en".
export function formatError(error, lang = "en") {
  const allowed = error.allowed || {};
  const fields = {};
  for (const [k, v] of Object.entries(allowed)) if (k !== "kind") fields[k] = typeof v === "number" ? numberText(v) : v;
  const text = words("errors", error.code, lang);
  if (text.includes("{allowed}")) fields.allowed = allowedText(allowed, lang);
  if (allowed.shape) fields.shape = CONTRACT.shapes[allowed.shape].label[lang];
  fields.where = whereText(error.path);
  fields.value = error.raw ? String(error.value) : valueText(error.value);
  return fill(text, fields);
}

// ------------------------------------------------------------------------------------------
// Limits of any input, checked first and without recursion

// [] or [one error]: the first place where `raw` is nested deeper than max_depth, holds more
// than max_values values, or a string longer than max_string_length.
export function checkLimits(raw) {
  const stack = [[raw, [], 0]];
  let count = 0;
  while (stack.length) {
    const [value, path, depth] = stack.pop();
    if (++count > LIMITS.max_values) return [{ path: [], code: "too_many_values", value: null, allowed: { kind: "size", max_values: LIMITS.max_values } }];
    if (value !== null && typeof value === "object") {
      if (depth >= LIMITS.max_depth) return [{ path, code: "too_deep", value: null, allowed: { kind: "depth", max_depth: LIMITS.max_depth } }];
      const entries = Array.isArray(value) ? value.map((v, i) => [i, v]) : Object.entries(value);
      for (const [k, v] of entries) stack.push([v, [...path, k], depth + 1]);
    } else if (typeof value === "string" && value.length > LIMITS.max_string_length) {
      return [{ path, code: "too_long", value: value.length, allowed: { kind: "string", max_length: LIMITS.max_string_length } }];
    }
  }
  return [];
}

// {raw, errors} of a scene's JSON text: its size and nesting are checked before JSON.parse.
export function parseText(text) {
  const size = new TextEncoder().encode(text).length;
  if (size > LIMITS.max_bytes) return { raw: null, errors: [{ path: [], code: "too_large", value: size, allowed: { kind: "size", max_bytes: LIMITS.max_bytes } }] };
  let depth = 0, deepest = 0, inString = false, escaped = false;
  for (const ch of text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (ch === "\\") escaped = true;
      else if (ch === '"') inString = false;
    } else if (ch === '"') inString = true;
    else if (ch === "[" || ch === "{") deepest = Math.max(deepest, ++depth);
    else if (ch === "]" || ch === "}") depth--;
  }
  if (deepest > LIMITS.max_depth) return { raw: null, errors: [{ path: [], code: "too_deep", value: null, allowed: { kind: "depth", max_depth: LIMITS.max_depth } }] };
  try {
    return { raw: JSON.parse(text), errors: [] };
  } catch (e) {
    return { raw: null, errors: [{ path: [], code: "not_json", value: e.message.replace(/\s+/g, " "), raw: true, allowed: { kind: "json" } }] };
  }
}

// ------------------------------------------------------------------------------------------
// Validation: one walk over params.json's fields

class Invalid {
  constructor(code, allowed) { this.code = code; this.allowed = allowed; }
}
const isNumber = (v) => typeof v === "number";
const isObject = (v) => v !== null && typeof v === "object" && !Array.isArray(v);
const has = (o, k) => Object.prototype.hasOwnProperty.call(o, k);

// The names an enum field allows: the material table's, a list of the contract, or its own.
export function enumValues(spec, ctx) {
  if (spec.values_from === "materials") return Object.keys(ctx.materials);
  if (spec.values_from) {
    const v = CONTRACT[spec.values_from];
    return Array.isArray(v) ? v.slice() : Object.keys(v);
  }
  return spec.values.slice();
}

function checkNumber(value, spec, integer) {
  const allowed = { kind: integer ? "integer" : "number" };
  for (const k of ["min", "max", "also"]) if (has(spec, k)) allowed[k] = spec[k];
  if (!isNumber(value)) throw new Invalid("not_number", allowed);
  if (!Number.isFinite(value)) throw new Invalid("not_finite", allowed);
  if (integer && !Number.isInteger(value)) throw new Invalid("not_integer", allowed);
  if ((spec.also || []).includes(value)) return value;
  if ((has(spec, "min") && value < spec.min) || (has(spec, "max") && value > spec.max)) throw new Invalid("out_of_range", allowed);
  return value;
}

function checkVec3(value, spec, rgb) {
  const allowed = rgb ? { kind: "rgb" } : { kind: "vector" };
  if (!rgb) for (const k of ["min", "max", "min_abs"]) if (has(spec, k)) allowed[k] = spec[k];
  if (!(Array.isArray(value) && value.length === 3 && value.every(isNumber))) throw new Invalid("not_vector", allowed);
  if (!value.every(Number.isFinite)) throw new Invalid("not_finite", allowed);
  const lo = rgb ? 0 : spec.min, hi = rgb ? 1 : spec.max;
  if (value.some((v) => (lo !== undefined && v < lo) || (hi !== undefined && v > hi))) throw new Invalid("out_of_range", allowed);
  if (spec.nonzero && Math.hypot(...value) < GEOMETRY.min_length) throw new Invalid("zero_length", { kind: "vector", min_length: GEOMETRY.min_length });
  if (has(spec, "min_abs") && value.some((v) => Math.abs(v) < spec.min_abs)) throw new Invalid("too_small", allowed);
  return value.slice();
}

function checkValue(value, spec, path, errors, ctx) {
  switch (spec.type) {
    case "object": return checkObject(value, spec, path, errors, ctx);
    case "list": return checkList(value, spec, path, errors, ctx);
    case "number": return checkNumber(value, spec, false);
    case "int": return checkNumber(value, spec, true);
    case "vec3": return checkVec3(value, spec, false);
    case "rgb": return checkVec3(value, spec, true);
    case "bool":
      if (typeof value !== "boolean") throw new Invalid("not_boolean", { kind: "boolean" });
      return value;
    case "string":
      if (typeof value !== "string" || !value || value.length > LIMITS.max_string_length) throw new Invalid("not_string", { kind: "string", max_length: LIMITS.max_string_length });
      return value;
    case "enum": {
      const values = enumValues(spec, ctx);
      if (typeof value !== "string" || !values.includes(value)) throw new Invalid("not_allowed", { kind: "one_of", values });
      return value;
    }
    default: throw new Error(`params.json: unknown type ${spec.type}`);
  }
}

function checkList(value, spec, path, errors, ctx) {
  const maxItems = CONTRACT[spec.max_items_from];
  if (!Array.isArray(value)) throw new Invalid("not_list", { kind: "list", max_items: maxItems });
  if (value.length > maxItems) {
    errors.push({ path, code: "too_many_items", value: value.length, allowed: { kind: "list", max_items: maxItems } });
    value = value.slice(0, maxItems);
  }
  const out = [];
  value.forEach((item, i) => {
    try { out.push(checkValue(item, spec.item, [...path, i], errors, ctx)); } catch (e) {   // an item that is not an object is left out
      if (!(e instanceof Invalid)) throw e;
      errors.push({ path: [...path, i], code: e.code, value: item, allowed: e.allowed });
    }
  });
  return out;
}

function defaultOf(spec, ctx) {
  if (spec.type === "object") return checkObject({}, spec, [], [], ctx);
  if (spec.type === "list") return (spec.default_items || []).map((item) => checkValue(item, spec.item, [], [], ctx));
  const d = spec.default === undefined ? null : spec.default;
  return Array.isArray(d) ? d.slice() : d;
}

function checkObject(value, spec, path, errors, ctx) {
  if (!isObject(value)) throw new Invalid("not_object", { kind: "object" });
  const keys = spec.fields.map((f) => f.key);
  for (const key of Object.keys(value)) {
    if (!keys.includes(key)) errors.push({ path: [...path, key], code: "unknown_key", value: key, allowed: { kind: "keys", values: keys } });
  }
  const out = {};
  for (const field of spec.fields) {
    out[field.key] = defaultOf(field, ctx);
    if (has(value, field.key) && !(value[field.key] === null && field.default === null)) {
      try { out[field.key] = checkValue(value[field.key], field, [...path, field.key], errors, ctx); } catch (e) {
        if (!(e instanceof Invalid)) throw e;
        errors.push({ path: [...path, field.key], code: e.code, value: value[field.key], allowed: e.allowed });
      }
    }
  }
  return out;
}

// |a x b| / (|a| |b|): 0 for parallel vectors.
function sine(a, b) {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const la = Math.hypot(...a), lb = Math.hypot(...b);
  return la > 0 && lb > 0 ? Math.hypot(...c) / (la * lb) : 0;
}

// The rules that span several keys (the rest are in params.json); each puts defaults back.
function crossChecks(scene, raw, errors, ctx) {
  const defaults = defaultOf(PARAMS.scene, ctx);
  const mesh = scene.mesh, rawMesh = isObject(raw.mesh) ? raw.mesh : {};
  if (has(rawMesh, "file") && has(rawMesh, "shape")) {
    errors.push({ path: ["mesh"], code: "shape_and_file", value: null, allowed: { kind: "shape_or_file" } });
    mesh.file = null;
  }
  if (mesh.file !== null) {
    mesh.shape = null;
  } else {
    const shape = CONTRACT.shapes[mesh.shape];
    if (mesh.detail !== null && mesh.detail > shape.max_detail) {
      errors.push({ path: ["mesh", "detail"], code: "detail_out_of_range", value: mesh.detail, allowed: { kind: "integer", min: 0, max: shape.max_detail, shape: mesh.shape } });
      mesh.detail = null;
    }
    if (mesh.detail === null) mesh.detail = shape.default_detail;
  }
  let cam = scene.camera;
  let view = [0, 1, 2].map((i) => cam.target[i] - cam.eye[i]);
  if (Math.hypot(...view) < GEOMETRY.min_length) {
    errors.push({ path: ["camera"], code: "eye_is_target", value: null, allowed: { kind: "distinct_points", min_length: GEOMETRY.min_length } });
    cam.eye = defaults.camera.eye; cam.target = defaults.camera.target;
    view = [0, 1, 2].map((i) => cam.target[i] - cam.eye[i]);
  }
  if (sine(view, cam.up) < GEOMETRY.min_sine) {
    errors.push({ path: ["camera", "up"], code: "up_parallel", value: cam.up, allowed: { kind: "not_parallel" } });
    cam.up = defaults.camera.up;
    if (sine(view, cam.up) < GEOMETRY.min_sine) scene.camera = cam = defaults.camera;
  }
  if (!(cam.near < cam.far)) {
    errors.push({ path: ["camera"], code: "near_not_less_than_far", value: null, allowed: { kind: "near_far", near: cam.near, far: cam.far } });
    cam.near = defaults.camera.near; cam.far = defaults.camera.far;
  }
  // Material: the preset first, then the explicit keys override it.
  const rawMat = isObject(raw.material) ? raw.material : {};
  const mat = scene.material;
  if (mat.preset !== null) {
    const preset = ctx.materials[mat.preset];
    for (const key of ["ambient", "diffuse", "specular", "shininess"]) {
      if (!has(rawMat, key) || errors.some((e) => e.path.length === 2 && e.path[0] === "material" && e.path[1] === key)) {
        mat[key] = Array.isArray(preset[key]) ? preset[key].slice() : preset[key];
      }
    }
  }
}

// {scene, errors}: the scene always complete and valid (the default wherever raw was wrong),
// errors the structured list of what was wrong, in the order of params.json.
export function validate(raw, ctx) {
  const errors = [];
  let found = checkLimits(raw);
  while (found.length) {                // leave out each top-level key that is too large
    errors.push(...found);
    const top = found[0].path[0];
    raw = found[0].path.length && isObject(raw) ? Object.fromEntries(Object.entries(raw).filter(([k]) => k !== top)) : {};
    found = checkLimits(raw);
  }
  let scene;
  try { scene = checkObject(raw, PARAMS.scene, [], errors, ctx); } catch (e) {
    if (!(e instanceof Invalid)) throw e;
    errors.push({ path: [], code: e.code, value: raw, allowed: e.allowed });
    scene = defaultOf(PARAMS.scene, ctx);
    raw = {};
  }
  crossChecks(scene, raw, errors, ctx);
  return { scene, errors };
}

// Validate a decoded scene; any mistake throws SceneError naming `name`.
export function parseScene(raw, ctx, name = "scene", lang = "en") {
  const { scene, errors } = validate(raw, ctx);
  if (errors.length) throw new SceneError(errors, name, lang);
  return scene;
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
  const materialsText = await fetch(`${base}data/materials.tsv`).then((r) => r.text());
  return { params: PARAMS, materials: parseMaterials(materialsText) };
}
