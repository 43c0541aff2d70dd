// ui/keys.js: the page's one key table, its one keydown listener, and the help generated from it.
// A row is a binding and a row of the help (#shortcut-list):
//   keys     KeyboardEvent.key values, a modifier before a "+" ("Ctrl+z": Ctrl or Cmd; "Shift+"):
//            alternatives (b, .) doing one action, or, where `action` is a list, pairs of
//            opposite actions, key i doing action i (PageDown / PageUp; ↓ / ↑ / → / ←)
//   action   the name an action is registered under (setupKeys); `arg` is passed to it
//   words    the help's words (a key of the word files, i18n/<lang>.json); `label` words instead of the keys
//   when     where it applies: "page" (the page, the screen not black), "black" (the screen
//            black: then only that row acts), "drawer" (the focus in the controls' drawer),
//            "shaderSource" (the shader's source open), "lesson" (a lesson step shown), "overview" (the lesson's overview open), "summary" (the questions' summary open), "lessonHere" (the page has a lesson: a step shown, or the lesson left or not yet opened),
//            "outsideLesson" (no lesson step shown: there the digits are a step's number),
//            "number" (digits typed just before it, outside a text box: the action gets their number, as Reveal.js's);
//            while the overview is open only its own rows ("overview", and its key o) act, as in a dialog
//   box      what it does while a text box has the focus (ui/text-box.js isTextBox): "typed" (the
//            letter is typed, the key ignored), "works" (it acts there too), "own" (the box's own:
//            its undo), "control" (in any input, menu or text area the control's own: a slider's arrows)
// The first row that matches the key, holds where the page is, and is allowed by the focus acts;
// the key's default is then prevented. A row with no keys is a gesture, listed in the help only.
import { say } from "./i18n.js";
import { isTextBox } from "./text-box.js";

