// lesson/pitfalls.js: the "pitfall" menu (contract.pitfalls). Choosing a pitfall opens the scene where it
// shows (pitfalls/<key>.json) in the split view "pitfall | correct" (view/views.js: the left half draws
// the pitfall's defines, the right none), then measures on this device how far the two pictures
// part and says it in a line. "None" goes back to the scene and view as they were before the first
// pitfall was chosen (unless another scene was opened since: that one stays).
import { CONTRACT, pitfallDefines } from "../scene/contract.js";
import { shaderDefines } from "../gl/uniforms.js";
import { clone } from "../core/values.js";
import { say } from "../ui/i18n.js";
import { validated } from "../scene/io.js";
import { notify } from "../ui/messages.js";
import { redrawnBy } from "../scene/settings.js";

const KEPT_UI = ["view", "compare", "split"];   // the settings a pitfall changes, and "none" gives back
const REMEASURE_MS = 250;                       // after the last change of the scene, measure again

// The difference of two RGBA pictures inside rect [x, y, w, h] (of a picture `width` wide, row 0
// at the top): the pixels whose colour differs, of how many, and by how much at most (of 255).
export function pictureDifference(a, b, width, [x0, y0, w, h]) {
  let changed = 0, max = 0;
  for (let y = y0; y < y0 + h; y++) {
    for (let x = x0; x < x0 + w; x++) {
      const k = 4 * (y * width + x);
      const d = Math.max(Math.abs(a[k] - b[k]), Math.abs(a[k + 1] - b[k + 1]), Math.abs(a[k + 2] - b[k + 2]));
      if (d > 0) changed++;
      if (d > max) max = d;
    }
  }
  return { changed, total: w * h, max };
}

export function createPitfalls({ store, frame, meshes, select, line }) {
  let before = null;      // {scene, ui} as they were before the first pitfall was chosen
  let opened = null;      // the pitfall's scene, as loaded (another scene opened since drops `before`)
  let result = null;      // the last measurement: {key, changed, total, max}
  let timer = null, announce = false;

  // Draw the left panel's scene into its own rectangle with and without the pitfall, and compare.
  function measureNow() {
    timer = null;
    const key = store.ui.pitfall;
    if (!key || store.ui.view !== "split" || store.ui.compare !== "pitfall") { result = null; show(); return; }
    frame.flush();
    const renderer = frame.renderer, panel = frame.panels[0];
    const picture = (defines) => {
      const meshKey = meshes.ensure(renderer, panel.scene);
      renderer.draw(panel.scene, meshKey, panel.rect, { defines: shaderDefines(panel.scene, true).concat(defines), scissor: panel.rect });
      return renderer.readPixels();
    };
    const bad = picture(pitfallDefines(key)), good = picture([]);
    frame.drawNow();                                      // the frame as it was, in the same task
    result = { key, rect: String(panel.rect), ...pictureDifference(bad.data, good.data, bad.width, panel.rect) };
    show();
    // said where the drawer is closed too: one notice, the last pitfall's (it replaces the one before)
    if (announce) { announce = false; notify(line.textContent, "info", "pitfall"); }
  }

  const schedule = () => { clearTimeout(timer); timer = setTimeout(measureNow, REMEASURE_MS); };

  // The line under the menu: what the pitfall changes here, or where it is drawn.
  function show() {
    const lang = store.ui.lang, key = store.ui.pitfall;
    line.hidden = !key;
    for (const k of ["changed", "total", "max"]) delete line.dataset[k];
    if (!key) { line.textContent = ""; return; }
    let text;
    if (store.ui.view === "split" && store.ui.compare !== "pitfall") text = say(lang, "pitfallNotInCompare");
    else if (store.ui.view !== "split") text = say(lang, "pitfallEveryPanel");
    else if (!result || result.key !== key) text = say(lang, "pitfallMeasuring");
    else {
      const share = (100 * result.changed) / result.total;
      const digits = share > 0 && share < 0.1 ? 2 : 1;
      const shown = share.toLocaleString(lang === "it" ? "it-IT" : "en-GB", { minimumFractionDigits: digits, maximumFractionDigits: digits });
      text = result.changed ? say(lang, "pitfallChanges", { share: shown, max: result.max }) : say(lang, "pitfallNoChange");
      Object.assign(line.dataset, { changed: result.changed, total: result.total, max: result.max });
    }
    const end = /[.…]$/.test(text) ? "" : ".";
    // what the mistake is and why it is wrong (the contract's words), then what it changes here
    const pitfall = CONTRACT.pitfalls.find((p) => p.key === key);
    const explain = pitfall ? `${say(lang, `pitfallExplain.${pitfall.key}`)} ` : "";
    if (explain) text = text[0].toUpperCase() + text.slice(1);      // a sentence of its own after it
    line.textContent = explain + (before ? `${text}${end} ${say(lang, "pitfallBack")}.` : `${text}${end}`);
  }

  // A pitfall chosen in the menu ("" for none).
  async function choose(key) {
    result = null;                                    // the last numbers are not this pitfall's
    show();
    if (!key) {
      store.set({ pitfall: "" });
      if (before && store.scene === opened) { store.loadScene(before.scene); store.set(before.ui); }
      before = opened = null;
      return;
    }
    if (store.ui.step) store.set({ step: null });     // leave the lesson: no step's caption over the pitfall
    if (!before) before = { scene: clone(store.scene), ui: Object.fromEntries(KEPT_UI.map((k) => [k, store.ui[k]])) };
    const name = `pitfalls/${key}.json`;
    const response = await fetch(name);
    if (response.ok) {
      const r = validated(await response.text(), store.ctx, name);
      for (const p of r.problems) notify(p, "error");
      store.loadScene(r.scene);
      opened = store.scene;
    } else {
      notify({ key: "sceneHttp", args: { name, status: response.status } }, "error");   // the pitfall on the scene in view
    }
    announce = true;
    store.set({ pitfall: key, view: "split", compare: "pitfall", split: "side" });
  }

  select.addEventListener("change", () => choose(select.value));
  store.subscribe(["scene", "frozen", ...redrawnBy("pitfall")], () => {
    result = null;                                    // stale: measured again once the changes settle
    show();
    if (store.ui.pitfall) schedule();
  });
  store.subscribe(["lang"], show);
  window.addEventListener("resize", () => { if (store.ui.pitfall) schedule(); });   // a new size: new numbers
  // The view resized by the page itself (the drawer's column opened or closed): measured again.
  frame.afterDraw(({ panels }) => {
    if (store.ui.pitfall && result && panels && panels[0] && String(panels[0].rect) !== result.rect) schedule();
  });
  store.subscribe(["scene:new"], () => { if (store.scene !== opened) before = opened = null; });
  if (store.ui.pitfall) schedule();                   // a link with a pitfall: measured once drawn
  show();

  return { choose, measureNow, get result() { return result; } };
}
