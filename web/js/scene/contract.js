// scene/contract.js: the enumerations and limits of data/params.json ("contract"), for the page and, as
// generated #defines, for the shaders. reference/contract.py reads the same file the same way, and
// the shaders get the same block of #defines from both (a test compares the two).

// The parameter file, loaded once for every module that imports this one (a top-level await).
export const PARAMS = await fetch(new URL("../../data/params.json", import.meta.url)).then((r) => {
  if (!r.ok) throw new Error(`cannot load data/params.json (HTTP ${r.status})`);
  return r.json();
});
export const CONTRACT = PARAMS.contract;

// The scene's field at a dotted path ("lights.cutoff": a light's item field), from `fields`.
export function fieldAt(fields, path) {
  const [head, ...rest] = path.split(".");
  const f = fields.find((x) => x.key === head);
  if (!rest.length) return f;
  return fieldAt(f.type === "list" ? f.item.fields : f.fields, rest.join("."));
}

// Name -> position in the list: the number the shaders know it by.
export const indexOf = (list) => Object.fromEntries(list.map((name, i) => [name, i]));

// 'LIGHT', 'blinn-phong' -> 'LIGHT_BLINN_PHONG'.
export const glslName = (...parts) => parts.map((p) => p.replace(/[^0-9A-Za-z]+/g, "_").toUpperCase()).join("_");

// The contract as '#define' bodies ('NAME VALUE'), in the order reference/contract.py writes them.
export function glslDefines(contract = CONTRACT) {
  return [
    `MAX_LIGHTS ${contract.max_lights}`,
    ...contract.light_types.map((n, i) => `${glslName("LIGHT", n)} ${i}`),
    ...contract.specular_models.map((n, i) => `${glslName("SPECULAR", n)} ${i}`),
    ...contract.probe_outputs.map((n, i) => `${glslName("PROBE_OUTPUT", n)} ${i}`),
  ];
}

// The defines a pitfall switches on (its key as in the URL and the menu), [] for none.
export function pitfallDefines(key, contract = CONTRACT) {
  const p = contract.pitfalls.find((x) => x.key === key);
  return p ? p.defines.slice() : [];
}
