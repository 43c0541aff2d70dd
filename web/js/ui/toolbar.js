// ui/toolbar.js: the page's own controls in the header and the view's bar (language, link, files,
// image, large text, full screen, help; view, compare, Blinn-Phong's n x 4, freeze, resolution, pitfall, camera). Each
// is a change of the store, and each shows the store's value, however it was changed.
import { resetCamera } from "../view/orbit.js";
import { toggleFullscreen, toggleHelp } from "./shortcuts.js";
import { showPageText } from "./page-text.js";
import { redrawnBy } from "../scene/settings.js";
import { CONTRACT } from "../scene/contract.js";
import { rememberLanguage, say } from "./i18n.js";

export function setupToolbar({ store, io }) {
  const $ = (sel) => document.querySelector(sel);
  const on = (sel, type, fn) => $(sel).addEventListener(type, fn);
  on("#language", "change", (e) => { store.set({ lang: e.target.value }); rememberLanguage(e.target.value); });   // the next visit's too
  on("#view-mode", "change", (e) => store.set({ view: e.target.value }));
  on("#compare", "change", (e) => (e.target.value === "frozen" ? store.freeze() : store.set({ compare: e.target.value })));
  on("#freeze", "click", () => store.freeze());
  on("#split-layout", "change", (e) => store.set({ split: e.target.value }));
  on("#blinn-match", "change", (e) => store.set({ blinnMatch: e.target.checked }));
  on("#show-handles", "change", (e) => store.set({ handles: e.target.checked }));
  on("#show-guides", "change", (e) => store.set({ guides: e.target.checked }));
  on("#show-wire", "change", (e) => store.set({ wire: e.target.checked }));
  on("#resolution", "change", (e) => store.set({ res: e.target.value }));
  on("#adaptive", "change", (e) => store.set({ adapt: e.target.checked }));
  // #pitfall: lesson/pitfalls.js (a pitfall opens its own scene and comparison)
  on("#reset-camera", "click", () => resetCamera(store));
  on("#copy-link", "click", () => io.copyLink());
  on("#export-scene", "click", () => io.exportScene());
  on("#import-scene", "change", (e) => { if (e.target.files[0]) io.importScene([...e.target.files]); e.target.value = ""; });
  on("#save-image", "click", () => io.saveImage({ overlays: $("#save-overlays").checked, slide: $("#save-slide").checked }));
  on("#large-text", "click", () => store.set({ large: !store.ui.large }));
  on("#fullscreen", "click", toggleFullscreen);
  on("#help-button", "click", () => toggleHelp());
  on("#help-close", "click", () => toggleHelp(false));

  const show = () => {
    const ui = store.ui;
    $("#language").value = ui.lang;
    $("#view-mode").value = ui.view;
    $("#compare").value = ui.compare;
    $("#compare-box").hidden = ui.view !== "split";
    $("#split-layout").value = ui.split;
    $("#blinn-match-box").hidden = ui.compare !== "phong-blinn";   // the Blinn half's n times the contract's factor
    $("#blinn-match").checked = ui.blinnMatch;
    // short on the top bar (one row even in large text), said whole to a screen reader and a pointer
    $("#blinn-match-label").textContent = `n × ${CONTRACT.blinn_match.factor}`;
    $("#blinn-match-box").title = say(ui.lang, "blinnMatch", { factor: CONTRACT.blinn_match.factor });
    $("#blinn-match").setAttribute("aria-label", $("#blinn-match-box").title);
    $("#freeze").hidden = ui.compare !== "frozen";      // choosing "before | after" freezes; this freezes again
    $("#show-handles").checked = ui.handles;
    $("#show-guides").checked = ui.guides;
    $("#show-wire").checked = ui.wire;
    $("#large-text").setAttribute("aria-pressed", String(ui.large));
    $("#resolution").value = ui.res;
    $("#adaptive").checked = ui.adapt;
    $("#pitfall").value = ui.pitfall;
    document.body.classList.toggle("large", ui.large);
  };
  // Set up before the overlays: the page's words and text size settle before anything is placed.
  store.subscribe(["lang"], () => showPageText(store.ui.lang));
  store.subscribe(["frozen", ...redrawnBy("toolbar")], show);
  showPageText(store.ui.lang);
  show();
}
