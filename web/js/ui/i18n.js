// ui/i18n.js: the page's words, one file per language (i18n/<lang>.json, those index.html preloads:
// i18n/it.json, i18n/en.json), every word the page shows: its own, the values', the materials', the
// parameters' ("param.<path>"), the shapes', the pitfalls' and the validators' messages. The lecture's
// terms: ambiente, riflessione diffusa, riflessione speculare, emissione. A word with {names} in it is a
// template: say(lang, key, {name: value}) fills it in. The lesson's captions are lesson/lesson.json's.

// The languages: the word files index.html preloads, each read once (a top-level await).
const FILES = [...document.querySelectorAll('link[rel="preload"][href^="i18n/"]')].map((l) => l.getAttribute("href"));
const WORDS = Object.fromEntries(await Promise.all(FILES.map(async (href) => {
  const r = await fetch(new URL(href, document.baseURI));
  if (!r.ok) throw new Error(`cannot load ${href} (HTTP ${r.status})`);
  return [href.replace(/^i18n\/|\.json$/g, ""), await r.json()];
})));

export const LANGUAGES = Object.keys(WORDS);

// The language a visit opens in where its link says none: the one chosen on an earlier visit (kept
// in this browser), else the first of the browser's languages the page has, else null (the
// settings' default: the lecture's Italian). Storage may be refused (a private window, file://).
const CHOSEN = "lighting-explorer.lang";
export function preferredLanguage() {
  let chosen = null;
  try { chosen = localStorage.getItem(CHOSEN); } catch { /* no storage: the browser's language */ }
  if (LANGUAGES.includes(chosen)) return chosen;
  const asked = (navigator.languages || [navigator.language]).map((l) => String(l).slice(0, 2).toLowerCase());
  return asked.find((l) => LANGUAGES.includes(l)) || null;
}
export function rememberLanguage(lang) {
  try { localStorage.setItem(CHOSEN, lang); } catch { /* kept for this visit only */ }
}

// The page's words for `key` in `lang`, with each {name} replaced by args[name]. A key missing is
// a fault of the page (tests/test_words.py holds every language to every key used), never shown.
export function say(lang, key, args = {}) {
  const text = (WORDS[lang] || {})[key];
  if (text === undefined) throw new Error(`no words for "${key}" in "${lang}"`);
  return text.replace(/\{(\w+)\}/g, (whole, name) => (name in args ? String(args[name]) : whole));
}

// say bound to a language: words(key, args), for a module that words many things at once.
export const wordsIn = (lang) => (key, args) => say(lang, key, args);

// The words for value `value` of the field `key` (a scene field's key: "type", "shape", "preset", ...),
// with the lecture's words: luci direzionali, posizionali, spot (faretti).
export function valueWords(lang, key, value) {
  if (key === "shape") return say(lang, `shape.${value}`);
  if (key === "preset") return say(lang, `material.${value}`);
  return say(lang, `value.${key}.${value}`);
}

// A text with the equation's symbols as the lecture writes them: "k_a" as k with a subscript a (a
// <sub>), one letter before the "_" (so ADD_EACH_LIGHT stays as it is). The nodes, for append().
const SYMBOL = /(?<![A-Za-z_])([A-Za-zθ])_([a-z0-9]{1,2})(?![A-Za-z0-9_])/g;
export function subscripted(text) {
  const nodes = [];
  let at = 0;
  for (const m of text.matchAll(SYMBOL)) {
    const sub = document.createElement("sub");
    sub.textContent = m[2];
    nodes.push(text.slice(at, m.index) + m[1], sub);
    at = m.index + m[0].length;
  }
  nodes.push(text.slice(at));
  return nodes;
}
