// lesson/presenter-view.js: the presenter's window (presenter.html; opened by lesson/presenter.js): the
// step the class sees, the next one, the step's notes (lesson.json's "notes": what to say, the question
// for the room) and a clock; its clicker keys move the main window, which tells it where it is.
import { say } from "../ui/i18n.js";
import { KEYS, setupKeys } from "../ui/keys.js";
import { PRESENTER_CHANNEL } from "./presenter.js";

const $ = (sel) => document.querySelector(sel);
const channel = new BroadcastChannel(PRESENTER_CHANNEL);
let shown = { step: null, left: null, lang: document.documentElement.lang || "it", steps: [], parts: null };
const opened = Date.now();

// A step's words in `lang`, in English where the lesson has none in it.
const inLang = (words, lang) => (words && (words[lang] || words.en || words.it)) || "";   // a lecturer's lesson may have one language
const titleOf = (n, lang) => `${n}. ${inLang(shown.steps[n - 1].title, lang)}`;

function show() {
  const { step, left, lang, steps } = shown;
  document.documentElement.lang = lang;
  document.title = say(lang, "presenterTitle");
  $("#now-label").textContent = say(lang, "presenterNow");
  $("#next-label").textContent = say(lang, "presenterNext");
  $("#notes-label").textContent = say(lang, "presenterNotes");
  $("#clock-label").textContent = say(lang, "presenterClock");
  $("#presenter-prev").textContent = say(lang, "lessonPrev");
  $("#presenter-next").textContent = say(lang, "lessonNext");
  const n = step || left;
  $("#now-title").textContent = n ? titleOf(n, lang) : "";
  $("#now-count").textContent = n ? say(lang, "lessonCount", { n, count: steps.length }) : say(lang, "presenterWaiting");
  $("#now-caption").textContent = n ? inLang(steps[n - 1].caption, lang) : "";
  $("#notes").textContent = n ? inLang(steps[n - 1].notes, lang) : "";
  $("#next-title").textContent = n && n < steps.length ? titleOf(n + 1, lang) : say(lang, "presenterLast");
  $("#next-caption").textContent = n && n < steps.length ? inLang(steps[n].caption, lang) : "";
  showParts(n, lang);
  // the part last revealed in sight, its step's box scrolled to it where the box scrolls (960x640)
  const latest = $("#parts-shown").lastElementChild;
  if (latest) latest.scrollIntoView({ block: "nearest" });
  $("#black-state").hidden = !shown.black;             // the screen blacked in the main window (b)
  $("#black-state").textContent = say(lang, "presenterBlack");
  $("#presenter-prev").disabled = !n || n <= 1;
  $("#presenter-next").disabled = !n || n >= steps.length;
}

// The step's parts as the main window's button counts them (the next to reveal, or all shown), the
// text of those revealed and of the next, and the question the room is asked with its answer: the
// lecturer reads what the room sees, and what comes, before the class sees it.
function showParts(n, lang) {
  const parts = n === shown.step && shown.parts, q = parts && parts.asking, step = n && shown.steps[n - 1];
  $("#now-parts").textContent = !parts ? "" : !parts.count ? say(lang, "presenterNoParts")
    : parts.shown >= parts.count ? say(lang, "lessonPartsAll", { count: parts.count }) : say(lang, "lessonPart", { n: parts.shown + 1, count: parts.count });
  const all = (parts && step.parts) || [];
  const question = (id) => step.questions.find((x) => x.id === id);
  const answerOf = (x) => `${"ABCD"[x.answer]}. ${inLang(x.choices[x.answer], lang)}`;
  const textOf = (p) => (p.ask ? say(lang, "presenterPartAsk", { prompt: inLang(question(p.ask).prompt, lang) })
    : p.answer ? say(lang, "presenterAnswer", { answer: answerOf(question(p.answer)) }) : p.text ? inLang(p.text, lang) : say(lang, "presenterPartView"));
  $("#parts-shown").replaceChildren(...all.slice(0, parts ? parts.shown : 0).map((p) => {
    const li = document.createElement("li");
    li.textContent = textOf(p);
    return li;
  }));
  const next = parts && all[parts.shown];
  $("#part-next").textContent = next ? say(lang, "presenterPartNext", { part: textOf(next) }) : "";
  const asked = q && question(q.id);
  $("#question-box").hidden = !asked;
  if (!asked) return;
  $("#question-label").textContent = say(lang, "presenterQuestion");
  $("#asked").textContent = inLang(asked.prompt, lang);
  $("#asked-answer").textContent = say(lang, "presenterAnswer", { answer: answerOf(asked) });
  $("#asked-state").textContent = q.answered ? say(lang, "presenterAnswered") : say(lang, "presenterAsked");
}

// The clock: the time of day and the time since this window opened (the class's length so far).
function tick() {
  const two = (v) => String(v).padStart(2, "0");
  const now = new Date(), s = Math.floor((Date.now() - opened) / 1000);
  $("#clock").textContent = `${two(now.getHours())}:${two(now.getMinutes())}`;
  $("#elapsed").textContent = `${Math.floor(s / 60)}:${two(s % 60)}`;
}

channel.addEventListener("message", ({ data }) => {
  if (data.steps) { shown = data; show(); }
});
const go = (message) => channel.postMessage(message);
$("#presenter-prev").addEventListener("click", () => go({ by: -1 }));
$("#presenter-next").addEventListener("click", () => go({ by: 1 }));
// The main page's clicker rows, here moving the main window (its other keys act on the view, not
// here), the black screen with them: the window has the focus once opened, so the clicker's keys come here.
const MOVES = new Set(["nextPart", "firstStep", "jumpToStep", "blackout", "unblack"]);
const table = KEYS.filter((r) => [r.action].flat().some((a) => MOVES.has(a)));
setupKeys({
  table,
  actions: {
    nextPart: () => go({ by: 1, parts: true }), previousPart: () => go({ by: -1, parts: true }), firstStep: () => go({ go: 1 }),
    lastStep: () => go({ go: shown.steps.length }), jumpToStep: (n) => go({ go: n }),
    blackout: () => go({ black: true }), unblack: () => go({ black: false }) },
  states: { black: () => Boolean(shown.black), lesson: () => true, lessonHere: () => true },
});
show();
tick();
setInterval(tick, 1000);
go({ hello: true });
