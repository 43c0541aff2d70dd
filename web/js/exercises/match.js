// exercises/match.js: "match the target" (issue 19, as PhET's game screens). A target drawn from
// hidden parameters in the right half of the view (store.setTarget, view/views.js matchPanels),
// the student's scene in the left, the same object and camera; seven levels in the lecture's order,
// each offering only its own parameters; "check" compares the two halves' pixels over the object
// and says the largest difference in 1/255, marked on the view. 2 points at the first try, 1 at
// the second; the scores kept in the browser (localStorage), exported as a small file, reset.
// The targets come from the link's seed (exercises/random.js), so one link gives everyone the same.
import { clone } from "../core/values.js";
import { CONTRACT, fieldAt } from "../scene/contract.js";
import { validate } from "../scene/scene.js";
import { showShape } from "../scene/shape-view.js";
import { say, valueWords } from "../ui/i18n.js";
import { download } from "../ui/download.js";
import { seeded } from "./random.js";

// A match: the largest difference over the object's pixels at most THRESHOLD / 255. The targets
// lie on the controls' steps, so the student can set the target's own values exactly; drawn in the
// other half, they differ by at most 1/255 (measured, seeds 1-2, 1-4 at levels 2 and 4: 0 at six levels, 1 at the
// spot's, whose edge rasterizes half a canvas over). One step off gives at least 8/255 (level 3's z
// under a grazing directional light, seeds 1-4, 777, 4242; level 4's c2, c3: 10; 21 or more at the
// others; the other type of light at level 3: 92 or more), half a step (typed in the main panel) at
// least 6/255 where measured (levels 1, 2, 4-7): 2/255 takes the target's values with a margin and
// refuses every miss of a step, four times over.
export const THRESHOLD = 2;
const STORAGE = "lightingExplorer.match";      // localStorage: {seed: {level: {tries, points, done}}}
const POINTS = [2, 1];                         // at the first try, at the second; then none
// n's steps: the lecture's own (its picture of the shininess row) and between, about doubling
const N_VALUES = [...new Set([...CONTRACT.shininess_row, 2, 20, 50, 200])].sort((a, b) => a - b);
const steps = (lo, hi, step) => Array.from({ length: Math.round((hi - lo) / step) + 1 }, (_, i) => Number((lo + i * step).toFixed(6)));
const KD_HUE = [1, 0.55, 0.3];                 // k_d's colour; its slider is its intensity (largest channel, as ui/controls.js)
// level 3's types: the lecture's directional and positional lights (those without a spot's cone)
const LEVEL3_TYPES = CONTRACT.light_types.filter((t) => !CONTRACT.light_fields.applies_to.cutoff.includes(t));
// Level 3 on the plane, the light at (x, 1, z) over it or arriving from there: on a sphere N turns
// from point to point anyway, and a light 3 away looked the same either way. On the plane N is one
// vector, so a directional light (one L over the scene) lights it in one shade, its highlight where
// the eye sees the light's mirror image, while a positional one near it (L turning from point to
// point, N·L falling as cos θ away from under it) makes a bright pool fading to the edges: the
// type is seen at a glance, and the light's place in where the pool and the highlight are.
const LIGHT_Y = 1;

// The level's scenes, as scene files hold them (completed by the validator, camera by the shape's view).
const SPHERE = { mesh: { shape: "sphere", detail: 3 }, specular_model: "phong",
  material: { ambient: [0, 0, 0], diffuse: KD_HUE.map((c) => 0.8 * c), specular: [0.7, 0.7, 0.7], shininess: 10 },
  lights: [{ type: "directional" }] };
const PLANE = { mesh: { shape: "plane", detail: 6 }, specular_model: "blinn-phong",
  material: { ambient: [0, 0, 0], diffuse: [0.8, 0.8, 0.8], specular: [0, 0, 0], shininess: 0 } };

