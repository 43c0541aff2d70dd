// lesson/questions.js: a step's fragments and its questions (issues 18 and 19: "predict, then see").
// A step's `fragments` (lesson/lesson.json) are what the clicker's next press reveals, in order,
// before the next step: {show, text} shows a part (the next term of the equation, the other half of
// a comparison: the scene's and the settings' changes of `show`, a pixel probed, a line under the
// caption), {question: id} asks a step's question and, at the press after, shows its answer. The
// previous press hides the last part shown again (the view back as it was). In class the view
// freezes behind the question (the room votes by hand) and the next press shows the answer; alone
// the student picks a choice (a click, or Tab and Enter), hears right or wrong, and sees the answer
// in the view with the probe's numbers in its explanation. The summary: per step, right first time
// or not, each miss a button back to its step.
import { clone } from "../core/values.js";
import { say } from "../ui/i18n.js";
import { setModal } from "../ui/modal.js";

// A step's presses: [{show}] or [{ask: q}, {answer: q}] for each fragment, in order.
export function stepParts(step) {
  const questions = step.questions || [];
  return (step.fragments || []).flatMap((f) => {
    if (f.question === undefined) return [{ show: f }];
    const q = questions.find((x) => x.id === f.question);
    return q ? [{ ask: q }, { answer: q }] : [];
  });
}

// The probe's numbers an explanation names ({NdotL}, {diffuse}, {specular}, {dot}, {att}, {spot},
// {d}, {angle}, {rgb}, {c1}, {c2}, {c3}): the first light's, as the probe's panel has them; "?" where none was probed.
function probeNumbers(probe) {
  const f = (x) => (x === null || x === undefined ? "?" : x.toFixed(2));
  if (!probe) return {};
  const l = probe.values.lights[0] || {}, r = probe.readout.lights[0] || {};
  return { NdotL: f(l.NdotL), diffuse: f(l.diffuse), specular: f(l.specular), dot: f(r.dot), att: f(l.att),
    spot: f(l.spot), d: f(r.d), angle: r.angle === null || r.angle === undefined ? "?" : r.angle.toFixed(1), rgb: probe.pixel8.join(", "),
    ...Object.fromEntries(((probe.scene.lights[0] || {}).attenuation || []).map((c, i) => [`c${i + 1}`, String(c)])) };
}
const filled = (text, numbers) => text.replace(/\{(\w+)\}/g, (all, k) => (k in numbers ? numbers[k] : all));

