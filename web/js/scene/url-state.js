// scene/url-state.js: the explorer's state in a URL and in scene files: a link reproduces the view exactly
// (scene/io.js reads and writes it; scene/scene.js validates what comes in).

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
