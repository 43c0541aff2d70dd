// status-line.js: the line under the view, in the page's language: what is drawn and how
// (shape, shading, specular model, the lights' types, the terms switched off), from the scene as it is now.
// In a split view that compares two shadings or the two specular models, it names both, as the halves do.
import { STRINGS, say, valueWords } from "./i18n.js";
import { CONTRACT } from "./contract.js";

export function statusText(scene, lang, ui = { view: "single" }) {
  const v = (key, value) => valueWords(lang, key, value, CONTRACT);
  const lights = scene.lights.map((l) => v("type", l.type)).join(", ");
  const halves = ui.view === "split" ? ui.compare.split("-") : [];
  let shading = v("shading", scene.shading), model = v("specular_model", scene.specular_model);
  if (halves.length === 2 && halves.every((m) => CONTRACT.shading_methods.includes(m))) shading = halves.map((m) => v("shading", m)).join(" | ");
  if (ui.view === "split" && ui.compare === "phong-blinn") model = ["phong", "blinn-phong"].map((m) => v("specular_model", m)).join(" | ");
  // a mesh file is named by its file
  const text = say(lang, "statusLine", { shape: scene.mesh.file || v("shape", scene.mesh.shape), shading,
    model, lights: lights || say(lang, "noLights") });
  // the terms switched off, in the lecture's words (nothing when all are on)
  const off = CONTRACT.terms.filter((t) => !scene.terms[t]).map((t) => STRINGS[lang][`${t}T`]);
  return off.length ? `${text}; ${say(lang, "termsOff", { terms: off.join(", ") })}` : text;
}
