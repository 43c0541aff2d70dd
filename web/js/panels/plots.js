// panels/plots.js: the plots beside the view (panels/plot-figures.js), live: the chosen light's attenuation and
// spot factor, the material's specular lobe (the shininess row's four); and the tennis balls, N rays
// on a tilted patch, tilted to the probed pixel's θ.
import { wordsIn } from "../ui/i18n.js";
import { attenuationPlot, lobePlot, spotPlot, tennisBalls } from "./plot-figures.js";
import { SETTING, rangeOf } from "../scene/settings.js";
import { CONTRACT } from "../scene/contract.js";
import { distanceRange } from "../math/bounds.js";
import { INVERSE_SQUARE } from "../view/views.js";

// objectMesh(): the scene's mesh as drawn ({positions, faces}), for the distances the plot spans, or
// null while a large mesh waits for the frame to build it (the page says so first: view/frame.js);
// meshDrawn(), called after each frame, redraws the plots once it is there.
export function createPlotsPanel({ store, lightSelect, figures, tennisBox, raysInput, tiltInput, objectMesh }) {
  let tennis = null;   // {received, expected} of the figure shown
  let distances = { key: "", value: null };   // [d_min, d_max] from the light to the object, for the scene as it is
  let waiting = false;  // the plots show a plain range until the frame has built the mesh
  const distancesOf = (light) => {
    let mesh;
    try { mesh = objectMesh(); } catch { mesh = null; }     // a mesh file not yet loaded: as a mesh not yet built
    waiting = !mesh;
    if (!mesh) return [0, 10];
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

  let plotsShown = "";   // what the figures shown were drawn from (below): they are built again only when it changes
  function showPlots() {
    const words = wordsIn(store.ui.lang);
    const lights = store.scene.lights;
    const light = lights[Math.min(store.ui.light, lights.length - 1)];
    // the probed pixel's d (its distance from the light) and its angle from a spot's axis
    const probed = store.probe && store.probe.readout.lights[store.ui.light];   // panels/probe-readout.js
    const angle = probed && light && light.type === "spot" ? probed.angle : null;
    // the shininess row draws its own four n: the plot draws their four lobes
    const ns = store.ui.view === "shininess" ? CONTRACT.shininess_row : [store.scene.material.shininess];
    // Everything the figures read: a light turned by the animation changes none of it (a directional
    // light's plots have no distance and no cone), and a software renderer's frames would wait for the
    // side column repainted ten times a second for the same figures.
    const from = JSON.stringify([store.ui.lang, light && [light.type, light.attenuation, light.cutoff, light.exponent],
      light && light.type !== "directional" && distancesOf(light), probed && [probed.d, angle, store.probe.readout.n, probed.dot], ns]);
    if (from === plotsShown) return;
    plotsShown = from;
    figures.replaceChildren();
    const shown = (fig, name) => { fig.dataset.plot = name; return fig; };   // the lesson shows one by name
    // only what the light has: a directional light no attenuation (no distance) and no cone, a point light no cone
    const note = (text) => { const p = document.createElement("p"); p.className = "plot-note"; p.textContent = text; return p; };
    if (light) figures.append(light.type === "directional" ? shown(note(words("plotNoAttenuation")), "attenuation")
      : shown(attenuationPlot(light, words, distancesOf(light), INVERSE_SQUARE.attenuation, probed ? probed.d : null), "attenuation"),
    light.type === "spot" ? shown(spotPlot(light, words, angle), "spot") : shown(note(words("plotNoSpot")), "spot"));
    figures.append(shown(lobePlot(ns, words, probed && { n: store.probe.readout.n, dot: probed.dot }), "lobe"));
  }

  // The probed pixel's N·L for the plots' light, null where nothing is probed; its θ = arccos(N·L) in
  // degrees, as the tilt setting holds it (to its digits).
  function probedDot() {
    const lights = store.probe ? store.probe.values.lights : [];
    return lights.length ? lights[Math.min(store.ui.light, lights.length - 1)].NdotL : null;
  }
  const thetaOf = (dot) => Number(((Math.acos(Math.max(-1, Math.min(1, dot))) * 180) / Math.PI).toFixed(SETTING.tilt.digits));
  // A probe on the object tilts the patch to that pixel's θ (the figure then counts with its N·L).
  function followProbe() {
    const dot = probedDot();
    if (dot !== null) store.set({ tilt: thetaOf(dot) });
  }

  const resized = new ResizeObserver(() => fitTennisLabels());   // the figure drawn larger or smaller: its names refitted
  function showTennis() {
    raysInput.value = String(store.ui.tennis);
    tiltInput.value = String(store.ui.tilt);
    document.querySelector("#tennis-tilt-value").textContent = `${store.ui.tilt}°`;   // the angle, beside its slider
    document.querySelector("#tennis-n-value").textContent = String(store.ui.tennis);  // the rays, beside theirs
    const dot = probedDot(), tied = dot !== null && thetaOf(dot) === store.ui.tilt;   // the tilt is still the pixel's
    const { svg, readout, received, expected } = tennisBalls(store.ui.tennis, store.ui.tilt, wordsIn(store.ui.lang), tied ? { NdotL: dot } : null);
    const lines = document.createElement("p");   // the readout as the page's text: its size whatever the figure's
    lines.className = "tennis-readout";
    for (const line of readout) { const span = document.createElement("span"); span.textContent = line; lines.append(span); }
    tennisBox.replaceChildren(svg, lines);
    resized.disconnect();
    resized.observe(svg);
    fitTennisLabels();
    tennis = { received, expected };
  }
  // The figure's names (L, N, θ) as large on the screen as the page's text (1 rem) however the figure
  // is drawn (the lesson's card draws it smaller): their size in the figure's units, 1 rem / its scale.
  function fitTennisLabels() {
    const svg = tennisBox.querySelector("svg"), scale = svg && svg.getBoundingClientRect().width && svg.getScreenCTM().a;
    if (!scale) return;
    const size = Math.ceil((100 * parseFloat(getComputedStyle(document.documentElement).fontSize)) / scale) / 100;
    for (const t of svg.querySelectorAll("text")) t.style.fontSize = `${size}px`;
  }

  rangeOf(raysInput, "tennis");            // the sliders' ranges: the settings table's
  rangeOf(tiltInput, "tilt");
  lightSelect.addEventListener("change", () => store.set({ light: Number(lightSelect.value) || 0 }));
  raysInput.addEventListener("input", () => store.set({ tennis: Number(raysInput.value) }));
  tiltInput.addEventListener("input", () => store.set({ tilt: Number(tiltInput.value) }));
  store.subscribe(["scene.lights", "light", "lang"], showLightChoice, { paced: true });
  store.subscribe(["scene.lights", "scene.material", "scene.mesh", "scene.transform", "light", "lang", "probe", "view"], showPlots, { paced: true });
  store.subscribe(["probe", "light"], () => { followProbe(); showTennis(); }, { paced: true });   // tied to the pixel, or no longer
  store.subscribe(["tennis", "tilt", "lang"], showTennis);
  store.subscribe(["large"], () => requestAnimationFrame(fitTennisLabels));   // 1 rem changed
  showLightChoice();
  showPlots();
  showTennis();

  return { get tennis() { return tennis; }, meshDrawn: () => { if (waiting) showPlots(); } };
}