export const KEYS = [
  // While the screen is black any key only brings the page back (a held key's repeats do nothing).
  { keys: ["*"], label: "keyAnyKey", action: "unblack", words: "keyUnblack", when: "black", box: "works" },
  { keys: ["a"], action: "ambient", words: "keyAmbient", when: "page", box: "typed" },
  { keys: ["d"], action: "diffuse", words: "keyDiffuse", when: "page", box: "typed" },
  { keys: ["s"], action: "specular", words: "keySpecular", when: "page", box: "typed" },
  { keys: ["e"], action: "emission", words: "keyEmission", when: "page", box: "typed" },
  { keys: ["v"], action: "shading", words: "keyShading", when: "page", box: "typed" },
  // n: what is raised to the exponent n (R·V or N·H)
  { keys: ["n"], action: "specularModel", words: "keySpecularModel", when: "page", box: "typed" },
  { keys: ["m"], action: "mesh", words: "keyMesh", when: "page", box: "typed" },
  // The views in the contract's order (tests/test_keys.py holds them to it).
  { keys: ["1"], action: "view", arg: "single", words: "keyViewSingle", when: "outsideLesson", box: "typed" },
  { keys: ["2"], action: "view", arg: "split", words: "keyViewSplit", when: "outsideLesson", box: "typed" },
  { keys: ["3"], action: "view", arg: "terms", words: "keyViewTerms", when: "outsideLesson", box: "typed" },
  { keys: ["4"], action: "view", arg: "shininess", words: "keyViewShininess", when: "outsideLesson", box: "typed" },
  { keys: ["r"], action: "resetCamera", words: "keyResetCamera", when: "page", box: "typed" },
  { keys: ["f"], action: "fullscreen", words: "keyFullscreen", when: "page", box: "typed" },
  { keys: ["g"], action: "large", words: "keyLarge", when: "page", box: "typed" },
  { keys: ["l"], action: "language", words: "keyLanguage", when: "page", box: "typed" },
  { keys: ["h", "?"], action: "help", words: "keyHelp", when: "page", box: "typed" },
  // Esc in the shader's source closes it alone (the drawer under it stays open).
  { keys: ["Escape"], action: "closeShaderSource", words: "keyCloseShader", when: "shaderSource", box: "works" },
  // Esc in the drawer closes it alone (the focus back on its button); elsewhere it closes the rest.
  { keys: ["Escape"], action: "closeDrawer", words: "keyCloseDrawer", when: "drawer", box: "works" },
  // Esc in the lesson's overview closes it alone (the probe stays)
  { keys: ["Escape"], action: "closeOverview", words: "keyCloseOverview", when: "overview", box: "works" },
  // Esc in the questions' summary closes it alone
  { keys: ["Escape"], action: "closeSummary", words: "keyCloseSummary", when: "summary", box: "works" },
  { keys: ["Escape"], action: "escape", words: "keyEscape", when: "page", box: "works" },
  { keys: ["c"], action: "drawer", words: "keyDrawer", when: "page", box: "typed" },
  { keys: ["k"], action: "handles", words: "keyLightHandles", when: "page", box: "typed" },
  { keys: ["w"], action: "wire", words: "keyWire", when: "page", box: "typed" },
  { keys: ["Ctrl+z"], action: "undo", words: "keyUndo", when: "page", box: "own" },
  { keys: ["Ctrl+Shift+z", "Ctrl+y"], action: "redo", words: "keyRedo", when: "page", box: "own" },
  { keys: ["p"], action: "animate", words: "keyAnimate", when: "page", box: "typed" },
  // b and "." are what a clicker's "black screen" button sends
  { keys: ["b", "."], action: "blackout", words: "keyBlackout", when: "page", box: "typed" },
  // A clicker's keys work everywhere; outside the lesson they go back to the step it was left at (a
  // link that never showed it: its first step, as the lesson's button). In a
  // step they first show its parts in order (a question, its answer: lesson/questions.js), then move on;
  // back, they hide them again.
  { keys: ["PageDown", "PageUp"], action: ["nextPart", "previousPart"], words: "keyClicker", when: "lessonHere", box: "works" },
  // the arrows as the clicker (as Reveal.js's): a step's parts first, then the next step
  { keys: ["ArrowRight", "ArrowLeft"], action: ["nextPart", "previousPart"], words: "keyArrows", when: "lesson", box: "control" },
  // Home and End: the lesson's first and last step (in a slider or a menu its own ends)
  { keys: ["Home", "End"], action: ["firstStep", "lastStep"], words: "keyFirstLast", when: "lessonHere", box: "control" },
  // a step's number typed, then Enter: that step (in a lesson the digits choose no view on the way)
  { keys: ["Enter"], label: "keyJumpLabel", action: "jumpToStep", words: "keyJump", when: "number", box: "typed" },
  // the overview (as Reveal.js's o): the steps' titles, one to pick; Esc closes it
  { keys: ["o"], action: "overview", words: "keyOverview", when: "lessonHere", box: "typed" },
  // in the overview (as Reveal.js's): the clicker's keys and the arrows move its selection, Enter opens it
  { keys: ["PageDown", "PageUp"], action: ["overviewNext", "overviewPrevious"], words: "keyOverviewClicker", when: "overview", box: "works" },
  { keys: ["ArrowDown", "ArrowUp", "ArrowRight", "ArrowLeft"], action: ["overviewNext", "overviewPrevious", "overviewNext", "overviewPrevious"], words: "keyOverviewArrows", when: "overview", box: "works" },
  { keys: ["Enter"], action: "overviewOpen", words: "keyOverviewOpen", when: "overview", box: "works" },
  // the presenter's window: this step, the next, its notes and a clock (lesson/presenter.js)
  { keys: ["t"], action: "presenter", words: "keyPresenter", when: "lessonHere", box: "typed" },
  { keys: [], label: "keyClickLabel", words: "keyClickProbe" },
  // the gestures of a touch screen (view/orbit.js, view/overlays.js): first in its help
  { keys: [], label: "gestureOneFinger", words: "gestureOrbit", touch: true },
  { keys: [], label: "gestureTwoFingers", words: "gesturePinch", touch: true },
  { keys: [], label: "gestureTap", words: "keyClickProbe", touch: true },
  { keys: [], label: "gestureHandle", words: "gestureHandleMoves", touch: true },
];

// A touch screen: the primary pointer coarse and no hover (the query layout.css hides the keys' hints with).
export const TOUCH_SCREEN = "(hover: none) and (pointer: coarse)";

const NAMES = { Escape: "Esc", ArrowRight: "→", ArrowLeft: "←", ArrowDown: "↓", ArrowUp: "↑" };

// A key as written in the help ("Ctrl+Shift+z" -> "Ctrl+Shift+Z", "Escape" -> "Esc").
export function keyName(key) {
  const parts = key.split(/\+(?=.)/), last = parts.pop();
  const name = NAMES[last] || (parts.length ? last.toUpperCase() : last);
  return [...parts, name].join("+");
}

