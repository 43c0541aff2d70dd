// ui/page-text.js: the page's fixed words in its language: every element with data-t (a key of
// ui/i18n.js), the options of the view bar's menus, the pitfalls' names (data/params.json).
import { STRINGS } from "./i18n.js";
import { CONTRACT } from "../scene/contract.js";

// The words of each compare mode's option (its value is CONTRACT.compares').
const COMPARE_WORDS = { "vertex-fragment": "vertexFragment", "phong-blinn": "phongBlinn", frozen: "frozen",
  "flat-vertex": "flatVertex", "flat-fragment": "flatFragment", pitfall: "pitfallCompare" };
const RESOLUTION_WORDS = { fit: "fit", scene: "sceneSize" };
const SPLIT_WORDS = { side: "splitSide", wipe: "splitWipe" };

export function showPageText(lang) {
  const words = STRINGS[lang];
  document.documentElement.lang = lang;
  for (const e of document.querySelectorAll("[data-t]")) e.textContent = words[e.dataset.t];
  for (const e of document.querySelectorAll("[data-t-title]")) e.title = words[e.dataset.tTitle];
  for (const e of document.querySelectorAll("[data-t-label]")) e.setAttribute("aria-label", words[e.dataset.tLabel]);
  for (const o of document.querySelectorAll("#view-mode option")) o.textContent = words[o.value];
  for (const o of document.querySelectorAll("#compare option")) o.textContent = words[COMPARE_WORDS[o.value]];
  for (const o of document.querySelectorAll("#resolution option")) o.textContent = words[RESOLUTION_WORDS[o.value]];
  for (const o of document.querySelectorAll("#split-layout option")) o.textContent = words[SPLIT_WORDS[o.value]];
  document.querySelector("#view").setAttribute("aria-label", words.viewLabel);
  const pitfall = document.querySelector("#pitfall");
  const value = pitfall.value;
  pitfall.replaceChildren(pitfall.options[0], ...CONTRACT.pitfalls.map((p) => {
    const o = document.createElement("option");
    o.value = p.key;
    o.textContent = p.label[lang];
    return o;
  }));
  pitfall.value = value;
}
