// lesson/lesson.js: the lesson, the lecture's steps in its order (lesson/lesson.json). Each step is a
// scene file of lesson/ (the usual format), a title and caption in Italian and English, the
// settings it opens with (a view, a comparison), the panel it brings into sight and the controls
// it puts first. Next / previous: the on-screen buttons, ArrowRight / ArrowLeft, and PageDown /
// PageUp (what presentation clickers send; the keys in ui/keys.js), all through the step's parts first. The step is a setting of the store (ui.step, 1-based,
// null outside the lesson), so it is in the URL like the others (scene/io.js).
import { DEFAULT_UI, keysWhere } from "../scene/settings.js";
import { CONTRACT } from "../scene/contract.js";
import { say } from "../ui/i18n.js";
import { clone } from "../core/values.js";
import { setModal } from "../ui/modal.js";
import { toggleHelp } from "../ui/shortcuts.js";
import { createQuestions } from "./questions.js";
import { checkStep, error as mistake, formatLessonError } from "./lesson-check.js";

export const LESSON_FOLDER = "lesson/";
// The figures a step shows beside its caption (moved there from their panels, and back after).
// The plots move as their live box; the step's own plot alone is shown (style.css, by data-plot).
// The materials' slide moves nowhere: it is shown in a column of its own beside the view (style.css).
const PANELS = { tennis: [".tennis-controls", "#tennis-figure"], attenuation: ["#plots-figures"], spot: ["#plots-figures"],
  lobe: ["#plots-figures"], equation: ["#equation"], probe: ["#equation", "#probe-values"], materials: [] };
// What a step sets (to its own value or the default: the tennis balls too, which step 1's words count);
// it leaves the rest (the language, the text size, the resolution) as they were.
const STEP_RESETS = keysWhere((s) => s.stepResets);

// The lesson file and every step's scene, fetched and validated once (the steps then switch at
// once, and a class can go on without the network): {steps: [{...step, scene}], own, problems}.
// validator: a promise of validated(text, name) -> {scene, problems, errors, unreadable} (scene/io.js); the
// files download while it is still being made. ?lesson=URL (relative to the page, on its host) is a
// lecturer's own lesson (docs/lesson-format.md): its scenes relative to it, each step checked
// (lesson/lesson-check.js) and a broken one left out with one message that says which and why.
export async function loadLesson(validator) {
  const asked = new URLSearchParams(location.search).get("lesson");
  if (asked !== null) return loadOwnLesson(asked, validator);
  const problems = [];
  let steps = [];
  try {
    const response = await fetch(`${LESSON_FOLDER}lesson.json`);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    steps = (await response.json()).steps;
  } catch (e) {
    return { steps: [], problems: [{ key: "lessonMissing", args: { reason: e.message } }] };
  }
  const texts = await Promise.all(steps.map((s) => fetch(LESSON_FOLDER + s.scene)
    .then((r) => (r.ok ? r.text() : Promise.reject(new Error(`HTTP ${r.status}`))))
    .catch((e) => ({ failed: e.message }))));
  const validated = await validator;
  steps = steps.map((s, i) => {
    if (texts[i].failed !== undefined) {
      problems.push({ key: "sceneHttp", args: { name: LESSON_FOLDER + s.scene, status: texts[i].failed } });
      return { ...s, scene: validated("{}", s.scene).scene };
    }
    const r = validated(texts[i], LESSON_FOLDER + s.scene);
    problems.push(...r.problems);
    return { ...s, file: s.scene, scene: r.scene };
  });
  return { steps, problems };
}

