// ui/messages.js: visible, non-blocking notices (text only, never HTML), the status line, and what
// went wrong. A message is a text; or {key, args} of ui/i18n.js, or a function lang -> text: then it
// is written in the page's language, and rewritten when the language changes.
import { say } from "./i18n.js";
import { SceneError } from "./scene-wording.js";
import { WebGLUnavailable } from "../core/errors.js";

const box = () => document.querySelector("#messages");
const shown = [];            // [{message, span}] of the notices on the page
let lang = "it";

export const log = { texts: [], error: null };   // every notice's text; the first error

export function textOf(message, language = lang) {
  if (typeof message === "string") return message;
  if (typeof message === "function") return message(language);
  return say(language, message.key, message.args);
}

// `tag`: a notice of that tag replaces the one on the page (one at a time, never a pile).
export function notify(message, kind = "info", tag = "") {
  const text = textOf(message);
  if (tag) for (const old of shown.filter((e) => e.tag === tag)) old.remove();
  log.texts.push(text);
  const item = document.createElement("div");
  item.className = `msg ${kind}`;
  item.setAttribute("role", kind === "error" ? "alert" : "status");
  const span = document.createElement("span");
  span.textContent = text;
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "×";
  close.setAttribute("aria-label", say(lang, "close"));
  const entry = { message, span, close, tag };
  const remove = () => { item.remove(); const i = shown.indexOf(entry); if (i >= 0) shown.splice(i, 1); };
  entry.remove = remove;
  close.addEventListener("click", remove);
  item.append(span, close);
  box().append(item);
  shown.push(entry);
  if (kind !== "error") setTimeout(remove, 8000);
  return text;
}

// The notices on the page, and those to come, in `language`.
export function setMessageLanguage(language) {
  lang = language;
  for (const { message, span, close } of shown) {
    span.textContent = textOf(message);
    close.setAttribute("aria-label", say(lang, "close"));
  }
}

// The page cannot work here (no WebGL2): `text` is the error.
export function setError(text) { log.error = text; }

// What the page found wrong in its input (a link, a file): each said, the first kept as the error.
export function reportProblems(problems) {
  const texts = problems.map((p) => notify(p, "error"));
  log.error = texts[0] || null;
}

export function setStatus(text, isError = false) {
  const s = document.querySelector("#status");
  if (s.textContent !== text) s.textContent = text;   // the same words (a light turning): nothing to repaint over the view
  s.classList.toggle("error", isError);
}

// Something failed: say so in the status line (and, for a fault of the page, in the console).
export function fail(e) {
  log.error = e.message;
  const expected = e instanceof SceneError || e instanceof WebGLUnavailable;
  setStatus(expected ? e.message : say(lang, "error", { message: e.message }), true);
  if (!expected) console.error(e);
}
