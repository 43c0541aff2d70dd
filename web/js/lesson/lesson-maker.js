// lesson/lesson-maker.js: "add this view as a step", in the drawer: the lecturer's own lesson built
// step by step from what is on screen (the scene, the view, the comparison) and the title, caption
// and figure typed or picked in its small form, then downloaded as a lesson file (docs/lesson-format.md)
// that ?lesson=FILE opens. Each step holds its scene itself, so the one file is the whole lesson.
import { sceneToFile } from "../scene/url-state.js";
import { say } from "../ui/i18n.js";
import { notify } from "../ui/messages.js";
import { download } from "../ui/download.js";
import { inLanguage } from "./lesson.js";

// box: the form's <details>; lesson: the lesson's room (lesson/lesson.js), whose step's figure the form starts with.
export function setupLessonMaker({ store, lesson, box }) {
  const $ = (sel) => box.querySelector(sel);
  const title = $("#lesson-maker-title"), caption = $("#lesson-maker-caption"), panel = $("#lesson-maker-panel");
  const steps = [];

  const showCount = () => {
    // the link's key as the page reads it, in any language: code, not words to translate
    const link = Object.assign(document.createElement("code"), { translate: false, textContent: say(store.ui.lang, "lessonMakerLink") });
    $("#lesson-maker-count").replaceChildren(`${say(store.ui.lang, "lessonMakerCount", { n: steps.length })} `, link);
    $("#lesson-maker-download").disabled = steps.length === 0;
  };
  // opened: the step on screen's words and figure to start from, if the lesson is shown
  box.addEventListener("toggle", () => {
    const s = box.open && store.ui.step && lesson.steps[store.ui.step - 1];
    if (!s) return;
    if (!title.value) title.value = inLanguage(s.title, store.ui.lang);
    if (!caption.value) caption.value = inLanguage(s.caption, store.ui.lang);
    panel.value = s.panel || "";
  });
  $("#lesson-maker-add").addEventListener("click", () => {
    const words = [title.value.trim(), caption.value.trim()];
    if (!words[0] || !words[1]) {
      notify({ key: "lessonMakerNeedsWords" }, "error", "lesson-maker");
      (words[0] ? caption : title).focus();
      return;
    }
    // the step: what is on screen now, its words in the page's language
    const lang = store.ui.lang;
    steps.push({ scene: sceneToFile(store.scene, store.ctx), title: { [lang]: words[0] }, caption: { [lang]: words[1] },
      ui: { view: store.ui.view, compare: store.ui.compare }, panel: panel.value || null, controls: [] });
    title.value = caption.value = "";
    showCount();
  });
  $("#lesson-maker-download").addEventListener("click", () => {
    const text = JSON.stringify({ steps }, null, 2) + "\n";
    download("lesson.json", new Blob([text], { type: "application/json" }));
  });
  store.subscribe(["lang"], showCount);
  showCount();
  return { get steps() { return steps; } };
}
