// scene/settings.js: the page's settings, one table. Each setting (a key of store.ui) says its URL key
// and format, its default, the values it allows (from the module that owns them), what a change of
// it redraws, whether a lesson step sets it back, and whether undo gives it back. The store's
// defaults, the URL read and written (scene/io.js), the frame's and the overlays' topics derive from it.
import { CONTRACT } from "./contract.js";
import { LANGUAGES } from "../ui/i18n.js";
import { RESOLUTIONS, SPLIT_LAYOUTS } from "../view/views.js";
import { EXERCISES } from "../exercises/kinds.js";

// URL formats: "choice" (one of `allowed`), "number" (in `range`, written with `digits` decimals),
// "integer" (in `range`), "boolean" (1 or 0), "pixel" ("x,y"), "light" (an index of the scene's
// lights), "step" (a step of the lesson, 1-based); url null: not in a link.
// redraws: "frame" (view/frame.js draws again), "overlays" (view/overlays.js places again), "toolbar"
// (ui/toolbar.js shows it), "pitfall" (lesson/pitfalls.js measures again); dropsProbe: the probed
// pixel no longer means a place of the picture (other panels, another pixel grid, a pitfall's own
// scene); any other change keeps the probe at its pixel, which looks again (panels/probe.js); stepResets: a lesson step sets it (to the step's value or the default);
// always: written in every link, default or not; undoable: undo and redo give it back with the scene
// (scene/history.js: the lesson's step alone, so that undo never shows a scene under another's card).
const UNDOABLE = false;
export const SETTINGS = [
  { key: "view", url: "view", format: "choice", allowed: CONTRACT.views, default: "single", always: true,
    redraws: ["frame", "overlays", "toolbar", "pitfall"], dropsProbe: true, stepResets: true },
  { key: "compare", url: "cmp", format: "choice", allowed: CONTRACT.compares, default: "vertex-fragment", always: true,
    redraws: ["frame", "overlays", "toolbar", "pitfall"], stepResets: true },   // for the split view
  { key: "blinnMatch", url: "bn", format: "boolean", default: false, redraws: ["frame", "overlays", "toolbar"],
    dropsProbe: true, stepResets: true },   // Phong | Blinn-Phong: the Blinn half's n times contract.blinn_match.factor
  { key: "divider", url: "div", format: "number", range: [0.05, 0.95], digits: 3, default: 0.5, always: true,
    redraws: ["frame", "overlays"], stepResets: true },   // where the split view divides, a share of the width
  { key: "lang", url: "lang", format: "choice", allowed: LANGUAGES, default: "it", always: true,
    redraws: ["overlays", "toolbar"] },                   // the page's language
  { key: "large", url: "large", format: "boolean", default: false,
    redraws: ["frame", "overlays", "toolbar"] },          // large text, for a projector
  { key: "res", url: "res", format: "choice", allowed: RESOLUTIONS, default: "fit", always: true,
    redraws: ["frame", "overlays", "toolbar", "pitfall"], dropsProbe: true },   // "fit" the room, or the scene's size
  { key: "adapt", url: "adapt", format: "boolean", default: true,
    redraws: ["toolbar"] },                               // a lower resolution while something moves (view/adaptive.js)
  { key: "probe", url: "probe", format: "pixel", default: null,
    redraws: ["frame", "overlays"] },                     // "x,y": the pixel last clicked, null for none
  { key: "light", url: "light", format: "light", default: 0,
    redraws: ["frame", "overlays"], stepResets: true },   // the light the plots and the probe's vectors show
  { key: "tennis", url: "tennis", format: "integer", range: [4, 40], default: 12, redraws: [], stepResets: true },   // the tennis balls' rays
  { key: "tilt", url: "tilt", format: "number", range: [0, 180], digits: 1, default: 30, redraws: [], stepResets: true },   // their patch's
  // tilt, θ in degrees: past 90° the patch is in its own shadow; a probed pixel sets it to its θ (panels/plots.js)
  { key: "pitfall", url: "pit", format: "choice", allowed: CONTRACT.pitfalls.map((p) => p.key), default: "",
    redraws: ["frame", "toolbar", "pitfall"], dropsProbe: true, stepResets: true },   // "" for none
  { key: "handles", url: "handles", format: "boolean", default: true,
    redraws: ["overlays", "toolbar"] },                   // the lights' handles over the view
  { key: "guides", url: "guides", format: "boolean", default: false,
    redraws: ["overlays", "toolbar"], stepResets: true }, // the light's geometry over the view: L over the plane, a spot's cone
  { key: "wire", url: "wire", format: "boolean", default: false,
    redraws: ["frame", "toolbar"], stepResets: true },    // the mesh's triangle edges over the shading
  { key: "split", url: "split", format: "choice", allowed: SPLIT_LAYOUTS, default: "side",
    redraws: ["frame", "overlays", "toolbar", "pitfall"], dropsProbe: true },   // two whole copies, or one wiped across
  { key: "step", url: "step", format: "step", default: null, redraws: [], undoable: true },   // the lesson's step (lesson/lesson.js), null outside
  { key: "playing", url: null, format: "boolean", default: false, redraws: [] },   // the animation (a link opens still)
  { key: "turn", url: "turn", format: "choice", allowed: ["light", "object"], default: "light", redraws: [] },   // what the
  // animation turns (view/animation.js): the light, about the vertical through the target, or the object
  { key: "exercise", url: "ex", format: "choice", allowed: ["", ...EXERCISES], default: "",
    redraws: ["frame", "overlays", "toolbar"], dropsProbe: true },   // the exercise open (exercises/), "" for none
  { key: "seed", url: "seed", format: "integer", range: [0, 999999], default: 0,
    redraws: [] },   // the exercises' seed: one link gives every student the same targets; 0 until one is drawn
  { key: "try", url: "try", format: "integer", range: [0, 999999], default: 0,
    redraws: [] },   // the compute exercise's try of that seed ("new pixel": the next), so a link gives its exercise again
  { key: "speed", url: "speed", format: "integer", range: [5, 120], step: 5, default: 30, redraws: [] },   // degrees per second
].map((s) => ({ dropsProbe: false, stepResets: false, always: false, undoable: UNDOABLE, ...s }));

