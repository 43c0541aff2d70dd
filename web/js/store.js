// store.js: the one state of the page: the scene (the scene-file format of web/scenes/), the
// page's settings (ui), and what the view derives from them (the frozen scene of a before | after
// split, the probed pixel). Every change goes through here. Subscribers hear of it once per task,
// with the set of topics that changed: "scene" and "scene.<key>" (e.g. "scene.lights") for the
// scene, "scene:new" when it is replaced, each ui key ("view", "lang", ...), "probe", "frozen", "target", "aside".
import { clone, setAt } from "./core/values.js";
import { CONTRACT } from "./scene/contract.js";
import { aimLight, showShape } from "./scene/shape-view.js";
import { DEFAULT_UI, SETTING, keysWhere } from "./scene/settings.js";

// Settings whose change makes the probed pixel meaningless (scene/settings.js dropsProbe); any other
// change keeps the probe at its pixel, where panels/probe.js looks again.
const DROPS_PROBE = new Set(keysWhere((s) => s.dropsProbe));
export const PACE_MS = 100;   // while something moves, a paced subscriber waits this long after its last update (subscribe)

// ctx: {params, materials} (scene/scene.js loadContext); onError(e): a subscriber failed.
export function createStore(ctx, scene, ui = {}, onError = (e) => console.error(e)) {
  const state = { scene, ui: { ...DEFAULT_UI, ...ui }, initialCamera: clone(scene.camera), opened: clone(scene),
    frozen: null, probe: null, target: null, aside: null };
  const subscribers = [];
  const watchers = [];   // fn(path) before each change of the scene (path null: the whole scene; scene/history.js)
  const beforeChange = (path) => { for (const fn of watchers) fn(path); };
  let changed = new Set();
  let queued = false;
  let pacing = () => false;   // whether the paced subscribers wait now (something moves: view/frame.js)

  // A paced subscriber, while pacing() holds, hears at most every PACE_MS (the topics gathered in
  // between): the panels beside the view follow a drag or the animation ten times a second, and the
  // frames go to the picture (drawing the page around it costs a software renderer more than the view).
  function hear(s, topics) {
    if (!s.paced) { s.fn(topics); return; }
    for (const t of topics) s.waiting.add(t);
    const wait = s.last + PACE_MS - performance.now();
    if (pacing() && wait > 0) { s.timer = s.timer || setTimeout(() => tell(s), wait); return; }
    tell(s);
  }
  function tell(s) {
    clearTimeout(s.timer);
    s.timer = 0;
    if (!s.waiting.size) return;
    const topics = s.waiting;
    s.waiting = new Set();
    try { s.fn(topics); } catch (e) { onError(e); }
    s.last = performance.now();   // the next one PACE_MS after this one is done: its own time never eats into the wait
  }

  function note(...topics) {
    for (const t of topics) changed.add(t);
    if (!queued) { queued = true; queueMicrotask(flush); }
  }

  // Tell every subscriber whose topics changed (again, if a subscriber changed something).
  function flush() {
    queued = false;
    for (let round = 0; changed.size && round < 10; round++) {
      const now = changed;
      changed = new Set();
      for (const s of subscribers) {
        if (!s.topics.some((t) => now.has(t))) continue;
        try { hear(s, now); } catch (e) { onError(e); }   // the others still hear of it
      }
    }
  }

  function clearProbe() {
    if (state.probe === null && state.ui.probe === null) return;
    state.probe = null;
    state.ui.probe = null;
    note("probe");
  }

  // The light the plots show stays a light of the scene.
  function keepLight() {
    const last = Math.max(state.scene.lights.length - 1, 0);
    if (state.ui.light > last) { state.ui.light = last; note("light"); }
  }

  const store = {
    ctx,
    get scene() { return state.scene; },
    get ui() { return state.ui; },
    get frozen() { return state.frozen; },
    get probe() { return state.probe; },
    get target() { return state.target; },      // the match exercise's hidden scene, drawn beside (exercises/match.js)
    get aside() { return state.aside; },        // the view's side set aside for the question box (view/views.js panels), or null
    get initialCamera() { return state.initialCamera; },
    get opened() { return state.opened; },      // the scene as it was opened ("reset scene")

    // One value of the scene, at a path of its keys (["lights", 0, "cutoff"]).
    editScene(path, value) {
      beforeChange(path);
      setAt(state.scene, path, value);
      const s = state.scene;
      if (path[0] === "material" && path[1] === "preset" && s.material.preset) {
        const preset = ctx.materials[s.material.preset];   // a preset brings its values
        for (const k of CONTRACT.material_table.preset_keys) s.material[k] = clone(preset[k]);
      }
      if (path[0] === "mesh" && path[1] === "shape") {
        s.mesh.detail = CONTRACT.shapes[s.mesh.shape].default_detail;
        showShape(s);                                      // a camera and a light that show it
      }
      if (path[0] === "lights" && path[2] === "type" && value !== "point") aimLight(s.lights[path[1]], s);
      keepLight();                                         // the probe keeps its pixel (panels/probe.js looks again)
      note("scene", `scene.${path[0]}`);
    },

    // A new scene (a file imported, a link followed): its camera is the one "reset" goes back to.
    loadScene(scene) {
      beforeChange(null);
      state.scene = scene;
      state.initialCamera = clone(scene.camera);
      state.opened = clone(scene);
      state.frozen = null;
      state.ui.light = 0;
      clearProbe();                                        // another scene: another picture, no pixel kept
      note("scene", "scene:new", "frozen", "light", ...Object.keys(scene).map((k) => `scene.${k}`));
    },

    // Another whole scene in place of this one (undo, redo, reset scene): what was opened stays.
    restoreScene(scene) {
      beforeChange(null);
      state.scene = scene;                                 // the probe keeps its pixel, as for an edit
      keepLight();
      note("scene", "scene:new", ...Object.keys(scene).map((k) => `scene.${k}`));
    },

    // fn(path) before each change of the scene: path as editScene's, null for a whole scene.
    watchScene(fn) { watchers.push(fn); },

    // Page settings: {view: "split", ...}.
    set(changes) {
      for (let [key, value] of Object.entries(changes)) {
        if (!(key in DEFAULT_UI)) throw new Error(`no such setting: ${key}`);
        const { digits } = SETTING[key];
        if (digits !== undefined) value = Number(value.toFixed(digits));   // as a link holds it: a link reproduces the view
        if (state.ui[key] === value) continue;
        state.ui[key] = value;
        if (DROPS_PROBE.has(key)) clearProbe();
        note(key);
      }
      if ("light" in changes) keepLight();
    },

    // The right side of a before | after split keeps the scene as it is now.
    freeze() {
      state.frozen = clone(state.scene);
      note("frozen");
      store.set({ compare: "frozen" });
    },

    // The match exercise's target, drawn in the right half beside the scene (null: no target).
    setTarget(scene) {
      state.target = scene;
      note("target");
    },

    // A side of the view set aside for a box over it ({side, share}: lesson/questions.js), or null.
    setAside(aside) {
      if (JSON.stringify(aside) === JSON.stringify(state.aside)) return;
      state.aside = aside;
      note("aside");
    },

    // The probe at pixel [x, y]: result {panel, scene, values, pixel8, readout (panels/probe-readout.js)},
    // or null where no surface is.
    setProbe(pixel, result) {
      state.ui.probe = `${pixel[0]},${pixel[1]}`;
      state.probe = result;
      note("probe");
    },
    clearProbe,

    // fn(topics) after each task that changed any of `topics`; `paced`: at most every PACE_MS while
    // something moves (a panel beside the view, never the picture or what the pointer holds).
    subscribe(topics, fn, { paced = false } = {}) { subscribers.push({ topics, fn, paced, waiting: new Set(), last: -Infinity, timer: 0 }); },
    flush,
    // The paced subscribers wait while isMoving() (view/frame.js); catchUp(): they hear now what waits
    // (a drag ended, the animation stopped).
    paceWhile(isMoving) { pacing = isMoving; },
    catchUp() { for (const s of subscribers) if (s.paced) tell(s); },
  };
  return store;
}
