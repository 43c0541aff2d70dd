// status-line.js: the line under the view, in the page's language: what is drawn and how
// (shape, shading, specular model, the lights' types, the terms switched off), from the scene as it is now.
import { STRINGS, say, valueWords } from "./i18n.js";
import { CONTRACT } from "./contract.js";

export function statusText(scene, lang) {
  const v = (key, value) => valueWords(lang, key, value, CONTRACT);
  const lights = scene.lights.map((l) => v("type", l.type)).join(", ");
  // a mesh file is named by its file
  const text = say(lang, "statusLine", { shape: scene.mesh.file || v("shape", scene.mesh.shape), shading: v("shading", scene.shading),
    model: v("specular_model", scene.specular_model), lights: lights || say(lang, "noLights") });
  // the terms switched off, in the lecture's words (nothing when all are on)
  const off = CONTRACT.terms.filter((t) => !scene.terms[t]).map((t) => STRINGS[lang][`${t}T`]);
  return off.length ? `${text}; ${say(lang, "termsOff", { terms: off.join(", ") })}` : text;
}
