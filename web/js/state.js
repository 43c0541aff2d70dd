// state.js: the explorer's state in a URL and in scene files. A link reproduces the view exactly;
// a malformed one keeps what was valid and says what was not.
import { parseScene, SceneError } from "./scene.js";

export const clone = (x) => JSON.parse(JSON.stringify(x));

export function getAt(obj, path) { return path.reduce((o, k) => (o == null ? undefined : o[k]), obj); }
export function setAt(obj, path, value) {
  const parent = getAt(obj, path.slice(0, -1));
  parent[path[path.length - 1]] = value;
}

// "lights[0].cutoff" -> ["lights", 0, "cutoff"] (the path an error message starts with).
export function parsePath(where) {
  const out = [];
  for (const part of where.split(".")) {
    const m = part.match(/^([^[]+)((?:\[\d+\])*)$/);
    if (!m) return out;
    out.push(m[1]);
    for (const i of m[2].matchAll(/\[(\d+)\]/g)) out.push(Number(i[1]));
  }
  return out;
}

// Validate raw; where a key is wrong, drop it (its default takes over) and go on. Returns
// {scene, problems}: the scene is always valid, problems are the messages of what was dropped.
export function parseSceneLenient(raw, ctx, name) {
  const problems = [];
  let work = raw !== null && typeof raw === "object" && !Array.isArray(raw) ? clone(raw) : null;
  if (work === null) {
    problems.push(`${name}: ${JSON.stringify(raw)} is not an object; allowed: a scene object`);
    work = {};
  }
  for (let tries = 0; tries < 100; tries++) {
    try {
      return { scene: parseScene(work, ctx, name), problems };
    } catch (e) {
      if (!(e instanceof SceneError)) throw e;
      problems.push(e.message);
      const rest = e.message.slice(name.length + 2);
      const path = parsePath(rest.split(": ")[0]);
      if (!path.length || getAt(work, path) === undefined) { work = {}; continue; }
      const parent = getAt(work, path.slice(0, -1));
      if (Array.isArray(parent)) parent.splice(path[path.length - 1], 1);
      else delete parent[path[path.length - 1]];
    }
  }
  return { scene: parseScene({}, ctx, name), problems };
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
