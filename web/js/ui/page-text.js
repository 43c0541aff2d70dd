// ui/page-text.js: the page's fixed words in its language: every element with data-t (a key of
// the word files, ui/i18n.js), the view bar's menus (the views and comparisons are CONTRACT's, each
// worded by its value), the languages (each named in its own words), the pitfalls' names.
import { LANGUAGES, say } from "./i18n.js";
import { CONTRACT } from "../scene/contract.js";

// A menu's options anew: [value, words] each, the value chosen kept.
function fill(select, options, first = []) {
  const value = select.value;
  select.replaceChildren(...first, ...options.map(([v, text]) => {
    const o = document.createElement("option");
    o.value = v;
    o.textContent = text;
    return o;
  }));
  select.value = value;
}

export function showPageText(lang) {
  document.documentElement.lang = lang;
  for (const e of document.querySelectorAll("[data-t]")) e.textContent = say(lang, e.dataset.t);
  for (const e of document.querySelectorAll("[data-t-title]")) e.title = say(lang, e.dataset.tTitle);
  for (const e of document.querySelectorAll("[data-t-label]")) e.setAttribute("aria-label", say(lang, e.dataset.tLabel));
  fill(document.querySelector("#view-mode"), CONTRACT.views.map((v) => [v, say(lang, `view.${v}`)]));
  fill(document.querySelector("#compare"), CONTRACT.compares.map((c) => [c, say(lang, `compare.${c}`)]));
  // the top bar's switch: each language by its code, named whole in its own words to a pointer and a screen reader
  const language = document.querySelector("#language");
  fill(language, LANGUAGES.map((l) => [l, say(l, "languageCode")]));
  for (const o of language.options) { o.title = say(o.value, "languageName"); o.setAttribute("aria-label", o.title); o.lang = o.value; }
  for (const o of document.querySelectorAll("#resolution option")) o.textContent = o.value === "scene" ? say(lang, "sceneSize") : say(lang, "fit");
  for (const o of document.querySelectorAll("#split-layout option")) o.textContent = o.value === "wipe" ? say(lang, "splitWipe") : say(lang, "splitSide");
  document.querySelector("#view").setAttribute("aria-label", say(lang, "viewLabel"));
  const pitfall = document.querySelector("#pitfall");
  fill(pitfall, CONTRACT.pitfalls.map((p) => [p.key, say(lang, `pitfall.${p.key}`)]), [pitfall.options[0]]);
}