// A parameter of a level: the contract's field it is (its words), its values (the steps), the
// value it starts at, how it is read from a scene and written into one.
const light = (s) => s.lights[0];
const param = (id, field, values, start, get, set, suffix = "") => ({ id, field, values, start, get, set, suffix });
const greyOf = (c) => Math.max(...c);
const position = (s, x, z) => { light(s).position = [x, LIGHT_Y, z]; light(s).direction = [-x, -LIGHT_Y, -z]; };
// c1 from 1 (below it the cap min(., 1) hides a step), in steps of 0.5, each a visible change
const attenuation = (i) => param(`c${i + 1}`, "lights.attenuation", i === 0 ? steps(1, 2, 0.5) : steps(0, 1, 0.5),
  i === 0 ? 1 : 0, (s) => light(s).attenuation[i], (s, v) => { light(s).attenuation[i] = v; }, ` c${i + 1}`);

export const LEVELS = [
  { scene: SPHERE, params: [param("n", "material.shininess", N_VALUES, 10, (s) => s.material.shininess, (s, v) => { s.material.shininess = v; })] },
  { scene: { ...SPHERE, material: { ...SPHERE.material, shininess: 20 } }, params: [
    param("kd", "material.diffuse", steps(0.1, 1, 0.1), 0.5, (s) => greyOf(s.material.diffuse), (s, v) => { s.material.diffuse = KD_HUE.map((c) => Number((v * c).toFixed(6))); }),
    param("ks", "material.specular", steps(0, 1, 0.1), 0.5, (s) => greyOf(s.material.specular), (s, v) => { s.material.specular = [v, v, v]; })] },
  { scene: { ...PLANE, material: { ...PLANE.material, specular: [0.5, 0.5, 0.5], shininess: 20 }, lights: [{ type: "point" }] }, params: [
    param("type", "lights.type", LEVEL3_TYPES, "point", (s) => light(s).type, (s, v) => { light(s).type = v; }),
    param("x", "lights.position", steps(-2, 2, 1), 0, (s) => light(s).position[0], (s, v) => position(s, v, light(s).position[2]), " x"),
    param("z", "lights.position", steps(-2, 2, 1), 0, (s) => light(s).position[2], (s, v) => position(s, light(s).position[0], v), " z")],
  prepare: (s) => position(s, 0, 0) },
  { scene: { ...PLANE, lights: [{ type: "point" }] }, params: [0, 1, 2].map(attenuation),
    prepare: (s) => { light(s).position = [0.6, 1, 0.6]; } },
  { scene: { ...PLANE, lights: [{ type: "spot", position: [0, 1.6, 0], direction: [0, -1, 0] }] }, params: [
    param("cutoff", "lights.cutoff", steps(15, 40, 5), 30, (s) => light(s).cutoff, (s, v) => { light(s).cutoff = v; }),
    param("exponent", "lights.exponent", [0, 2, 5, 10, 20, 50], 0, (s) => light(s).exponent, (s, v) => { light(s).exponent = v; })],
  prepare: (s) => { light(s).position = [0, 1.6, 0]; light(s).direction = [0, -1, 0]; } },
  { scene: { ...SPHERE, material: { ...SPHERE.material, shininess: 20 } }, params: [
    param("shading", "shading", CONTRACT.shading_methods, "fragment", (s) => s.shading, (s, v) => { s.shading = v; }),
    param("detail", "mesh.detail", [1, 2, 3, 4], 3, (s) => s.mesh.detail, (s, v) => { s.mesh.detail = v; })] },
  { scene: SPHERE, params: [
    param("model", "specular_model", CONTRACT.specular_models, "blinn-phong", (s) => s.specular_model, (s, v) => { s.specular_model = v; }),
    param("n", "material.shininess", N_VALUES, 10, (s) => s.material.shininess, (s, v) => { s.material.shininess = v; })] },
];

// The level's hidden values, from the seed alone: each parameter one of its steps, never all of
// them where the student starts. seed, level (1..7) -> [value per parameter].
export function targetValues(seed, level) {
  const rng = seeded(seed * 16 + level), { params } = LEVELS[level - 1];
  for (;;) {
    const values = params.map((p) => rng.pick(p.values));
    if (values.some((v, i) => v !== params[i].start)) return values;
  }
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "text") e.textContent = v;
    else if (k === "class") e.className = v;
    else if (v !== null && v !== undefined && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  e.append(...children);
  return e;
}

