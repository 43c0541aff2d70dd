// lesson/presenter.js: the presenter's window (presenter.html, lesson/presenter-view.js), as Reveal.js's
// speaker view: the step shown, the next one, its notes and a clock on the lecturer's laptop while the
// projector shows the class's view. The two windows talk through one BroadcastChannel (same origin):
// this page tells the step, the language and the steps' words; the presenter's window asks to move.
import { stepParts } from "./questions.js";

export const PRESENTER_CHANNEL = "lighting-explorer-presenter";

// The words a step gives the presenter's window (its scene stays here); parts: what each press
// reveals, in order ({text}: a part's line, null where it has none; {ask: id}; {answer: id}).
const wordsOf = (s) => ({ title: s.title, caption: s.caption, notes: s.notes || {},
  questions: (s.questions || []).map((q) => ({ id: q.id, prompt: q.prompt, choices: q.choices, answer: q.answer })),
  parts: stepParts(s).map((p) => (p.show ? { text: p.show.text || null } : p.ask ? { ask: p.ask.id } : { answer: p.answer.id })) });

// lesson: the lesson's card and moves (lesson/lesson.js setupLesson); button: the one that opens the
// window; blackout: the black screen (ui/blackout.js), told there.
export function setupPresenter({ store, lesson, button, blackout }) {
  const channel = new BroadcastChannel(PRESENTER_CHANNEL);
  // parts: the step's parts shown of how many, and the question asked (lesson/questions.js); black: the screen blacked
  const q = lesson.questions;
  const tell = () => channel.postMessage({ step: store.ui.step, left: lesson.left, lang: store.ui.lang, steps: lesson.steps.map(wordsOf),
    parts: { shown: q.shown, count: q.count, asking: q.asking }, black: blackout.shown });
  store.subscribe(["step", "lang"], tell);
  q.onChange(tell);
  blackout.onChange(tell);
  // hello: a presenter's window opened (or reloaded); go: a step by its number; by: a step on (+1) or back (-1),
  // parts: the clicker's, the step's parts first (lesson/questions.js); black: the black screen shown or taken away
  channel.addEventListener("message", ({ data }) => {
    if (data.hello) tell();
    else if (data.black !== undefined) (data.black ? blackout.show : blackout.hide)();
    else if (data.go) lesson.goTo(data.go);
    else if (data.by && data.parts) (data.by > 0 ? lesson.nextPart : lesson.previousPart)();
    else if (data.by) (data.by > 0 ? lesson.next : lesson.previous)();
  });
  const open = () => {
    const w = window.open("presenter.html", "lighting-explorer-presenter", "popup,width=960,height=640");
    if (w) w.focus();
  };
  button.addEventListener("click", open);
  return { open };
}
