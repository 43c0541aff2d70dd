// panels/plots.js: the plots beside the view (panels/plot-figures.js), live: the chosen light's attenuation and
// spot factor, the material's specular lobe; and the tennis balls, N rays on a tilted patch.
import { wordsIn } from "../ui/i18n.js";
import { attenuationPlot, lobePlot, spotPlot, tennisBalls } from "./plot-figures.js";
import { rangeOf } from "../scene/settings.js";
import { distanceRange } from "../math/bounds.js";
import { INVERSE_SQUARE } from "../view/views.js";

// objectMesh(): the scene's mesh as drawn ({positions, faces}), for the distances the plot spans.
export function createPlotsPanel({ store, lightSelect, figures, tennisBox, raysInput, tiltInput, objectMesh }) {
  let tennis = null;   // {received, expected} of the figure shown
  let distances = { key: "", value: null };   // [d_min, d_max] from the light to the object, for the scene as it is
  const distancesOf = (light) => {
    let mesh;
    try { mesh = objectMesh(); } catch { return [0, 10]; }     // a mesh file not yet loaded: a plain range until it is
    const key = JSON.stringify([store.scene.mesh, store.scene.transform, light.position, mesh.positions.length]);
    if (key !== distances.key) distances = { key, value: distanceRange(mesh.positions, mesh.faces, store.scene.transform, light.position) };
    return distances.value;
  };

  let choiceShown = "";   // "count:lang" of the options shown
  function showLightChoice() {
    const words = wordsIn(store.ui.lang);
    const shown = `${store.scene.lights.length}:${store.ui.lang}`;
    if (shown !== choiceShown) lightSelect.replaceChildren(...store.scene.lights.map((_, i) => {
      const o = document.createElement("option");
      o.value = String(i);
      o.textContent = `${words("light")} ${i + 1}`;
      return o;
    }));
    choiceShown = shown;
    lightSelect.value = String(store.ui.light);
  }

  function showPlots() {
    const words = wordsIn(store.ui.lang);
    const lights = store.scene.lights;
    const light = lights[Math.min(store.ui.light, lights.length - 1)];
    figures.replaceChildren();
    const shown = (fig, name) => { fig.dataset.plot = name; return fig; };   // the lesson shows one by name
    // the probed pixel's d: its distance from the light (the shader's P; panels/probe.js)
    const probed = store.probe && store.probe.values.lights[store.ui.light];
    if (light) figures.append(shown(attenuationPlot(light, words, distancesOf(light), INVERSE_SQUARE.attenuation, probed ? probed.d : null), "attenuation"),
      shown(spotPlot(light, words), "spot"));
    figures.append(shown(lobePlot(store.scene.material.shininess, words), "lobe"));
  }

  function showTennis() {
    raysInput.value = String(store.ui.tennis);
    tiltInput.value = String(store.ui.tilt);
    document.querySelector("#tennis-tilt-value").textContent = `${store.ui.tilt}°`;   // the angle, beside its slider
    document.querySelector("#tennis-n-value").textContent = String(store.ui.tennis);  // the rays, beside theirs
    const { svg, received, expected } = tennisBalls(store.ui.tennis, store.ui.tilt, wordsIn(store.ui.lang));
    tennisBox.replaceChildren(svg);
    tennis = { received, expected };
  }

  rangeOf(raysInput, "tennis");            // the sliders' ranges: the settings table's
  rangeOf(tiltInput, "tilt");
  lightSelect.addEventListener("change", () => store.set({ light: Number(lightSelect.value) || 0 }));
  raysInput.addEventListener("input", () => store.set({ tennis: Number(raysInput.value) }));
  tiltInput.addEventListener("input", () => store.set({ tilt: Number(tiltInput.value) }));
  store.subscribe(["scene.lights", "light", "lang"], showLightChoice);
  store.subscribe(["scene.lights", "scene.material", "scene.mesh", "scene.transform", "light", "lang", "probe"], showPlots);
  store.subscribe(["tennis", "tilt", "lang"], showTennis);
  showLightChoice();
  showPlots();
  showTennis();

  return { get tennis() { return tennis; } };
}