function loadScores() {
  try { return JSON.parse(localStorage.getItem(STORAGE) || "{}") || {}; } catch { return {}; }
}
function saveScores(all) {
  try { localStorage.setItem(STORAGE, JSON.stringify(all)); } catch { /* storage off: the scores last the visit */ }
}

// The largest difference between the two halves' pixels, over the pixels where either half has
// the object (alpha > 0). pixels: {width, data} (row 0 at the top); left, right: the halves'
// scissors. -> {distance (in 1/255), pixel [x, y] in the left half or null, pixels (how many)}.
export function halvesDistance({ width, data }, left, right) {
  const [x0, y0, w, h] = left, dx = right[0] - x0;
  let worst = 0, at = null, count = 0;
  for (let y = y0; y < y0 + h; y++) {
    for (let x = x0; x < x0 + w; x++) {
      const i = (y * width + x) * 4, j = i + dx * 4;
      if (data[i + 3] === 0 && data[j + 3] === 0) continue;     // background in both: not the object
      count += 1;
      const d = Math.max(Math.abs(data[i] - data[j]), Math.abs(data[i + 1] - data[j + 1]), Math.abs(data[i + 2] - data[j + 2]));
      if (d > worst || !at) { worst = d; at = [x, y]; }
    }
  }
  return { distance: worst, pixel: at, pixels: count };
}