export const SETTING = Object.fromEntries(SETTINGS.map((s) => [s.key, s]));
export const DEFAULT_UI = Object.fromEntries(SETTINGS.map((s) => [s.key, s.default]));
// The keys of the settings whose change redraws `what` ("frame", "overlays", ...).
export const redrawnBy = (what) => SETTINGS.filter((s) => s.redraws.includes(what)).map((s) => s.key);
export const keysWhere = (test) => SETTINGS.filter(test).map((s) => s.key);

// One setting's text in a link, null where the link leaves it out (its default, or not in links).
function written(s, value) {
  if (!s.url || value === null || value === undefined) return null;
  if (!s.always && value === s.default) return null;
  if (s.format === "boolean") return value ? "1" : "0";
  if (s.format === "number") return value.toFixed(s.digits);
  return String(value);
}

// The settings' part of a link: {URL key: text}, without the settings the link leaves out.
export function writeSettings(ui) {
  const out = {};
  for (const s of SETTINGS) {
    const text = written(s, ui[s.key]);
    if (text !== null) out[s.url] = text;
  }
  return out;
}

// One setting read from its text in a link: {value} or {problem} (a message key and its words).
// where: {lights (how many the scene has), steps (how many the lesson has)}.
export function readSetting(s, text, { lights = 1, steps = 0 } = {}) {
  const key = s.url, n = Number(text);
  const notAllowed = (allowed) => ({ problem: { key: "urlNotAllowed", args: { key, value: text, allowed } } });
  const outOfRange = (lo, hi) => ({ problem: { key: "urlOutOfRange", args: { key, value: text, lo, hi } } });
  const inRange = (lo, hi) => text !== "" && n >= lo && n <= hi;
  switch (s.format) {
    case "choice": return s.allowed.includes(text) ? { value: text } : notAllowed(s.allowed.join(", "));
    case "boolean": return text === "1" || text === "0" ? { value: text === "1" } : notAllowed("0, 1");
    case "pixel": return /^\d+,\d+$/.test(text) ? { value: text } : notAllowed("x,y");
    case "number": return inRange(...s.range) ? { value: n } : outOfRange(...s.range);
    case "integer": return Number.isInteger(n) && inRange(...s.range) ? { value: n } : outOfRange(...s.range);
    case "step": return Number.isInteger(n) && inRange(1, steps) ? { value: n } : outOfRange(1, steps);
    case "light": return Number.isInteger(n) && inRange(0, Math.max(lights, 1) - 1) ? { value: n }
      : { problem: { key: "urlNoSuchLight", args: { key, value: text } } };
    default: throw new Error(`no such setting format: ${s.format}`);
  }
}

// A range input (a slider) set to its setting's range and step.
export function rangeOf(input, key) {
  const s = SETTING[key];
  [input.min, input.max] = s.range.map(String);
  input.step = String(s.step || 1);
}
