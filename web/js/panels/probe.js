// panels/probe.js: the probe, the shader's own numbers at a clicked pixel (Renderer.probe), and
// the panel beside the view: the general equation of the scene's specular model, then the
// probed pixel's numbers term by term, up to the 8-bit colour (panels/equation.js).
import { wordsIn } from "../ui/i18n.js";
import { generalEquation, probeEquation, probeSum } from "./equation.js";
import { panelAt } from "../view/views.js";
import { length, sub } from "../math/vectors.js";

const distance = (a, b) => length(sub(a, b));

export function createProbePanel({ store, frame, meshes, valuesBox, equationBox }) {
  // Probe pixel (px, py) of the canvas, in the panel that holds it.
  function probeAt(px, py) {
    frame.flush();                                  // the canvas as the store is now
    const list = frame.panels;
    const index = panelAt(list, px, py);
    if (index < 0) return;
    const panel = list[index];
    const renderer = frame.renderer;
    const key = meshes.ensure(renderer, panel.scene);
    // with the panel's own defines: the pitfall's where that panel draws it
    const values = renderer.probe(panel.scene, key, panel.rect[2], panel.rect[3], px - panel.rect[0], py - panel.rect[1], panel.defines);
    // d = |light position - P|, the distance the attenuation is of (P the shader's own)
    if (values) values.lights.forEach((l, i) => { l.d = distance(panel.scene.lights[i].position, values.P); });
    const pixels = renderer.readPixels();
    const k = 4 * (py * pixels.width + px);
    const pixel8 = [pixels.data[k], pixels.data[k + 1], pixels.data[k + 2]];
    store.setProbe([px, py], values ? { panel: index, scene: panel.scene, values, pixel8 } : null);
  }

  function showValues() {
    const words = wordsIn(store.ui.lang);
    const probe = store.probe;
    if (probe) {
      valuesBox.replaceChildren(probeEquation(probe.values, probe.scene, words, probe.pixel8).box);
    } else {
      const hint = document.createElement("p");
      hint.textContent = store.ui.probe ? words("noSurface") : words("probeHint");
      valuesBox.replaceChildren(hint);
    }
  }

  const showEquation = () => equationBox.replaceChildren(generalEquation(store.scene.specular_model, store.scene.terms));

  store.subscribe(["probe", "lang"], showValues);
  store.subscribe(["scene.specular_model", "scene.terms"], showEquation);
  showValues();
  showEquation();

  return {
    probeAt,
    // What the probe found, for the test hook: the shader's numbers, the 8-bit colour, the sum.
    get found() {
      const p = store.probe;
      return p ? { ...p.values, pixel8: p.pixel8, scene: p.scene.shading, sum: probeSum(p.values) } : null;
    },
  };
}