// rooms: {store, frame, canvas, box, ctx via store}.
export function createMatch({ store, frame, canvas, box }) {
  const ctx = store.ctx;
  let level = 1, opened = false, last = null;
  const marks = [0, 1].map((k) => el("div", { class: `match-mark${k ? " target" : ""}`, "aria-hidden": "true" }));
  const lang = () => store.ui.lang;
  const seed = () => store.ui.seed;
  const words = (key, args) => say(lang(), key, args);

  // The DOM, built once; its words put in by show().
  const levelLabel = el("label", { for: "match-level" });
  const levelSelect = el("select", { id: "match-level" });
  for (let i = 1; i <= LEVELS.length; i++) levelSelect.append(el("option", { value: String(i) }));
  const goal = el("p", { id: "match-goal", class: "note" });
  const controls = el("div", { id: "match-controls", class: "match-controls" });
  const check = el("button", { type: "button", id: "match-check" });
  const showAnswer = el("button", { type: "button", id: "match-show", hidden: true });
  const next = el("button", { type: "button", id: "match-next", hidden: true });
  const result = el("p", { id: "match-result", role: "status", "aria-live": "polite" });
  const score = el("p", { id: "match-score" });
  const seedLine = el("p", { id: "match-seed", class: "note" });
  const exportButton = el("button", { type: "button", id: "match-export" });
  const resetButton = el("button", { type: "button", id: "match-reset" });
  const view = {};                                // the level's controls: id -> {input, output, param}

  const spec = () => LEVELS[level - 1];
  const answer = () => targetValues(seed(), level);
  const record = () => { const all = loadScores(); return ((all[seed()] || {})[level]) || { tries: 0, points: 0, done: false }; };
  function keep(entry) {
    const all = loadScores();
    all[seed()] = { ...(all[seed()] || {}), [level]: entry };
    saveScores(all);
  }

  // The level's scene with the student's start values, or the target's (values given).
  function levelScene(values) {
    const s = validate(clone(spec().scene), ctx).scene;
    showShape(s);
    if (spec().prepare) spec().prepare(s);
    spec().params.forEach((p, i) => p.set(s, values ? values[i] : p.start));
    return s;
  }

  // The target: the student's scene as it is (camera, object, whatever else was changed), the
  // level's parameters at the hidden values.
  function targetOf(scene) {
    const t = clone(scene);
    spec().params.forEach((p, i) => p.set(t, answer()[i]));
    return t;
  }

  // A control changed: the student's scene with that parameter's step, through the store.
  function change(p, value) {
    const nextScene = clone(store.scene);
    p.set(nextScene, value);
    for (const key of ["material", "lights", "shading", "specular_model", "mesh"]) {
      if (JSON.stringify(nextScene[key]) !== JSON.stringify(store.scene[key])) store.editScene([key], nextScene[key]);
    }
  }

  function valueText(p, v) {
    if (typeof v === "string") return valueWords(lang(), p.field.split(".").pop(), v, CONTRACT);
    const f = fieldAt(ctx.params.scene.fields, p.field);
    return f.unit === "deg" ? `${v}°` : String(v);
  }

  function buildControls() {
    controls.replaceChildren();
    for (const key of Object.keys(view)) delete view[key];
    for (const p of spec().params) {
      const f = fieldAt(ctx.params.scene.fields, p.field);
      const id = `match-param-${p.id}`;
      const name = `${words(`param.${p.field}`)}${p.suffix}`;
      const label = el("label", { for: id }, name, f.symbol && !p.suffix ? el("span", { class: "symbol", text: ` ${f.symbol}` }) : "");
      let input, output = null;
      if (typeof p.values[0] === "string") {
        input = el("select", { id, "data-param": p.id });
        for (const v of p.values) input.append(el("option", { value: v, text: valueText(p, v) }));
        input.addEventListener("change", () => change(p, input.value));
      } else {
        input = el("input", { type: "range", id, min: 0, max: p.values.length - 1, step: 1, "data-param": p.id });
        output = el("output", { for: id });
        input.addEventListener("input", () => change(p, p.values[Number(input.value)]));
      }
      view[p.id] = { input, output, param: p };
      controls.append(el("div", { class: "ctl" }, label, el("div", { class: "row" }, input, output || "")));
    }
  }

  // The controls read back from the scene (a step nearest where the main panel left it).
  function syncControls() {
    for (const { input, output, param: p } of Object.values(view)) {
      const v = p.get(store.scene);
      if (output) {
        const k = p.values.reduce((best, x, i) => (Math.abs(x - v) < Math.abs(p.values[best] - v) ? i : best), 0);
        input.value = String(k);
        input.setAttribute("aria-valuetext", valueText(p, v));
        output.textContent = valueText(p, v);
      } else input.value = v;
    }
  }

  function clearMarks() { for (const m of marks) m.remove(); }

  function markAt(pixel, half) {
    const rect = canvas.getBoundingClientRect(), sx = rect.width / canvas.width, sy = rect.height / canvas.height;
    marks.forEach((m, k) => {
      m.style.left = `${(pixel[0] + 0.5 + k * half) * sx}px`;
      m.style.top = `${(pixel[1] + 0.5) * sy}px`;
      canvas.parentElement.append(m);
    });
  }

  // "Check": the two halves compared as drawn now.
  function runCheck() {
    frame.flush();
    frame.drawNow();
    const [left, right] = frame.panels;
    const found = halvesDistance(frame.renderer.readPixels(), left.scissor, right.scissor);
    const entry = record();
    const match = found.distance <= THRESHOLD;
    let points = null;
    if (!entry.done) {
      entry.tries += 1;
      if (match) { entry.points = POINTS[entry.tries - 1] || 0; entry.done = true; points = entry.points; }
      keep(entry);
    }
    last = { ...found, match, tries: entry.tries, points };
    clearMarks();
    if (!match && found.pixel) markAt(found.pixel, left.scissor[2]);
    show();
    return last;
  }

  // "Show the answer": the target's values in the student's controls; the level ends without points.
  function reveal() {
    const entry = record();
    if (!entry.done) keep({ ...entry, done: true, points: 0 });
    const values = answer();
    spec().params.forEach((p, i) => change(p, values[i]));
    last = { shown: true };
    clearMarks();
    show();
  }

  function startLevel(n) {
    level = n;
    last = null;
    clearMarks();
    store.loadScene(levelScene(null));
    buildControls();
    store.setTarget(targetOf(store.scene));
    show();
  }

  function pointsWords(p) { return words(`match.points.${p}`); }

  // The box's words and state, in the page's language.
  function show() {
    if (!opened) return;
    const all = loadScores()[seed()] || {};
    const entry = record();
    levelLabel.textContent = words("match.level");
    [...levelSelect.options].forEach((o, i) => {
      const e = all[i + 1];
      o.textContent = words(`match.name.${i + 1}`) + (e && e.done ? ` (${pointsWords(e.points)})` : "");
    });
    levelSelect.value = String(level);
    goal.textContent = words(`match.goal.${level}`);
    check.textContent = words("match.check");
    showAnswer.textContent = words("match.show");
    next.textContent = words("match.next");
    exportButton.textContent = words("match.export");
    resetButton.textContent = words("match.reset");
    const total = Object.values(all).reduce((t, e) => t + (e.points || 0), 0);
    score.textContent = words("match.score", { points: total, max: POINTS[0] * LEVELS.length });
    seedLine.textContent = words("match.seed", { seed: seed() });
    let text = "";
    if (last && last.shown) text = words("match.shown");
    else if (last && last.match) text = words("match.hit", { d: last.distance, t: THRESHOLD }) + (last.points === null ? "" : ` ${pointsWords(last.points)}`);
    else if (last) {
      text = words("match.miss", { d: last.distance, t: THRESHOLD });
      text += " " + (entry.done ? "" : entry.tries < POINTS.length ? words("match.tryAgain") : words("match.noMore"));
    }
    result.textContent = text.trim();
    showAnswer.hidden = !(last && !last.match && !last.shown && entry.tries >= POINTS.length);
    next.hidden = !(entry.done && level < LEVELS.length);
    if (Object.keys(view).length) {
      for (const { input, param: p } of Object.values(view)) {
        const lab = controls.querySelector(`label[for="${input.id}"]`);
        const f = fieldAt(ctx.params.scene.fields, p.field);
        lab.replaceChildren(`${words(`param.${p.field}`)}${p.suffix}`, f.symbol && !p.suffix ? el("span", { class: "symbol", text: ` ${f.symbol}` }) : "");
        if (input.tagName === "SELECT") [...input.options].forEach((o) => { o.textContent = valueText(p, o.value); });
      }
      syncControls();
    }
  }

  levelSelect.addEventListener("change", () => startLevel(Number(levelSelect.value)));
  check.addEventListener("click", runCheck);
  showAnswer.addEventListener("click", reveal);
  next.addEventListener("click", () => { startLevel(level + 1); levelSelect.focus(); });
  exportButton.addEventListener("click", () => {
    const all = loadScores()[seed()] || {};
    const levels = LEVELS.map((_, i) => ({ level: i + 1, ...(all[i + 1] || { tries: 0, points: 0, done: false }) }));
    const file = { exercise: "match", seed: seed(), threshold: THRESHOLD, levels,
      points: levels.reduce((t, e) => t + e.points, 0), max: POINTS[0] * LEVELS.length };
    download(`match-seed-${seed()}.json`, new Blob([JSON.stringify(file, null, 1) + "\n"], { type: "application/json" }));
  });
  resetButton.addEventListener("click", () => {
    const all = loadScores();
    delete all[seed()];
    saveScores(all);
    startLevel(level);
  });

  // The student's scene changed (a control, an orbit, the main panel): the target follows it.
  store.subscribe(["scene"], () => {
    if (!opened) return;
    clearMarks();
    store.setTarget(targetOf(store.scene));
    syncControls();
  });
  store.subscribe(["lang"], show);
  store.subscribe(["seed"], () => { if (opened) startLevel(level); });

  box.append(el("div", { class: "match-level" }, levelLabel, levelSelect), goal, controls,
    el("div", { class: "match-actions" }, check, showAnswer, next), result, score, seedLine,
    el("div", { class: "match-actions" }, exportButton, resetButton));

  return {
    open() { opened = true; startLevel(level); },
    close() { opened = false; clearMarks(); store.setTarget(null); },
    // for a test (window.lightingExplorer.exercises.match): what the student cannot see
    get level() { return level; },
    get answer() { return answer(); },
    get params() { return spec().params.map((p) => ({ id: p.id, values: p.values, start: p.start })); },
    get last() { return last; },
    threshold: THRESHOLD,
    check: runCheck,
  };
}
