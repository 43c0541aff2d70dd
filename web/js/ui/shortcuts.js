// ui/shortcuts.js: what the keys of the key table (ui/keys.js) do to the store, the help that
// lists them, and full screen. A key is a change of the store, as the control it stands for.
import { LANGUAGES } from "./i18n.js";
import { setupKeys, showHelp } from "./keys.js";
import { setModal } from "./modal.js";
import { CONTRACT } from "../scene/contract.js";
import { resetCamera } from "../view/orbit.js";

export function toggleHelp(show) {
  const help = document.querySelector("#help");
  const open = show === undefined ? help.hidden : show;
  if (open === !help.hidden) return;                          // as it is already
  setModal(help, open);
  if (!help.hidden) document.querySelector("#help-close").focus({ preventScroll: true });
}

export function toggleFullscreen() {
  if (document.fullscreenElement) document.exitFullscreen();
  else if (document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(() => {});
}

const next = (list, value) => list[(list.indexOf(value) + 1) % list.length];

// actions: the table's other actions, by name ({drawer: toggleDrawer}); escape, if given, runs
// after the help and the probe are closed. states: where rows apply (ui/keys.js setupKeys).
export function setupShortcuts(store, { actions: more = {}, states = {} } = {}) {
  const scene = () => store.scene;
  const toggleTerm = (term) => store.editScene(["terms", term], !scene().terms[term]);
  const actions = {
    ambient: () => toggleTerm("ambient"), diffuse: () => toggleTerm("diffuse"),
    specular: () => toggleTerm("specular"), emission: () => toggleTerm("emission"),
    shading: () => store.editScene(["shading"], next(CONTRACT.shading_methods, scene().shading)),
    specularModel: () => store.editScene(["specular_model"], scene().specular_model === "phong" ? "blinn-phong" : "phong"),
    mesh: () => store.editScene(["mesh", "shape"], next(Object.keys(CONTRACT.shapes), scene().mesh.shape)),
    view: (view) => store.set({ view }),
    resetCamera: () => resetCamera(store), fullscreen: toggleFullscreen, large: () => store.set({ large: !store.ui.large }),
    language: () => store.set({ lang: next(LANGUAGES, store.ui.lang) }),
    help: () => toggleHelp(),
    handles: () => store.set({ handles: !store.ui.handles }),
    wire: () => store.set({ wire: !store.ui.wire }),
    ...more,
    escape: () => { toggleHelp(false); store.clearProbe(); if (more.escape) more.escape(); },
  };
  setupKeys({ actions, states });
  const list = document.querySelector("#shortcut-list");
  store.subscribe(["lang"], () => showHelp(list, store.ui.lang));
  showHelp(list, store.ui.lang);
}