// A lecturer's lesson at `asked` (relative to the page): its good steps, and a message per broken one.
async function loadOwnLesson(asked, validator) {
  const url = new URL(asked, location.href);
  const said = (n, errors) => (lang) => `${asked}: ${errors.map((e) => formatLessonError(n, e, lang)).join("; ")}`;
  if (url.origin !== location.origin) return { steps: [], own: true, problems: [said(null, [mistake([], "other_host", asked, {}, true)])] };
  let raw;
  try {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    raw = await response.text();
  } catch (e) {
    return { steps: [], own: true, problems: [{ key: "lessonMissing", args: { reason: `${asked}: ${e.message}` } }] };
  }
  try { raw = JSON.parse(raw); } catch (e) {
    return { steps: [], own: true, problems: [said(null, [mistake([], "not_json", e.message, { kind: "json" }, true)])] };
  }
  const listed = raw !== null && typeof raw === "object" ? raw.steps : undefined;
  if (!Array.isArray(listed) || !listed.length) return { steps: [], own: true, problems: [said(null, [mistake(["steps"], "no_steps", listed, {})])] };
  const panels = Object.keys(PANELS);
  const texts = await Promise.all(listed.map((s) => {
    if (s === null || typeof s !== "object") return null;
    if (typeof s.scene !== "string" || !s.scene) return s.scene && typeof s.scene === "object" ? JSON.stringify(s.scene) : null;
    const where = new URL(s.scene, url);
    return fetch(where).then((r) => (r.ok ? r.text() : Promise.reject(new Error())))
      .catch(() => ({ failed: mistake(["scene"], "no_scene_file", where.href, { kind: "scene" }, true) }));
  }));
  const validated = await validator;
  const steps = [], problems = [];
  listed.forEach((s, i) => {
    const errors = checkStep(s, panels);
    let scene = null;
    if (texts[i] && texts[i].failed) errors.push(texts[i].failed);
    else if (typeof texts[i] === "string") {
      const r = validated(texts[i], "scene");
      errors.push(...r.errors.map((e) => ({ ...e, path: ["scene", ...e.path] })));
      scene = r.scene;
    }
    if (errors.length) problems.push(said(i + 1, errors));
    else steps.push({ ...s, file: typeof s.scene === "string" ? s.scene : undefined, scene });
  });
  return { steps, own: true, problems };
}

// A step's words in `lang`, or in English, or in Italian (a lecturer's lesson may have one language).
export const inLanguage = (words, lang) => words[lang] ?? words.en ?? words.it;

// The settings a step opens with: its own, and the others as a page opens.
export function stepSettings(lesson, n) {
  const step = lesson.steps[n - 1];
  const ui = { step: n };
  for (const k of STEP_RESETS) ui[k] = DEFAULT_UI[k];
  for (const [k, v] of Object.entries(step.ui || {})) if (k in DEFAULT_UI) ui[k] = v;
  return ui;
}

// The parts of the equation the lesson has taught by step n (its steps' "teaches", in order; drawn
// by panels/equation.js lessonEquation): {taught: up to step n, now: at step n}, null outside the lesson.
export function taughtAt(lesson, n) {
  // (a lesson that says nothing of what it teaches, as a lecturer's may, shows the whole equation)
  if (!n || !lesson.steps[n - 1] || !lesson.steps.some((s) => s.teaches)) return null;
  const parts = (s) => s.teaches || [];
  return { taught: new Set(lesson.steps.slice(0, n).flatMap(parts)), now: new Set(parts(lesson.steps[n - 1])) };
}

