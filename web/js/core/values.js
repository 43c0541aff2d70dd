// core/values.js: plain values of the page's state: a deep copy, and one value read or written at a
// path of keys (["lights", 0, "cutoff"]).

export const clone = (x) => JSON.parse(JSON.stringify(x));

export function getAt(obj, path) { return path.reduce((o, k) => (o == null ? undefined : o[k]), obj); }

export function setAt(obj, path, value) {
  const parent = getAt(obj, path.slice(0, -1));
  parent[path[path.length - 1]] = value;
}

// v rounded to the decimals of `step` (0.01: two), as a slider of that step gives it: toStep(0.01)(v)
// (0.2826, not 0.2825999999999999: a number box shows it whole).
export const toStep = (step) => { const digits = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9)); return (v) => Number(v.toFixed(digits)); };
