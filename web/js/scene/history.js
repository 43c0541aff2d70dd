// scene/history.js: undo and redo of the scene (Ctrl+Z; Ctrl+Shift+Z or Ctrl+Y, in ui/keys.js; the bar's two buttons).
// A step is the scene as it was before a change; one gesture is one step: the edits of one path
// while a pointer is held (a drag of the camera, a light's handle, a slider) or less than
// COALESCE_MS apart (a slider moved by keys) join the step before them. Camera orbits are steps
// too: undo gives back exactly the scene before, view included. At most LIMIT steps are kept.
// A lesson step begins a history of its own (lesson/lesson.js): undo never brings back another step's
// scene under this step's card. A step holds the undoable settings with the scene (the lesson's step:
// undo of the lesson's coming back gives the scene it replaced back, outside the lesson).
import { clone } from "../core/values.js";
import { keysWhere } from "./settings.js";

const UNDOABLE = keysWhere((s) => s.undoable);

export const LIMIT = 100;
export const COALESCE_MS = 500;

// buttons: {undo, redo} (disabled while there is nothing to go back or forward to).
export function createHistory(store, buttons = {}) {
  const past = [], future = [];
  let last = { key: null, time: -Infinity }, quiet = false, held = false;

  // The scene and the undoable settings as they are now: {scene, ui}.
  const current = () => ({ scene: clone(store.scene), ui: Object.fromEntries(UNDOABLE.map((k) => [k, store.ui[k]])) });

  function showButtons() {
    if (buttons.undo) buttons.undo.disabled = past.length === 0;
    if (buttons.redo) buttons.redo.disabled = future.length === 0;
  }

  // Before a change at `path` (null: a whole scene): the scene as it is, unless it joins the last step.
  function record(path) {
    if (quiet) return;
    const key = path ? path.join(".") : null, now = performance.now();
    const joins = key !== null && key === last.key && (held || now - last.time < COALESCE_MS);
    last = { key, time: now };
    if (joins) return;
    past.push(current());
    if (past.length > LIMIT) past.shift();
    future.length = 0;
    showButtons();
  }

  // Move the scene from one list to the other (undo: past -> future).
  function move(from, to) {
    if (!from.length) return;
    to.push(current());
    const back = from.pop();
    quiet = true;
    try { store.restoreScene(back.scene); store.set(back.ui); } finally { quiet = false; }
    last = { key: null, time: -Infinity };
    showButtons();
  }

  store.watchScene(record);
  // A new press starts a new gesture; while it is held, its edits are one step.
  window.addEventListener("pointerdown", () => { held = true; last = { key: null, time: -Infinity }; }, true);
  for (const type of ["pointerup", "pointercancel"]) window.addEventListener(type, () => { held = false; }, true);
  if (buttons.undo) buttons.undo.addEventListener("click", () => history.undo());
  if (buttons.redo) buttons.redo.addEventListener("click", () => history.redo());
  showButtons();

  const history = {
    undo: () => move(past, future),
    redo: () => move(future, past),
    // fn() changes the scene without a step of its own (the animation's frames, after one checkpoint).
    quietly(fn) { quiet = true; try { fn(); } finally { quiet = false; } },
    // The scene as it is now, as a step of its own (the start of an animation).
    checkpoint() { record(null); last = { key: null, time: -Infinity }; },
    // Nothing to undo or redo (a lesson step begun), but the scene the lesson replaced when it was
    // come back to (the last step made outside the lesson): the lesson never destroys a scene for good.
    clear() {
      const outside = past.filter((s) => s.ui.step === null).pop();
      past.length = 0; future.length = 0;
      if (outside) past.push(outside);
      last = { key: null, time: -Infinity }; showButtons();
    },
    get steps() { return { undo: past.length, redo: future.length }; },
  };
  return history;
}
