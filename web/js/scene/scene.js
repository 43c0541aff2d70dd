// scene/scene.js: read a scene (JSON), validate it against data/params.json, fill in the defaults.
// Validation is data, not text: validate() walks the whole scene once, puts the default where a
// value is wrong and returns every mistake as {path, code, value, allowed}, which ui/scene-wording.js words
// in the page's language. reference/scene.py walks the same file the same way and returns the
// same errors (a test compares the two). scene/scene-text.js checks a text's size and nesting first.
import { CONTRACT, PARAMS } from "./contract.js";
import { checkLimits } from "./scene-text.js";
import { SceneError } from "../ui/scene-wording.js";

export { formatError, SceneError } from "../ui/scene-wording.js";   // the scene's errors, for its users
export { parseText } from "./scene-text.js";

const LIMITS = CONTRACT.input_limits;
const GEOMETRY = CONTRACT.geometry_limits;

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
    for (const key of CONTRACT.material_table.preset_keys) {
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

// The classic OpenGL material table (data/materials.tsv), as reference/materials.py reads it:
// each of the contract's material_table.preset_keys from its columns key_r, key_g, key_b (a
// colour) or key (a number), then alpha and whether the lecture's table has it (seed).
export function parseMaterials(text) {
  const rows = text.split("\n").filter((l) => l.trim() && !l.startsWith("#")).map((l) => l.replace(/\r$/, "").split("\t"));
  const header = rows[0];
  const out = {};
  for (const row of rows.slice(1)) {
    const rec = Object.fromEntries(header.map((h, i) => [h, row[i]]));
    const f = (k) => parseFloat(rec[k]);
    const value = (k) => (header.includes(`${k}_r`) ? [f(`${k}_r`), f(`${k}_g`), f(`${k}_b`)] : f(k));
    out[rec.name] = {
      ...Object.fromEntries(CONTRACT.material_table.preset_keys.map((k) => [k, value(k)])),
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