// The help's text for a row's keys, in `lang` where the row has words of its own.
export function rowKeys(row, lang) {
  if (row.label) return say(lang, row.label);
  return row.keys.map(keyName).join(Array.isArray(row.action) ? " / " : ", ");
}

// {key, ctrl, shift, alt} of a table key ("Ctrl+Shift+z").
function parse(key) {
  const parts = key.split(/\+(?=.)/), last = parts.pop();
  return { key: last.toLowerCase(), ctrl: parts.includes("Ctrl"), shift: parts.includes("Shift"), alt: parts.includes("Alt") };
}

// The bindings of a table, each key of each row apart: {row, key: parsed, action, shifted}; Shift
// matters to a key only where the table binds it with Shift too (so "A" is "a", and "?" needs no Shift named).
function bindingsOf(table) {
  const bindings = table.flatMap((row) => row.keys.map((k, i) => ({ row, key: parse(k), action: Array.isArray(row.action) ? row.action[i] : row.action })));
  const shifted = new Set(bindings.filter((b) => b.key.shift).map((b) => `${b.key.ctrl}${b.key.key}`));
  return bindings.map((b) => ({ ...b, shifted }));
}

function matches({ key, shifted: SHIFTED }, e) {
  if (key.key === "*") return true;
  if (key.key !== (e.key || "").toLowerCase() || key.ctrl !== (e.ctrlKey || e.metaKey) || key.alt !== e.altKey) return false;
  return !SHIFTED.has(`${key.ctrl}${key.key}`) || key.shift === e.shiftKey;
}

// What the focus lets a row do: a text box keeps its letters and its undo; any control its arrows.
function allowed(row, target) {
  if (row.box === "works") return true;
  if (row.box === "control") return !(target && target.closest && target.closest("input, textarea, select"));
  return !isTextBox(target);
}

// The one keydown listener. actions: {name: (arg) => ...} for every action the table names;
// states: {name: (event) => bool} for every `when` but "page" and "number". Caught first (capture, on window).
// table: KEYS, or a window's own few rows of it (the presenter's window, lesson/presenter-view.js).
export function setupKeys({ actions, states, table = KEYS }) {
  const BINDINGS = bindingsOf(table);
  let typed = "", number = null;   // the digits typed since the last other key, outside a text box; their number before this key
  states = { ...states, number: () => number !== null };
  const missing = [...new Set(BINDINGS.map((b) => b.action).filter((a) => !actions[a]))];
  const unknown = [...new Set(table.filter((r) => r.keys.length && r.when !== "page" && !states[r.when]).map((r) => r.when))];
  if (missing.length || unknown.length) throw new Error(`keys without an action: ${[...missing, ...unknown].join(", ")}`);
  const holds = (row, e) => row.when === "page" || states[row.when](e);
  window.addEventListener("keydown", (e) => {
    const black = states.black(e);
    number = typed === "" ? null : Number(typed);
    const digit = /^[0-9]$/.test(e.key) && !e.ctrlKey && !e.metaKey && !e.altKey && !black && !isTextBox(e.target);
    typed = digit ? (typed + e.key).slice(-3) : (["Shift", "Control", "Alt", "Meta"].includes(e.key) ? typed : "");
    const dialog = Boolean(states.overview && states.overview(e));   // the overview open: its rows alone
    for (const b of BINDINGS) {
      if ((b.row.when === "black") !== black || !matches(b, e) || !holds(b.row, e) || !allowed(b.row, e.target)) continue;
      if (dialog && b.row.when !== "overview" && b.action !== "overview") continue;
      e.preventDefault();
      if (black) e.stopImmediatePropagation();
      if (!(black && e.repeat)) actions[b.action](b.row.when === "number" ? number : b.row.arg);
      return;
    }
  }, true);
}

// The help: one <dt><kbd>keys</kbd></dt><dd>words</dd> per row of the table, in `lang`; on a
// touch screen the gestures first.
export function showHelp(list, lang) {
  list.replaceChildren();
  const touch = window.matchMedia && window.matchMedia(TOUCH_SCREEN).matches;
  const rows = touch ? [...KEYS.filter((r) => r.touch), ...KEYS.filter((r) => !r.touch)] : KEYS;
  for (const row of rows) {
    const dt = document.createElement("dt"), dd = document.createElement("dd"), kbd = document.createElement("kbd");
    kbd.textContent = rowKeys(row, lang);
    dt.append(kbd);
    dd.textContent = say(lang, row.words);
    list.append(dt, dd);
  }
}