// store, lesson ({steps}), probeAt(x, y) and probeShare(u, v) (panels/probe.js), canvas: the view, renderer():
// the renderer drawing it (gl/renderer.js; a new one after a lost context); goTo(n): a step of the lesson.
export function createQuestions({ store, lesson, probeAt, probeShare, canvas, renderer, goTo }) {
  const $ = (sel) => document.querySelector(sel);
  const box = $("#question"), choices = $("#question-choices"), verdict = $("#question-verdict"), explain = $("#question-explain");
  const reveals = $("#lesson-reveals"), summary = $("#summary");
  const wrap = canvas.closest(".view-wrap");
  let done = [];            // the presses shown at this step: {part, before}
  const watchers = [];      // told after every part shown or hidden (the presenter's window, lesson/presenter.js)
  const first = {};         // "step:id" -> the first choice was right (true) or wrong (false)
  const shown = {};         // "step:id" -> its answer shown by the clicker (to the class), whoever chose
  const inLang = (w) => w[store.ui.lang] || w.en;   // a lesson's own words, by language
  const parts = () => (store.ui.step ? stepParts(lesson.steps[store.ui.step - 1]) : []);

  // The scene the lesson has at this point of the step: its file's, with the scene changes of the
  // parts shown so far (not what a student changed meanwhile).
  function lessonScene() {
    const scene = clone(lesson.steps[store.ui.step - 1].scene);
    for (const d of done) {
      for (const [path, value] of Object.entries((d.part.show && d.part.show.show && d.part.show.show.scene) || {})) {
        const keys = path.split(".").map((k) => (/^\d+$/.test(k) ? Number(k) : k)), last = keys.pop();
        keys.reduce((o, k) => o[k], scene)[last] = clone(value);
      }
    }
    return scene;
  }
  // The view as a part shows it, on `base` where given (the lesson's scene, where the student changed
  // it); what it was before, to hide the part again.
  function apply(show = {}, base = null) {
    const before = { scene: clone(store.scene), ui: {}, probe: store.ui.probe, aside: store.aside };
    if (base && JSON.stringify(base) !== JSON.stringify(store.scene)) store.restoreScene(base);
    for (const k of Object.keys(show.ui || {})) before.ui[k] = store.ui[k];
    for (const [path, value] of Object.entries(show.scene || {}))
      store.editScene(path.split(".").map((k) => (/^\d+$/.test(k) ? Number(k) : k)), clone(value));
    if (show.ui) store.set(show.ui);
    store.flush();
    if (show.probe) probeShare(show.probe[0], show.probe[1]);
    return before;
  }
  // (its probe's pixel counted in the view as it was then: the side set aside for the box then)
  function unapply(before) {
    store.restoreScene(before.scene);
    store.set(before.ui);
    store.setAside(before.aside);
    store.flush();
    if (before.probe) { const [x, y] = before.probe.split(",").map(Number); probeAt(x, y); } else store.clearProbe();
  }
  // A question opens on its own step's scene: the view the answers before it showed (a term switched
  // off, n set, a pixel probed) taken back; what it was, to show it again (null: nothing taken back).
  function fresh() {
    const answered = done.filter((d) => d.part.answer);
    if (!answered.length) return null;
    const ui = {};
    for (const d of answered) for (const [k, v] of Object.entries(d.before.ui)) if (!(k in ui)) ui[k] = v;
    const now = { scene: clone(store.scene), ui: {}, probe: store.ui.probe, aside: store.aside };
    for (const k of Object.keys(ui)) now.ui[k] = store.ui[k];
    unapply({ scene: clone(answered[0].before.scene), ui, probe: answered[0].before.probe, aside: answered[0].before.aside });
    return now;
  }

  // Where the box goes. Narrow (a phone, a tablet upright: the step's card a sheet under the view)
  // a sheet of its own over the card, under its nav (previous, next stay in reach), its own scroll:
  // the whole view in sight. Wider, over the view: where the view has room for it off its objects
  // (its pixels read back), the arrows, the light's handles, the answer's pixel and a figure over the
  // view (placeFree); else in a side of the view set aside for it, the objects drawn beside (setAside);
  // else of its places (the foot, the top, a half of either, a column at a side) the first off the
  // pixel the question asks about (its answer's probe) and the probe's arrows, covering the least of
  // the objects (a small copy of the view, read back).
  const PLACES = ["", "top", "right", "left", "top right", "top left", "column left", "column right"];
  const LARGER = ["tall", "tall top", "column wide left", "column wide right"];   // only where none of those holds the words whole (large text)
  const SHAPES = ["top", "right", "left", "column", "tall", "wide"];
  const SCALES = [1, 0.92, 0.85, 0.78, 0.72];   // the box's words smaller only where no place holds them whole
  const narrow = window.matchMedia("(max-width: 820px)");
  const sample = document.createElement("canvas");
  let asked = null, follow = false;                   // the question in the box; answered: its verdict kept in sight
  function litUnder(rects) {
    const v = canvas.getBoundingClientRect(), w = (sample.width = 48), h = (sample.height = Math.max(1, Math.round(48 * v.height / v.width)));
    const g = sample.getContext("2d", { willReadFrequently: true });
    g.drawImage(canvas, 0, 0, w, h);
    const px = g.getImageData(0, 0, w, h).data;
    return (b) => {
      let lit = 0;
      for (let y = 0; y < h; y += 1) for (let x = 0; x < w; x += 1) {
        const cx = v.left + (x + 0.5) * v.width / w, cy = v.top + (y + 0.5) * v.height / h, i = 4 * (y * w + x);
        if (cx >= b.left && cx <= b.right && cy >= b.top && cy <= b.bottom && px[i + 3] > 0) lit += 1;
      }
      return lit;
    };
  }
  // The view's objects (its pixels with alpha > 0: gl/renderer.js clears to alpha 0) and the marks
  // (arrows, the answer's pixel, a figure over the view) as cells of CELL CSS px, 1 where taken;
  // sum(x0, y0, x1, y1): the cells taken in a rectangle, from their summed-area table.
  const CELL = 8;
  let seen = null;          // the objects' cells of the last picture read back, kept while the canvas holds it
  function objectCells(v, gw, gh) {
    const r = renderer(), key = [r.drawn, canvas.width, canvas.height, v.width, v.height].join();
    if (!seen || seen.renderer !== r || seen.key !== key) {
      const { width: cw, height: ch, data: px } = r.readCanvas(), sx = v.width / cw / CELL, sy = v.height / ch / CELL;
      const grid = new Uint8Array(gw * gh);
      for (let y = 0; y < ch; y += 1) {
        const row = Math.min(gh - 1, Math.floor((ch - 1 - y) * sy)) * gw;    // (read back from the bottom row)
        for (let x = 0; x < cw; x += 1) if (px[4 * (y * cw + x) + 3] > 0) grid[row + Math.min(gw - 1, Math.floor(x * sx))] = 1;
      }
      seen = { renderer: r, key, grid };
    }
    return seen.grid.slice();
  }
  function taken(v, marks) {
    const gw = Math.max(1, Math.ceil(v.width / CELL)), gh = Math.max(1, Math.ceil(v.height / CELL));
    const grid = objectCells(v, gw, gh);
    for (const m of marks) {
      const x0 = Math.max(0, Math.floor((m.left - v.left) / CELL)), x1 = Math.min(gw - 1, Math.floor((m.right - v.left) / CELL));
      const y0 = Math.max(0, Math.floor((m.top - v.top) / CELL)), y1 = Math.min(gh - 1, Math.floor((m.bottom - v.top) / CELL));
      for (let y = y0; y <= y1; y += 1) for (let x = x0; x <= x1; x += 1) grid[y * gw + x] = 1;
    }
    const S = new Uint32Array((gw + 1) * (gh + 1)), W = gw + 1;
    for (let y = 0; y < gh; y += 1) for (let x = 0; x < gw; x += 1)
      S[(y + 1) * W + x + 1] = grid[y * gw + x] + S[y * W + x + 1] + S[(y + 1) * W + x] - S[y * W + x];
    return { gw, gh, sum: (x0, y0, x1, y1) => S[y1 * W + x1] - S[y0 * W + x1] - S[y1 * W + x0] + S[y0 * W + x0] };
  }
  // A place for a box of w x h CSS px in the view, a cell clear of every object all round, nearest a
  // corner: {left, top} in the view's px, or null where the view has none.
  function freeSpot(v, t, w, h) {
    const bw = Math.ceil(w / CELL) + 2, bh = Math.ceil(h / CELL) + 2;
    let best = null;
    for (let y = 0; y + bh <= t.gh; y += 1) for (let x = 0; x + bw <= t.gw; x += 1) {
      if (t.sum(x, y, x + bw, y + bh)) continue;
      const score = Math.min(x, t.gw - x - bw) + Math.min(y, t.gh - y - bh);
      if (!best || score < best.score) best = { score, x, y };
    }
    return best && { left: Math.max(0, Math.min(v.width - w, (best.x + 1) * CELL)), top: Math.max(0, Math.min(v.height - h, (best.y + 1) * CELL)) };
  }
  const WIDTHS = [15, 16.5, 18, 20, 22, 25, 28];    // the box's widths tried, in rem: the narrowest that has room wins
  function putAt(x, y, w) {
    box.classList.add("at");
    box.style.setProperty("--question-x", `${Math.round(x)}px`);
    box.style.setProperty("--question-y", `${Math.round(y)}px`);
    box.style.setProperty("--question-w", `${Math.round(w)}px`);
  }
  // Off the objects where the view has the room, the box's words at their size and whole (true), else false.
  function placeFree(v, marks) {
    const t = taken(v, marks), rem = parseFloat(getComputedStyle(document.documentElement).fontSize) || 16;
    const origin = wrap.getBoundingClientRect();
    const widths = WIDTHS.map((r) => r * rem).filter((x) => x <= v.width - 2 * CELL);
    for (const w of widths) {
      putAt(0, 0, w);
      const spot = freeSpot(v, t, w, box.offsetHeight);
      if (spot) { putAt(v.left - origin.left + spot.left, v.top - origin.top + spot.top, w); return true; }
    }
    box.classList.remove("at");
    return false;
  }
  // No room off the objects: a side of the view set aside for the box (view/views.js: the panels
  // drawn in the rest). Wider than high, a column at the left, as narrow as holds the words whole
  // (the objects the same size, moved right); else (higher than wide, or no column of at most
  // ASIDE_MAX holds them: large text) a band at the foot as high as the words (the objects smaller,
  // above it), up to BAND_MAX of the view (higher: the box over the least of the objects). The box there now, and off the
  // objects again once they are drawn (place's second look). True where a side was set aside.
  const ASIDE_MAX = 0.5, BAND_MAX = 0.75;   // (a band at BAND_MAX: step 8's sphere beside its table, large text, the answer open)
  const aside = (a) => { const was = store.aside; store.setAside(a); if (store.aside !== was) lookAgain(); };
  const setAside = (v) => (v.width >= 1.2 * v.height && asideLeft(v)) || asideBottom(v);
  function asideBottom(v) {
    const origin = wrap.getBoundingClientRect(), x = v.left - origin.left + CELL;
    putAt(x, v.top - origin.top + CELL, v.width - 2 * CELL);
    const share = (box.offsetHeight + 2 * CELL) / v.height;
    if (share > BAND_MAX) { box.classList.remove("at"); return false; }
    const was = store.aside && store.aside.side === "bottom" ? store.aside.share : 0;
    aside({ side: "bottom", share: Math.max(was, share) });
    putAt(x, v.bottom - origin.top - CELL - box.offsetHeight, v.width - 2 * CELL);
    return true;
  }
  function asideLeft(v) {
    const origin = wrap.getBoundingClientRect(), x = v.left - origin.left + CELL, y = v.top - origin.top + CELL;
    const rem = parseFloat(getComputedStyle(document.documentElement).fontSize) || 16;
    // never narrower than the column set aside now (the box's words moved it once: they stay), its
    // own width first (each look took the next wider one, and past ASIDE_MAX the band, then the narrowest again)
    const now = store.aside && store.aside.side === "left" ? store.aside.share * v.width - 2 * CELL : 0;
    for (const w of WIDTHS.map((r) => r * rem).filter((c) => c >= now - 0.5 && c + 2 * CELL <= ASIDE_MAX * v.width)) {
      putAt(x, y, w);
      if (box.offsetHeight > v.height - 2 * CELL) continue;
      aside({ side: "left", share: (w + 2 * CELL) / v.width });
      return true;
    }
    box.classList.remove("at");
    return false;
  }
  let again = 0;
  function place() {
    placeNow();
    lookAgain();
  }
  // once more after the view is drawn again (an answer changes the scene, an aside the panels: the objects move)
  function lookAgain() {
    if (!again) again = requestAnimationFrame(() => { again = requestAnimationFrame(() => { again = 0; placeNow(); }); });
  }
  function placeNow() {
    box.classList.remove(...SHAPES, "at");
    box.style.removeProperty("--question-top");
    box.style.removeProperty("--question-scale");
    const wide = !box.hidden && !narrow.matches && !document.documentElement.classList.contains("embed");
    if (!wide) store.setAside(null);      // the whole view the objects' again
    if (box.hidden) return;
    if (document.documentElement.classList.contains("embed")) { if (follow) toAnswer(); return; }   // ?embed: its frame's own place (layout.css)
    if (narrow.matches) {
      const nav = document.querySelector("#lesson:not([hidden]) .lesson-nav");
      if (nav) box.style.setProperty("--question-top", `${Math.round(nav.getBoundingClientRect().bottom) + 2}px`);
      if (follow) toAnswer();
      return;
    }
    const v = canvas.getBoundingClientRect();
    const rects = (sel) => [...wrap.querySelectorAll(sel)].map((e) => e.getBoundingClientRect());
    const marks = rects(".overlay .gizmo"), arrows = rects("svg.vector-arrows g");
    if (arrows.length) {     // the probe's figure as a whole (its arrows and what lies between them)
      marks.push({ left: Math.min(...arrows.map((a) => a.left)), top: Math.min(...arrows.map((a) => a.top)),
        right: Math.max(...arrows.map((a) => a.right)), bottom: Math.max(...arrows.map((a) => a.bottom)) });
    }
    const at = asked && asked.show && asked.show.probe;
    if (at) { const x = v.left + at[0] * v.width, y = v.top + at[1] * v.height; marks.push({ left: x - 12, top: y - 12, right: x + 12, bottom: y + 12 }); }
    // a figure the step shows over the view (the lecture's table of materials): kept in sight too
    const figures = rects(".material-slide").filter((r) => r.width > 0);
    if (placeFree(v, [...marks, ...figures])) { if (follow) toAnswer(); return; }
    if (setAside(v)) return;
    // no room off the objects: of the places below, the one over the least of them
    const lit = litUnder();
    const put = (where) => { box.classList.remove(...SHAPES); if (where) box.classList.add(...where.split(" ")); };
    let best = null;
    // the words whole first (nothing scrolls inside the box), then off the marks, off the figure, over the least of the objects
    search: for (const scale of SCALES) {
      if (scale !== 1) box.style.setProperty("--question-scale", String(scale));
      for (const places of [PLACES, LARGER]) {
        for (const where of places) {
          put(where);
          const b = box.getBoundingClientRect();
          const whole = box.scrollHeight <= box.clientHeight + 1;
          const off = marks.every((m) => b.right <= m.left || m.right <= b.left || b.bottom <= m.top || m.bottom <= b.top);
          const onFigure = figures.some((m) => !(b.right <= m.left || m.right <= b.left || b.bottom <= m.top || m.bottom <= b.top));
          const score = (whole ? 0 : 1e7) + (off ? 0 : 1e6) + (onFigure ? 1e5 : 0) + lit(b);
          if (!best || score < best.score) best = { where, score, scale };
        }
        if (best.score < 1e7) break search;      // a place holds it whole at this size
      }
    }
    put(best.where);
    if (best.scale !== 1) box.style.setProperty("--question-scale", String(best.scale));
    else box.style.removeProperty("--question-scale");
    if (follow) toAnswer();
  }
  // The verdict and the explanation in sight after the answer: the box scrolled to them.
  function toAnswer() {
    const end = explain.offsetTop + explain.offsetHeight - box.clientHeight;
    box.scrollTop = Math.max(0, Math.min(verdict.offsetTop - 4, end + 4));
  }

  // The question box over the view: asked (the choices open, the view frozen) or answered.
  // Frozen: the view takes no pointer (no orbit, no probe, no handle: style.css); the keys' focus stays.
  function freeze(on) { wrap.classList.toggle("frozen", on); box.dataset.state = on ? "asked" : "answered"; }
  // focus: the first choice takes the focus (asked from the card's button: a student alone, Tab and Enter).
  function ask(q, focus = false) {
    box.hidden = false;
    choices.replaceChildren(...q.choices.map((c, i) => {
      const b = document.createElement("button");
      b.type = "button";
      b.addEventListener("click", () => choose(q, i));
      return b;
    }));
    open = { q, picked: undefined };
    words();
    verdict.className = "";
    freeze(true);
    if (focus) choices.firstChild.focus({ preventScroll: true });
    asked = q;
    follow = false;
    box.scrollTop = 0;
    place();
  }
  // The answer: shown in the view, the right choice marked, the explanation with the probe's numbers;
  // picked: the student's choice (null where the clicker showed it).
  function answer(q, picked) {
    // an answer's numbers (a probed pixel) speak of the step's scene: shown on it, the student's back at the previous press
    const before = apply(q.show, q.show && q.show.probe ? lessonScene() : null);
    freeze(false);
    [...choices.children].forEach((b, i) => {
      b.disabled = true;
      b.classList.toggle("right", i === q.answer);
      b.classList.toggle("picked", i === picked);
    });
    verdict.className = picked === null ? "" : picked === q.answer ? "right" : "wrong";
    open = { q, picked };
    words();
    // the caption's sentence that says the answer, shown with it (under the caption)
    if (q.reveal) { const p = document.createElement("p"); p.textContent = inLang(q.reveal); p.dataset.reveal = q.id; reveals.append(p); }
    asked = q;
    follow = true;
    place();
    return before;
  }
  // The open question's words in the page's language: its prompt, its choices, the verdict and, once
  // answered, the explanation with the probe's numbers now (the scene changed: the probe looked again).
  let open = null;          // {q, picked}: picked undefined while asked, null where the clicker showed it
  function words() {
    if (!open) return;
    const { q, picked } = open, lang = store.ui.lang, right = inLang(q.choices[q.answer]);
    $("#question-prompt").textContent = inLang(q.prompt);
    [...choices.children].forEach((b, i) => { b.textContent = `${"ABCD"[i]}. ${inLang(q.choices[i])}`; });
    verdict.textContent = picked === undefined ? say(lang, "questionVote") : picked === null ? say(lang, "questionShown", { answer: right })
      : picked === q.answer ? say(lang, "questionRight") : say(lang, "questionWrong", { answer: right });
    // no probe (a change let it go): its numbers "?" and where they come from, until a pixel is probed again
    const text = inLang(q.explain), gone = !store.probe && /\{\w+\}/.test(text);
    explain.textContent = picked === undefined ? "" : gone ? `${text.replace(/\{\w+\}/g, "?")} ${say(lang, "questionProbeAgain")}`
      : filled(text, probeNumbers(store.probe));
  }
  // The lines shown under the caption (the parts' and the answers'), in the page's language.
  function revealWords() {
    const lines = done.flatMap((d) => (d.part.show ? (d.part.show.text ? [d.part.show.text] : []) : d.part.answer && d.part.answer.reveal ? [d.part.answer.reveal] : []));
    [...reveals.children].forEach((p, i) => { if (lines[i]) p.textContent = inLang(lines[i]); });
  }
  function choose(q, i) {
    const key = `${store.ui.step}:${q.id}`;
    if (!(key in first)) first[key] = i === q.answer;
    const last = done[done.length - 1];
    if (last && last.part.ask === q) done.push({ part: { answer: q }, before: answer(q, i) });
    showButton();
  }

  // The next part of the step, if it has one left (true), else false (the lesson moves on).
  function next(focus = false) {
    const part = parts()[done.length];
    if (!part) return false;
    let before = null;
    if (part.ask) { before = fresh(); ask(part.ask, focus); }
    else if (part.answer) { before = answer(part.answer, null); shown[`${store.ui.step}:${part.answer.id}`] = true; }
    let closed = null;     // the answer a part shown closes (its explanation spoke of the view before the part)
    if (!part.ask && !part.answer) {
      if (open && !box.hidden) { closed = open; box.hidden = true; open = null; freeze(false); store.setAside(null); }
      before = apply(part.show.show);
      if (part.show.text) { const p = document.createElement("p"); p.textContent = inLang(part.show.text); reveals.append(p); }
    }
    done.push({ part, before, closed });
    showButton();
    return true;
  }
  // The last part shown hidden again (true), or false where none is shown (the lesson moves back).
  function previous() {
    const last = done.pop();
    if (!last) return false;
    if (last.part.ask) { box.hidden = true; open = null; freeze(false); if (last.before) unapply(last.before); store.setAside(null); }
    else {
      unapply(last.before);
      if (last.part.answer) { if (last.part.answer.reveal) reveals.lastChild.remove(); ask(last.part.answer); }
      else if (last.part.show.text) reveals.lastChild.remove();
      if (last.closed) { open = last.closed; box.hidden = false; words(); place(); }   // the answer it had closed
    }
    showButton();
    return true;
  }
  // A step opened (or the lesson left): nothing of it shown yet.
  function reset() {
    toggleSummary(false);     // a step changed under the summary (Home, End, a number): the page not left inert
    done = [];
    open = null;
    box.hidden = true;
    store.setAside(null);
    freeze(false);
    box.dataset.state = "";
    reveals.replaceChildren();
    showButton();
  }
  // The card's button for the next part (the clicker's next press, for a student alone).
  function showButton() {
    const b = $("#lesson-part"), all = parts().length;
    b.hidden = all === 0;
    b.disabled = done.length >= all;
    b.textContent = done.length >= all ? say(store.ui.lang, "lessonPartsAll", { count: all })
      : say(store.ui.lang, "lessonPart", { n: done.length + 1, count: all });
    $("#lesson-prev").disabled = store.ui.step === 1 && done.length === 0;   // at step 1, "previous" hides its parts
    $("#summary-open").hidden = store.ui.step !== lesson.steps.length || !asks();
    for (const f of watchers) f();
  }
  // whether the lesson asks anything (a lecturer's may not: then it has no summary)
  const asks = () => lesson.steps.some((s) => (s.questions || []).length > 0);

  // The summary: per step with questions, each question right first time, missed, its answer shown
  // to the class (the clicker's press), or not answered.
  function toggleSummary(open = summary.hidden) {
    if (!open || !asks()) { if (!summary.hidden) setModal(summary, false); return; }
    const lang = store.ui.lang, list = $("#summary-list");
    let right = 0, answered = 0, toClass = 0, count = 0;
    list.replaceChildren(...lesson.steps.flatMap((s, i) => (s.questions || []).map((q) => {
      const li = document.createElement("li"), got = first[`${i + 1}:${q.id}`], seen = got === undefined && shown[`${i + 1}:${q.id}`];
      count += 1;
      if (got) right += 1;
      if (got !== undefined) answered += 1;
      if (seen) toClass += 1;
      li.dataset.result = seen ? "shown" : got === undefined ? "open" : got ? "right" : "wrong";
      const result = seen ? say(lang, "summaryShown", { answer: `${"ABCD"[q.answer]}. ${inLang(q.choices[q.answer])}` })
        : got === undefined ? say(lang, "summaryOpen") : got ? say(lang, "summaryRight") : say(lang, "summaryWrong");
      li.append(`${i + 1}. ${inLang(q.prompt)} `, result);
      if (!got) {
        const b = document.createElement("button");
        b.type = "button";
        b.textContent = say(lang, "summaryGo", { n: i + 1 });
        b.addEventListener("click", () => { toggleSummary(false); goTo(i + 1); });
        li.append(" ", b);
      }
      return li;
    })));
    // over the questions answered in this page only: a class that voted by hand answered none
    $("#summary-score").textContent = answered ? say(lang, "summaryScore", { right, count: answered })
      : toClass ? say(lang, "summaryClass", { shown: toClass, count }) : say(lang, "summaryNone");
    setModal(summary, true);
    $("#summary-close").focus({ preventScroll: true });
  }
  $("#summary-close").addEventListener("click", () => toggleSummary(false));
  $("#summary-open").addEventListener("click", () => toggleSummary(true));
  $("#lesson-part").addEventListener("click", () => next(true));
  store.subscribe(["step"], reset);
  store.subscribe(["lang"], () => { showButton(); words(); revealWords(); place(); });
  store.subscribe(["probe"], () => { if (open && open.picked !== undefined) words(); });   // the explanation's numbers, the probe's now
  store.subscribe(["probe", "scene", "frozen", "view", "compare", "large"], place);   // the arrows drawn again (view/overlays.js)
  window.addEventListener("resize", place);
  narrow.addEventListener("change", place);
  new ResizeObserver(() => place()).observe($("#lesson"));   // the card's sheet grown or shrunk: the box under its nav again
  reset();
  return { next, previous, reset, summary: () => toggleSummary(true), closeSummary: () => toggleSummary(false),
    get summaryShown() { return !summary.hidden; }, get shown() { return done.length; }, get first() { return { ...first }; },
    get count() { return parts().length; }, onChange: (f) => watchers.push(f),
    // the question in the box: its id, and whether its answer is shown (null: none asked)
    get asking() { return open && !box.hidden ? { id: open.q.id, answered: open.picked !== undefined } : null; } };
}
