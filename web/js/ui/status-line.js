// ui/status-line.js: the line under the view, in the page's language: what is drawn and how
// (shape, shading, specular model, the lights' types, the terms switched off), from the scene as it is now.
// In a split view that compares two shadings or the two specular models, it names both, as the halves do.
// A material of the table (material.preset) is named while its values are the table's (materials: data/materials.tsv's rows).
import { say, valueWords } from "./i18n.js";
import { CONTRACT } from "../scene/contract.js";
import { comparedSetting } from "../view/views.js";

export function statusText(scene, lang, ui = { view: "single" }, materials = {}) {
  const v = (key, value) => valueWords(lang, key, value, CONTRACT);
  const lights = scene.lights.map((l) => v("type", l.type)).join(", ");
  const words = { shading: v("shading", scene.shading), specular_model: v("specular_model", scene.specular_model) };
  const setting = ui.view === "split" ? comparedSetting(ui.compare) : null;
  if (setting) words[setting.key] = setting.values.map((value) => v(setting.key, value)).join(" | ");
  // a mesh file is named by its file
  const text = say(lang, "statusLine", { shape: scene.mesh.file || v("shape", scene.mesh.shape), shading: words.shading,
    model: words.specular_model, lights: lights || say(lang, "noLights") });
  // the terms switched off, in the lecture's words (nothing when all are on)
  const off = CONTRACT.terms.filter((t) => !scene.terms[t]).map((t) => say(lang, `term.${t}`));
  const named = materialName(scene.material, lang, materials);
  const line = named ? `${text}; ${named}` : text;
  return off.length ? `${line}; ${say(lang, "termsOff", { terms: off.join(", ") })}` : line;
}

// "materiale: ottone" where the material is a row of the table unchanged, else "".
function materialName(material, lang, materials) {
  const row = material.preset && materials[material.preset];
  if (!row) return "";
  const same = CONTRACT.material_table.preset_keys.every((k) => JSON.stringify(material[k]) === JSON.stringify(row[k]));
  return same ? say(lang, "statusMaterial", { name: valueWords(lang, "preset", material.preset) }) : "";
}
