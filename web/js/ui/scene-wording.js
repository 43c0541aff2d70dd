// ui/scene-wording.js: the words of a scene's mistakes: a structured error ({path, code, value, allowed},
// made by scene/scene.js) as one line in Italian or English, with the word files' "error.<code>" and
// "allowed.<kind>". reference/wording.py writes the same lines from the same files (a test compares the two).
import { say } from "./i18n.js";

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
// control character or a line separator is shown in JSON's quotes, so that a message stays one
// line and names it (as reference/wording.py does).
const QUOTED_KEY = /^$|[\u0000-\u001f\u007f\u2028\u2029]/;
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


// What is allowed, in words: {kind: "number", min: 0, max: 90, also: [180]} ->
// "a number in [0, 90], or exactly 180".
export function allowedText(allowed, lang = "en") {
  const kind = allowed.kind;
  if (kind === "number" || kind === "integer" || kind === "vector") {
    let text = say(lang, `allowed.${kind}`);
    if (allowed.min !== undefined && allowed.max !== undefined) text += " " + say(lang, "allowed.range", { min: numberText(allowed.min), max: numberText(allowed.max) });
    else if (allowed.min !== undefined) text += " " + say(lang, "allowed.at_least", { min: numberText(allowed.min) });
    if (allowed.min_abs !== undefined) text += " " + say(lang, "allowed.min_abs", { min_abs: numberText(allowed.min_abs) });
    for (const extra of allowed.also || []) text += say(lang, "allowed.or_exactly", { also: numberText(extra) });
    return text;
  }
  if (kind === "keys" || kind === "one_of") {
    return say(lang, `allowed.${kind}`, { values: allowed.values.map((v) => (kind === "keys" ? v : JSON.stringify(v))).join(", ") });
  }
  if (kind === "list") return say(lang, "allowed.list", { max_items: allowed.max_items });
  if (kind === "string") return say(lang, "allowed.string", { max_length: allowed.max_length });
  return say(lang, `allowed.${kind}`);
}

// The one-line message of a structured error, in "it" or "en".
export function formatError(error, lang = "en") {
  const allowed = error.allowed || {};
  const fields = {};
  for (const [k, v] of Object.entries(allowed)) if (k !== "kind") fields[k] = typeof v === "number" ? numberText(v) : v;
  if (say(lang, `error.${error.code}`).includes("{allowed}")) fields.allowed = allowedText(allowed, lang);
  if (allowed.shape) fields.shape = say(lang, `shape.${allowed.shape}`);
  fields.where = whereText(error.path);
  fields.value = error.raw ? String(error.value) : valueText(error.value);
  return say(lang, `error.${error.code}`, fields);
}
