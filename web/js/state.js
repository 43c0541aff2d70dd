// state.js: the explorer's state in a URL and in scene files. A link reproduces the view exactly;
// a malformed one keeps what was valid and says what was not (scene.js's structured errors: the
// validator has already put the default wherever a value was wrong).
import { formatError, parseText, validate } from "./scene.js";

export const clone = (x) => JSON.parse(JSON.stringify(x));

export function getAt(obj, path) { return path.reduce((o, k) => (o == null ? undefined : o[k]), obj); }
export function setAt(obj, path, value) {
  const parent = getAt(obj, path.slice(0, -1));
  parent[path[path.length - 1]] = value;
}

// The lines a user reads for these errors: "<name>: <message>", in the page's language.
export const problemLines = (errors, name, lang) => errors.map((e) => `${name}: ${formatError(e, lang)}`);

// Validate raw, keeping what is valid. Returns {scene, errors, problems}: the scene is always
// valid, errors the structured errors, problems their lines in `lang`.
export function parseSceneLenient(raw, ctx, name, lang = "en") {
  const { scene, errors } = validate(raw, ctx);
  return { scene, errors, problems: problemLines(errors, name, lang) };
}

// The same from a JSON text (a URL's, an imported file's): size and nesting checked first.
export function readSceneText(text, ctx, name, lang = "en") {
  const { raw, errors } = parseText(text);
  if (errors.length) {
    const { scene } = validate({}, ctx);
    return { scene, errors, problems: problemLines(errors, name, lang), unreadable: true };
  }
  return { ...parseSceneLenient(raw, ctx, name, lang), unreadable: false };
}

// The scene without what equals its default: what a scene file or a link needs to say.
export function minimal(value, spec) {
  if (spec.type === "object") {
    const out = {};
    for (const f of spec.fields) {
      if (value[f.key] === undefined || value[f.key] === null) continue;
      const m = minimal(value[f.key], f);
      if (m !== undefined) out[f.key] = m;
    }
    return Object.keys(out).length ? out : undefined;
  }
  if (spec.type === "list") {
    const items = value.map((item) => minimal(item, spec.item) || {});
    return JSON.stringify(items) === JSON.stringify(spec.default_items || []) ? undefined : items;
  }
  return JSON.stringify(value) === JSON.stringify(spec.default) ? undefined : value;
}

export function sceneToFile(scene, ctx) {
  return minimal(scene, ctx.params.scene) || {};
}

// The URL's hash: #s=<scene JSON>&view=...; `ui` holds the page's own settings.
export function encodeHash(scene, ui, ctx) {
  const p = new URLSearchParams();
  p.set("s", JSON.stringify(sceneToFile(scene, ctx)));
  for (const [k, v] of Object.entries(ui)) if (v !== null && v !== undefined) p.set(k, String(v));
  return "#" + p.toString();
}

export function decodeHash(hash) {
  const p = new URLSearchParams(hash.replace(/^#/, ""));
  const ui = {};
  for (const [k, v] of p.entries()) if (k !== "s") ui[k] = v;
  return { sceneText: p.get("s"), ui };
}
