// panels/probe.js: the probe, the shader's own numbers at a clicked pixel (Renderer.probe), and
// the panel beside the view: the general equation of the scene's specular model (in the lesson, as
// far as its step has taught it), then the probed pixel's numbers term by term, up to the 8-bit
// colour (panels/equation.js). The probe keeps its pixel while the scene or a setting changes and
// looks there again; what makes the pixel meaningless (another view, resolution, split or scene)
// drops it; the canvas resized (the drawer opened or closed beside the view, the window resized)
// moves it to the pixel where its point of the object is drawn now, its numbers those of that point.
import { wordsIn } from "../ui/i18n.js";
import { generalEquation, lessonEquation, probeEquation, probeSum } from "./equation.js";
import { probeReadout } from "./probe-readout.js";
import { comparedSetting, panelAt, pixelOf, samePixel } from "../view/views.js";
import { redrawnBy } from "../scene/settings.js";

// The view in a 1280x720 window, [w, h] in its pixels: where a lesson's pixels, shares of the view,
// are chosen (docs/lesson-format.md); at another size the probe looks at the same point (probeShare).
export const LESSON_VIEW = [980, 674];
// What changes the picture under a kept pixel: the probe looks there again.
const LOOKS_AGAIN = ["scene", "frozen", ...redrawnBy("frame")].filter((t) => t !== "probe");

// taught(): the parts of the equation the lesson has taught by its step, null outside the lesson
// (lesson/lesson.js taughtAt): the equation shown is then the lesson's so far.
export function createProbePanel({ store, frame, meshes, valuesBox, equationBox, taught = () => null }) {
  let drawnAs = null;     // the canvas's size and the side set aside for a box at the probe: another, another pixel
  const layoutOf = (w, h) => `${w}x${h} ${JSON.stringify(store.aside)}`;
  let left = false;       // the kept pixel was on the object and is no longer

  // Probe pixel (px, py) of the canvas, in the panel that holds it.
  function probeAt(px, py) {
    frame.flush({ full: true });                    // the canvas as the store is now, at full resolution
    const list = frame.panels;
    const index = panelAt(list, px, py);
    if (index < 0 || list[index].secret) return;    // the match exercise's target: its numbers would tell the answer
    const panel = list[index];
    const renderer = frame.renderer;
    const key = meshes.ensure(renderer, panel.scene);
    // with the panel's own defines: the pitfall's where that panel draws it
    const values = renderer.probe(panel.scene, key, panel.rect[2], panel.rect[3], px - panel.rect[0], py - panel.rect[1], panel.defines);
    const pixels = renderer.readPixels();
    const k = 4 * (py * pixels.width + px);
    const pixel8 = [pixels.data[k], pixels.data[k + 1], pixels.data[k + 2]];
    drawnAs = layoutOf(pixels.width, pixels.height);
    left = false;
    store.setProbe([px, py], values ? { panel: index, scene: panel.scene, values, pixel8, readout: probeReadout(values, panel.scene) } : null);
  }

  // The kept point's pixel in the panels as drawn now (null: no point kept, or out of its panel).
  const pixelNow = () => store.probe && pixelOf(store.probe.values.P, frame.panels, store.probe.panel);

  // The kept pixel probed again, once the change's task is done (the canvas then as the store is).
  let queued = false;
  // (where the panels moved meanwhile, a side set aside or given back: the kept point's pixel now)
  function lookAgain() {
    queued = false;
    if (!store.ui.probe) return;
    frame.flush({ full: true });
    let [x, y] = store.ui.probe.split(",").map(Number);
    const was = store.probe !== null, moved = was && layoutOf(...frame.size) !== drawnAs && pixelNow();
    if (moved) [x, y] = moved;
    probeAt(x, y);
    left = was && store.probe === null;
  }
  store.subscribe(LOOKS_AGAIN, () => {
    if (store.ui.probe && !queued) { queued = true; queueMicrotask(lookAgain); }
  }, { paced: true });
  frame.afterDraw(({ w, h }) => {
    if (!store.ui.probe || !drawnAs || layoutOf(w, h) === drawnAs) return;
    const probe = store.probe, pixel = pixelNow();
    drawnAs = layoutOf(w, h);
    if (pixel) store.setProbe(pixel, probe); else store.clearProbe();   // no point kept, or out of its panel: no pixel
  });

  function showValues() {
    const words = wordsIn(store.ui.lang);
    const probe = store.probe;
    if (probe) {
      valuesBox.replaceChildren(probeEquation(probe.values, probe.scene, words, probe.pixel8, probe.readout).box);
    } else {
      const hint = document.createElement("p");
      hint.textContent = !store.ui.probe ? words("probeHint") : left ? words("probeLeftObject") : words("noSurface");
      valuesBox.replaceChildren(hint);
    }
  }

  // the lesson's equation so far (or the whole one outside it), of the probed half's own model
  // where a split draws two (Phong | Blinn-Phong), and with no half probed of both, as the halves are
  const showEquation = () => {
    const lesson = taught(), { specular_model: own, terms } = store.probe ? store.probe.scene : store.scene;
    const apart = store.ui.view === "split" && comparedSetting(store.ui.compare);
    const model = !store.probe && apart && apart.key === "specular_model" ? apart.values : own;
    equationBox.replaceChildren(...(lesson ? lessonEquation(model, terms, lesson, wordsIn(store.ui.lang)) : [generalEquation(model, terms)]));
  };

  store.subscribe(["probe", "lang"], showValues, { paced: true });
  store.subscribe(["scene.specular_model", "scene.terms", "step", "lang", "probe"], showEquation, { paced: true });
  store.subscribe(["view", "compare"], showEquation, { paced: true });     // the models a split's halves draw
  showValues();
  showEquation();

  // The pixel at a share [u, v] of the view (0..1 across, down), as a lesson step names it: a share
  // of the view as a 1280x720 window has it (LESSON_VIEW, where the lesson's pixels are chosen), so
  // that the same point of the same panel's object is probed whatever the window's shape (at
  // 1024x768 step 1's pixel "behind the light" fell on the lit side); counted in the view's pixels
  // at full resolution (the drawing buffer is smaller while something moves); beside a side set
  // aside for the question's box (view/views.js), the same point again. The plain share where the
  // point is not in sight at this size.
  function probeShare(u, v) {
    frame.flush({ full: true });
    const [w, h] = frame.size, [W, H] = LESSON_VIEW, plain = [Math.floor(u * w), Math.floor(v * h)];
    const whole = frame.wholePanels();
    const pixel = samePixel(frame.wholePanels(W, H), whole, Math.floor(u * W), Math.floor(v * H)) || plain;
    probeAt(...((store.aside && samePixel(whole, frame.panels, ...pixel, true)) || pixel));
  }

  return {
    probeAt,
    probeShare,
    // What the probe found, for the test hook: the shader's numbers, the 8-bit colour, the sum, the readout.
    get found() {
      const p = store.probe;
      return p ? { ...p.values, pixel8: p.pixel8, scene: p.scene.shading, sum: probeSum(p.values), readout: p.readout } : null;
    },
  };
}
