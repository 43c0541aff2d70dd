// exercises/exercises.js: the exercises' panel. The top bar's "exercises" button opens it in the
// side column, above the equation; a tab per kind (exercises/kinds.js), the kind open being the
// setting "exercise" (scene/settings.js, kept in a link), so a link reopens the same exercise
// with the same seed. Opening one leaves the lesson (its card and its scene stay undoable).
// Each kind's module makes its room once: create(rooms) -> {open(), close()}, drawing into its box.
import { say } from "../ui/i18n.js";
import { EXERCISES } from "./kinds.js";
import { drawSeed } from "./random.js";
import { createMatch } from "./match.js";
import { createCompute } from "./compute.js";
import { createShaderExercise } from "./shader.js";

const CREATE = { match: createMatch, compute: createCompute, shader: createShaderExercise };

// rooms: {store, frame, meshes, probe, history, ...} as main.js made them.
export function setupExercises(rooms) {
  const { store } = rooms;
  const $ = (sel) => document.querySelector(sel);
  const panel = $("#exercise"), tabs = $("#exercise-tabs"), button = $("#exercises-button");
  const kinds = {};
  for (const kind of EXERCISES) {
    const tab = document.createElement("button");
    tab.type = "button";
    tab.id = `exercise-tab-${kind}`;
    tab.dataset.kind = kind;
    tab.addEventListener("click", () => store.set({ exercise: kind }));
    tabs.append(tab);
    const box = document.createElement("div");
    box.id = `exercise-${kind}`;
    box.className = "exercise-box";
    box.hidden = true;
    $("#exercise-body").append(box);
    kinds[kind] = { tab, box, room: CREATE[kind]({ ...rooms, box }) };
  }
  button.addEventListener("click", () => store.set({ exercise: store.ui.exercise ? "" : EXERCISES[0] }));
  $("#exercise-close").addEventListener("click", () => store.set({ exercise: "" }));

  let open = "";
  function show() {
    const lang = store.ui.lang, now = store.ui.exercise;
    for (const [kind, k] of Object.entries(kinds)) {
      k.tab.textContent = say(lang, `exercise.${kind}`);
      k.tab.setAttribute("aria-pressed", String(kind === now));
    }
    button.setAttribute("aria-pressed", String(Boolean(now)));
    panel.hidden = !now;
    document.body.dataset.exercise = now;
    if (now === open) return;
    if (open) { kinds[open].box.hidden = true; kinds[open].room.close(); }
    open = now;
    if (!now) return;
    if (store.ui.step) store.set({ step: null });            // an exercise is not a lesson step
    if (!store.ui.seed) store.set({ seed: drawSeed() });     // the link then carries it
    kinds[now].box.hidden = false;
    kinds[now].room.open();
    $(".side").scrollTop = 0;
  }
  store.subscribe(["exercise", "lang"], show);
  // a lesson step shown (the drawer's "back to the lesson", a link's step) closes the exercise
  store.subscribe(["step"], () => { if (store.ui.step && store.ui.exercise) store.set({ exercise: "" }); });
  show();
  return { get open() { return open; }, kinds: Object.fromEntries(Object.entries(kinds).map(([k, v]) => [k, v.room])) };
}
