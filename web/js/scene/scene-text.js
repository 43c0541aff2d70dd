// scene/scene-text.js: a scene's text and value before validation: its size, nesting and strings are
// checked first, without recursion (contract.input_limits), so that no input can exhaust the stack
// or the memory. reference/scenetext.py does the same.
import { CONTRACT } from "./contract.js";

const LIMITS = CONTRACT.input_limits;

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
