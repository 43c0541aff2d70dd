// ui/shortcuts.js: the keyboard shortcuts, the help that lists them (SHORTCUTS in ui/i18n.js), and
// full screen. A key is a change of the store, as the control it stands for.
import { LANGUAGES, SHORTCUTS } from "./i18n.js";
import { CONTRACT } from "../scene/contract.js";
import { resetCamera } from "../view/orbit.js";
import { isTextBox } from "./text-box.js";

export function toggleHelp(show) {
  const help = document.querySelector("#help");
  help.hidden = show === undefined ? !help.hidden : !show;
}

export function toggleFullscreen() {
  if (document.fullscreenElement) document.exitFullscreen();
  else if (document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(() => {});
}

const next = (list, value) => list[(list.indexOf(value) + 1) % list.length];

function showHelp(list, lang) {
  list.replaceChildren();
  for (const [key, words] of SHORTCUTS) {
    const dt = document.createElement("dt"), dd = document.createElement("dd"), kbd = document.createElement("kbd");
    kbd.textContent = typeof key === "string" ? key : key[lang];   // a gesture has words of its own
    dt.append(kbd);
    dd.textContent = words[lang];
    list.append(dt, dd);
  }
}

// extra: more keys and their actions ({c: toggleDrawer}); escape, if given, runs too.
export function setupShortcuts(store, extra = {}) {
  const scene = () => store.scene;
  const toggleTerm = (term) => store.editScene(["terms", term], !scene().terms[term]);
  const actions = {
    a: () => toggleTerm("ambient"), d: () => toggleTerm("diffuse"), s: () => toggleTerm("specular"), e: () => toggleTerm("emission"),
    v: () => store.editScene(["shading"], next(CONTRACT.shading_methods, scene().shading)),
    // n: what is raised to the exponent n (R·V or N·H); b and "." are the clicker's black screen
    n: () => store.editScene(["specular_model"], scene().specular_model === "phong" ? "blinn-phong" : "phong"),
    m: () => store.editScene(["mesh", "shape"], next(Object.keys(CONTRACT.shapes), scene().mesh.shape)),
    ...Object.fromEntries(CONTRACT.views.map((view, i) => [String(i + 1), () => store.set({ view })])),
    r: () => resetCamera(store), f: toggleFullscreen, g: () => store.set({ large: !store.ui.large }),
    l: () => store.set({ lang: next(LANGUAGES, store.ui.lang) }),
    h: () => toggleHelp(), "?": () => toggleHelp(),
    w: () => store.set({ wire: !store.ui.wire }),
    ...extra,
    escape: () => { toggleHelp(false); store.clearProbe(); if (extra.escape) extra.escape(); },
  };
  document.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (isTextBox(e.target)) return;
    const action = actions[e.key.toLowerCase()];
    if (action) { e.preventDefault(); action(); }
  });
  const list = document.querySelector("#shortcut-list");
  store.subscribe(["lang"], () => showHelp(list, store.ui.lang));
  showHelp(list, store.ui.lang);
}
