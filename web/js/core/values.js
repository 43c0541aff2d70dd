// core/values.js: plain values of the page's state: a deep copy, and one value read or written at a
// path of keys (["lights", 0, "cutoff"]).

export const clone = (x) => JSON.parse(JSON.stringify(x));

export function getAt(obj, path) { return path.reduce((o, k) => (o == null ? undefined : o[k]), obj); }

export function setAt(obj, path, value) {
  const parent = getAt(obj, path.slice(0, -1));
  parent[path[path.length - 1]] = value;
}
