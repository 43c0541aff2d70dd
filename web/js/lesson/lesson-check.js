// lesson/lesson-check.js: a lecturer's lesson (?lesson=URL, docs/lesson-format.md) checked step by
// step, as reference/lesson.py checks it for `build.py lesson check`: a step's mistakes are
// structured errors as a scene's ({path, code, value, allowed}, the path starting at the step's
// key), worded with the same words ("lessonError.<code>", and the scene validator's "error.<code>").
import { CONTRACT } from "../scene/contract.js";
import { LANGUAGES, say } from "../ui/i18n.js";
import { formatError, valueText, whereText } from "../ui/scene-wording.js";

// A step's keys (lesson/lesson.js reads them) and what a fragment may hold.
const STEP_KEYS = ["scene", "title", "caption", "notes", "ui", "panel", "controls", "probe", "teaches", "questions", "fragments"];
const FRAGMENT_KEYS = ["question", "show", "text"];
// The mistakes a lesson has of its own (their words "lessonError.<code>"); the others are worded as a scene's.
const OWN_CODES = new Set(["cannot_read", "no_steps", "not_step", "missing", "not_scene", "no_scene_file", "not_words", "not_texts",
  "not_pixel", "not_question", "not_fragment", "no_question", "other_host"]);

// raw: the value shown as it is (a file's address, a reader's own message), not as JSON
export const error = (path, code, value, allowed, raw = false) => ({ path, code, value, allowed, ...(raw ? { raw } : {}) });
const isObject = (v) => v !== null && typeof v === "object" && !Array.isArray(v);
const isNumber = (v) => typeof v === "number";

// title, caption, notes: {it, en} (one at least), each a non-empty text.
function checkWords(step, key, required, errors) {
  if (!(key in step)) {
    if (required) errors.push(error([key], "missing", null, { kind: "words" }));
    return;
  }
  const words = step[key];
  if (!isObject(words) || !Object.keys(words).length) { errors.push(error([key], "not_words", words, { kind: "words" })); return; }
  for (const [lang, text] of Object.entries(words)) {
    if (!LANGUAGES.includes(lang)) errors.push(error([key, lang], "unknown_key", text, { kind: "keys", values: LANGUAGES }));
    else if (typeof text !== "string" || !text.trim()) errors.push(error([key, lang], "not_string", text, { kind: "string", max_length: 100000 }));
  }
}

// The mistakes of one step, but its scene's (the caller reads and validates the scene). panels:
// the figures a step may show beside its caption (lesson/lesson.js).
export function checkStep(step, panels) {
  if (!isObject(step)) return [error([], "not_step", step, { kind: "object" })];
  const errors = [];
  for (const key of Object.keys(step)) {
    if (!STEP_KEYS.includes(key)) errors.push(error([key], "unknown_key", step[key], { kind: "keys", values: STEP_KEYS }));
  }
  if (!("scene" in step)) errors.push(error(["scene"], "missing", null, { kind: "scene" }));
  else if (!(typeof step.scene === "string" || isObject(step.scene)) || step.scene === "") errors.push(error(["scene"], "not_scene", step.scene, { kind: "scene" }));
  checkWords(step, "title", true, errors);
  checkWords(step, "caption", true, errors);
  checkWords(step, "notes", false, errors);
  const ui = step.ui ?? {};
  if (!isObject(ui)) errors.push(error(["ui"], "not_object", ui, { kind: "object" }));
  else {
    for (const [key, values] of [["view", CONTRACT.views], ["compare", CONTRACT.compares]]) {
      if (key in ui && !values.includes(ui[key])) errors.push(error(["ui", key], "not_allowed", ui[key], { kind: "one_of", values }));
    }
  }
  if (step.panel != null && !panels.includes(step.panel)) errors.push(error(["panel"], "not_allowed", step.panel, { kind: "one_of", values: panels }));
  for (const key of ["controls", "teaches"]) {
    const v = step[key] ?? [];
    if (!Array.isArray(v) || !v.every((s) => typeof s === "string" && s)) errors.push(error([key], "not_texts", v, { kind: "texts" }));
  }
  const probe = step.probe;
  if (probe != null && !(Array.isArray(probe) && probe.length === 2 && probe.every((c) => isNumber(c) && c >= 0 && c <= 1))) {
    errors.push(error(["probe"], "not_pixel", probe, { kind: "pixel" }));
  }
  const ids = [];
  let questions = step.questions ?? [];
  if (!Array.isArray(questions)) { errors.push(error(["questions"], "not_list", questions, { kind: "list", max_items: 100 })); questions = []; }
  questions.forEach((q, i) => {
    const ok = isObject(q) && typeof q.id === "string" && Array.isArray(q.choices) && q.choices.length
      && Number.isInteger(q.answer) && q.answer >= 0 && q.answer < q.choices.length && isObject(q.prompt);
    if (ok) ids.push(q.id); else errors.push(error(["questions", i], "not_question", q, { kind: "question" }));
  });
  let fragments = step.fragments ?? [];
  if (!Array.isArray(fragments)) { errors.push(error(["fragments"], "not_list", fragments, { kind: "list", max_items: 100 })); fragments = []; }
  fragments.forEach((f, i) => {
    if (!isObject(f) || !("question" in f || "show" in f) || Object.keys(f).some((k) => !FRAGMENT_KEYS.includes(k))) {
      errors.push(error(["fragments", i], "not_fragment", f, { kind: "fragment" }));
    } else if ("question" in f && !ids.includes(f.question)) {
      errors.push(error(["fragments", i, "question"], "no_question", f.question, { kind: "one_of", values: ids }));
    }
  });
  return errors;
}

// One line of a lesson's mistake, as reference/lesson.py format_lesson_error words it (step 2, then the key and why);
// n: the step's number (null: the file's own mistake).
export function formatLessonError(n, e, lang) {
  const text = OWN_CODES.has(e.code)
    ? say(lang, `lessonError.${e.code}`, { where: e.path.length ? whereText(e.path) : "", value: e.raw ? e.value : valueText(e.value) }).replace(/^: /, "")
    : formatError(e, lang);       // a mistake the scene validator words too (an unknown key, a value not allowed)
  return n === null ? text : say(lang, "lessonError.step", { n, what: text });
}