// The lesson's card (#lesson, atop the side column), its keys, and what each step opens.
// probeAt(x, y), probeShare(u, v): the probe (panels/probe.js); canvas: the view; renderer(): its renderer
// (lesson/questions.js reads the objects' pixels back); history: undo and redo
// (scene/history.js), which a step begins afresh.
export function setupLesson({ store, lesson, probeAt, probeShare, canvas, renderer, history }) {
  const $ = (sel) => document.querySelector(sel);
  const bar = $("#lesson"), count = lesson.steps.length;
  let left = null;          // the step the lesson was left at: the clicker and the drawer's button resume there

  function goTo(n) {
    if (!count) return;
    toggleOverview(false);
    n = Math.max(1, Math.min(count, n));
    questions.reset();        // the step opens as its scene file has it: none of its parts shown
    // an exercise open closes first: closing, it puts back the scene it found (exercises/compute.js),
    // which must come before the step's, not over it
    if (store.ui.exercise) { store.set({ exercise: "" }); store.flush(); }
    store.loadScene(clone(lesson.steps[n - 1].scene));
    store.set(stepSettings(lesson, n));
    history.clear();          // the clicker's step is not an edit to undo: this step's edits are
    store.flush();            // the controls rebuilt and the view drawn before the probe looks
    probeStep();
  }
  // The step's own pixel probed, if it has one (a step arrived at, or opened by a bare #step=N link).
  function probeStep() {
    const probe = step() && lesson.steps[step() - 1].probe;
    if (probe) probeShare(probe[0], probe[1]);
  }

  // The step's figures beside its caption, their headings in the side column hidden (nothing
  // under them); the last step's figures back where they were, their headings shown again.
  const away = [], headings = [];   // [element, placeholder]; the headings hidden
  function showFigures() {
    for (const [e, mark] of away.splice(0)) mark.replaceWith(e);
    for (const h of headings.splice(0)) h.hidden = false;
    const n = step();
    const box = $("#lesson-figure");
    for (const sel of (n && PANELS[lesson.steps[n - 1].panel]) || []) {
      const e = $(sel), mark = document.createComment(sel), heading = e.previousElementSibling;
      if (heading && heading.tagName === "H2" && !headings.includes(heading)) { heading.hidden = true; headings.push(heading); }
      e.replaceWith(mark);
      box.append(e);
      away.push([e, mark]);
    }
    box.hidden = away.length === 0;
    $(".side").scrollTop = 0;      // the step's title, caption and figure in sight
  }
  const step = () => store.ui.step;
  const questions = createQuestions({ store, lesson, probeAt, probeShare, canvas, renderer, goTo: (n) => goTo(n) });

  // The controls a step puts first ("In questo passo"): moved out of the drawer's panel into the
  // step's card, under its figure, in the step's order: beside what they change, the drawer closed.
  // Moved, not copied: each parameter has one live control. The last step's go back to their place
  // (into a panel since built anew, if it was: gone with it); a panel built anew gives its own.
  const lent = [];   // [control, placeholder] in the card
  function putControlsFirst() {
    for (const [ctl, mark] of lent.splice(0)) { ctl.hidden = false; mark.replaceWith(ctl); }
    const old = $("#lesson-controls");
    if (old) old.remove();
    const s = step() && lesson.steps[step() - 1];
    if (!s || !s.controls.length) return;
    const box = document.createElement("section");
    box.id = "lesson-controls";
    box.className = "lesson-controls";
    const title = document.createElement("h2");
    title.textContent = say(store.ui.lang, "lessonControls");
    box.append(title);
    for (const path of s.controls) {
      const found = document.querySelectorAll(`#controls [data-path="${path}"], #controls [data-path^="${path}."]`);
      for (const e of found) {
        const ctl = e.closest(".ctl");
        if (!ctl || box.contains(ctl)) continue;
        const mark = document.createComment(path);
        ctl.replaceWith(mark);
        box.append(ctl);
        lent.push([ctl, mark]);
      }
    }
    $("#lesson-figure").after(box);
    followLightType();
  }
  // A light's field in the card only where the light's type uses it (the contract's light_fields): a
  // directional light its direction D, a point light its position P_l, a spot both and its cone. A
  // field its type does not use goes back to the drawer meanwhile (its one live control stays at hand).
  function followLightType() {
    let changed = false;
    for (const entry of lent) {
      const [ctl, mark] = entry;
      const at = /^lights\.(\d+)\.(\w+)/.exec(ctl.querySelector("[data-path]")?.dataset.path || "");
      const light = at && store.scene.lights[Number(at[1])], uses = at && CONTRACT.light_fields.applies_to[at[2]];
      const aside = Boolean(light && uses && !uses.includes(light.type));
      const card = $("#lesson-controls");
      if (!card || aside === !card.contains(ctl)) continue;
      if (aside) { entry.inCard = entry.inCard || document.createComment("card"); ctl.replaceWith(entry.inCard); mark.after(ctl); }
      else if (entry.inCard) entry.inCard.after(ctl);
      changed = true;
    }
    if (changed) refit();
  }

  // The caption cut to the lines that leave the step's plot and its own controls in sight on a
  // projector (the side column not scrolled for them); its button shows it whole, the column then scrolls.
  const WIDE = matchMedia("(min-width: 821px)");
  let whole = false, fitting = 0, madeHeight = -1;   // the caption opened whole, until the step changes; a fit asked for; the figure's height the last fit left
  function fitCaption() { fitNow(); madeHeight = $("#lesson-figure").getBoundingClientRect().height; }
  function fitNow() {
    fitting = 0;
    const cap = $("#lesson-caption"), more = $("#lesson-more"), side = $(".side");
    cap.classList.remove("clamped");
    cap.style.webkitLineClamp = "";
    $("#lesson-figure").classList.remove("fitted");
    for (const e of $("#lesson-reveals").children) { e.classList.remove("clamped"); e.style.webkitLineClamp = ""; }
    $("#lesson-controls")?.classList.remove("hints-off");
    more.hidden = true;
    if (!step() || bar.hidden || !WIDE.matches) return;
    // the step's plot; the tennis figure once the step's parts are under way (step 1's questions and
    // answers name the figure, whose angle they ask about), its caption read whole before
    const figures = questions.shown ? "[data-plot], #tennis-figure" : "[data-plot]";
    const plot = [...$("#lesson-figure").querySelectorAll(figures)].find((e) => e.getBoundingClientRect().height > 0);
    // the caption and the parts make room for every own control of the step (steps 5 and 11's D lay
    // below the foot when the parts made room for the first alone); the plot, for its first
    const own = [...document.querySelectorAll("#lesson-controls .ctl")];   // a step may have none
    const all = [plot, ...own].filter(Boolean), first = [plot, own[0]].filter(Boolean);
    const foot = Math.min(side.getBoundingClientRect().bottom, innerHeight) - 4;
    // px below the column's foot, as if the column were not scrolled (a student may have scrolled it)
    let kept = all;
    const past = () => Math.max(...kept.map((e) => e.getBoundingClientRect().bottom)) + side.scrollTop - foot;
    if (!kept.length || past() <= 0) return;
    more.hidden = false;
    more.textContent = whole ? say(store.ui.lang, "lessonLess") : say(store.ui.lang, "lessonMore");
    more.setAttribute("aria-expanded", String(whole));
    if (whole) return;
    const line = parseFloat(getComputedStyle(cap).lineHeight) || 20;
    let keep = Math.max(1, Math.round(cap.getBoundingClientRect().height / line) - Math.ceil(past() / line));
    cap.classList.add("clamped");
    cap.style.webkitLineClamp = String(keep);
    while (keep > 1 && past() > 0) cap.style.webkitLineClamp = String(--keep);
    // Still past at one line (large text, the step's parts revealed): the parts revealed before the
    // last one cut to a line each, then the plot drawn smaller, to half its height.
    for (const e of [...$("#lesson-reveals").children].slice(0, -1)) {
      if (past() <= 0) break;
      e.classList.add("clamped");
      e.style.webkitLineClamp = "1";
    }
    // Still past: the words under D give way (said at step 1, where D first shows, and kept in the
    // drawer's control; step 5's two colours and D lay under the foot at 1280x720).
    if (past() > 0 && own.some((e) => e.querySelector(".ctl-hint"))) $("#lesson-controls").classList.add("hints-off");
    // Then the plot drawn smaller, to half its height at most: for every own control where that is
    // enough, else for the first.
    const drawing = plot && (plot.matches("svg") ? plot : plot.querySelector("svg"));
    const h = drawing ? drawing.getBoundingClientRect().height : 0;
    if (!(past() <= h / 2)) kept = first;
    if (drawing && past() > 0) {     // on the figure, not the drawing: a plot redrawn (a slider dragged) keeps it
      $("#lesson-figure").style.setProperty("--plot-most", `${Math.max(h / 2, h - past())}px`);
      $("#lesson-figure").classList.add("fitted");
    }
  }
  // Not while a pointer is down (a slider dragged: its plot redrawn must not move it under the hand).
  let held = false, owed = false;
  const refit = () => { if (held) owed = true; else if (!fitting) fitting = requestAnimationFrame(fitCaption); };
  addEventListener("pointerdown", () => { held = true; }, true);
  for (const type of ["pointerup", "pointercancel"]) {
    addEventListener(type, () => { held = false; if (owed) { owed = false; refit(); } }, true);
  }
  $("#lesson-more").addEventListener("click", () => { whole = !whole; fitCaption(); });
  // the column (the window, the bar), the figure drawn; not the figure's size the fit itself made
  const sizes = new ResizeObserver((entries) => {
    if (entries.every((e) => e.target === $("#lesson-figure") && Math.abs(e.target.getBoundingClientRect().height - madeHeight) < 0.5)) return;
    refit();
  });
  for (const e of [$(".side"), $("#lesson-figure")]) sizes.observe(e);
  new MutationObserver(refit).observe($("#lesson-reveals"), { childList: true, subtree: true, characterData: true });
  questions.onChange(refit);     // a part shown or hidden (a question asked adds no line, yet keeps the figure now)
  WIDE.addEventListener("change", refit);

  function show() {
    const n = step();
    bar.hidden = !n;
    for (const b of document.querySelectorAll(".lesson-start")) {   // the top bar's, and the drawer's (a phone's bar has no room)
      b.hidden = Boolean(n) || !count;
      b.textContent = left ? say(store.ui.lang, "lessonResume", { n: left }) : say(store.ui.lang, "lessonStart");
    }
    document.body.dataset.lessonPanel = (n && lesson.steps[n - 1].panel) || "";
    if (!n) return;
    const s = lesson.steps[n - 1], lang = store.ui.lang;
    // a lesson brings its own words, by language; a step not yet in the page's language is shown
    // in English, and says so
    // (a lecturer's own lesson may be in one language: Italian only, or English only)
    const own = lang in s.title && lang in s.caption, other = "en" in s.caption ? "en" : "it";
    $("#lesson-title").textContent = `${n}. ${inLanguage(s.title, lang)}`;
    $("#lesson-caption").textContent = own ? s.caption[lang]
      : `${s.caption[other]} ${other === "en" ? say(lang, "lessonInEnglish") : say(lang, "lessonInItalian")}`;
    $("#lesson-count").textContent = say(lang, "lessonCount", { n, count });
    $("#lesson-prev").disabled = n <= 1;
    // the last step: next still shows its parts, then the summary (as PageDown)
    $("#lesson-next").disabled = n >= count && !(s.fragments || []).length && !lesson.steps.some((x) => (x.questions || []).length);
  }

  // The overview (o, as Reveal.js's): every step's title, a button each; the one shown (or left) marked
  // and focused; a click (or Enter on it) goes there; o again, Esc or "close" close it.
  const overview = $("#overview");
  function toggleOverview(open = overview.hidden) {
    if (open === !overview.hidden) return;
    if (open) {
      const lang = store.ui.lang, at = step() || left || 1, list = $("#overview-list");
      list.replaceChildren(...lesson.steps.map((s, i) => {
        const li = document.createElement("li"), b = document.createElement("button");
        b.type = "button";
        b.textContent = `${i + 1}. ${inLanguage(s.title, lang)}`;
        if (i + 1 === at) b.setAttribute("aria-current", "step");
        b.addEventListener("click", () => goTo(i + 1));
        b.addEventListener("focus", () => select(i));   // Tab moves the selection too
        li.append(b);
        return li;
      }));
      toggleHelp(false);          // one dialog at a time (the help's would leave this one inert)
      questions.closeSummary();
      setModal(overview, true);
      select(at - 1);
    } else setModal(overview, false);
  }
  // The overview's selection (as Reveal.js's): one step marked and focused; the clicker's keys and
  // the arrows move it (ui/keys.js "overview"), Enter opens it.
  let selected = 0;
  const choices = () => [...$("#overview-list").querySelectorAll("button")];
  function select(i) {
    const all = choices();
    selected = Math.max(0, Math.min(all.length - 1, i));
    all.forEach((b, j) => b.classList.toggle("selected", j === selected));
    if (document.activeElement !== all[selected]) all[selected].focus({ preventScroll: true });
    all[selected].scrollIntoView({ block: "nearest" });
  }
  // Enter: the focused button of the overview ("close" included), else the selected step
  function openSelected() {
    const a = document.activeElement;
    if (a && a.matches("button") && overview.contains(a)) a.click(); else goTo(selected + 1);
  }
  $("#overview-close").addEventListener("click", () => toggleOverview(false));
  // The card's buttons (a click, a tap, Enter on them) go as the clicker does: the step's parts first.
  $("#lesson-prev").addEventListener("click", () => previousPart());
  $("#lesson-next").addEventListener("click", () => nextPart());
  for (const b of document.querySelectorAll(".lesson-start")) b.addEventListener("click", () => goTo(left || 1));
  $("#lesson-exit").addEventListener("click", () => store.set({ step: null }));
  // Left however it was (the button, a scene imported, a mesh opened, a scene link, a pitfall, undo):
  // the clicker and the drawer's button resume at the step it was left at.
  let was = step();
  store.subscribe(["step"], () => { if (was && !step()) left = was; was = step(); });
  store.subscribe(["step", "lang"], show);
  store.subscribe(["step"], showFigures);
  store.subscribe(["step"], putControlsFirst);
  store.subscribe(["scene.lights"], followLightType);
  store.subscribe(["step"], () => { whole = false; });
  store.subscribe(["step", "lang", "large"], refit);
  $("#controls").addEventListener("controls-built", putControlsFirst);   // a new scene, a language, a light added or removed
  $("#controls").addEventListener("controls-built", refit);
  show();
  showFigures();
  putControlsFirst();
  refit();
  // The keys' next and previous (ui/keys.js): a step on, or outside the lesson back where it was left
  // (never shown yet: its first step, as the lesson's button).
  const move = (by) => goTo(step() ? step() + by : left || 1);
  // The clicker's next and previous (ui/keys.js): the step's parts first (lesson/questions.js), then
  // the next step; past the last step's last part, the summary of the questions.
  const nextPart = () => {
    if (step() && questions.next()) return;
    if (step() === count) questions.summary(); else move(1);
  };
  // Back from the summary (PageDown opened it past the last part): the summary closed, the last step as it was.
  const previousPart = () => {
    if (questions.summaryShown) questions.closeSummary();
    else if (!(step() && questions.previous())) move(-1);
  };
  // a key that changes the step (Home, End, a number) closes the summary first, then goes
  const going = (n) => { questions.closeSummary(); goTo(n); };
  return {
    goTo, next: () => move(1), previous: () => move(-1), probeStep, nextPart, previousPart, questions,
    first: () => going(1), last: () => going(count), overview: () => toggleOverview(), closeOverview: () => toggleOverview(false),
    overviewNext: () => select(selected + 1), overviewPrevious: () => select(selected - 1), overviewOpen: openSelected,
    // a typed step number (ui/keys.js "number"): that step, where the lesson has it
    jumpTo: (n) => { if (Number.isInteger(n) && n >= 1 && n <= count) going(n); },
    get steps() { return lesson.steps; }, get shown() { return Boolean(step()); }, get left() { return left; }, get overviewShown() { return !overview.hidden; },
  };
}
