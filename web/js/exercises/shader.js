// exercises/shader.js: "write the shader". The student writes one function of the lighting routine
// (exercises/shader-tasks.js, in the lecture's order) in GLSL ES 3.00, in an editor with line
// numbers; the rest of web/shaders/lighting.glsl is shown read-only. As the student types, the page
// compiles it (debounced) and shows each compiler error on the student's own line; "check" draws
// the check scenes (data/shader-checks.json) with the student's function and with the project's
// and passes where every pixel of every scene is within 1/255. On a miss: the two pictures and
// their difference, the worst pixel's terms side by side (the probe's own passes), and a named
// hint where the result is one of the contract's pitfalls. The code is kept in localStorage, can
// be downloaded and loaded back, and a link can carry it (LINK_LIMIT); code from a link goes into
// the editor only when the student presses a button, and is never put into the page as HTML.
import { LANGUAGES, say } from "../ui/i18n.js";
import { download } from "../ui/download.js";
import { validate } from "../scene/scene.js";
import { shaderDefines } from "../gl/uniforms.js";
import { assemble } from "../gl/shaders.js";
import { GUARD_DECLARATION, GUARD_MARKS, LOOP_LIMIT, LOOP_MARK, TASKS, guardLoops, projectFunction, slot } from "./shader-tasks.js";

export const STORAGE_KEY = "lighting-explorer.shader";
export const LINK_LIMIT = 2000;        // characters of code a link carries (about 2.7 KB of URL)
export const FILE_LIMIT = 16384;       // bytes of a code file loaded back
const DEBOUNCE_MS = 400;
const MARK = "// <student>";           // the line before the student's code in the assembled source
const FILE_HEAD = /^\/\/ lighting-explorer shader: (\w+)\r?\n/;

// The task's name in the page's language.
const TASK_NAME = {
  diffuse: (l) => say(l, "shaderTask.diffuse"), phong: (l) => say(l, "shaderTask.phong"),
  blinn: (l) => say(l, "shaderTask.blinn"), attenuation: (l) => say(l, "shaderTask.attenuation"),
  spot: (l) => say(l, "shaderTask.spot"), sum: (l) => say(l, "shaderTask.sum"),
};
// Each task's starter comments (a line each), in the page's language; the code in them stays GLSL's.
const STARTER_WORDS = {
  diffuse: (l) => say(l, "shaderStart.diffuse"), phong: (l) => say(l, "shaderStart.phong"),
  blinn: (l) => say(l, "shaderStart.blinn"), attenuation: (l) => say(l, "shaderStart.attenuation"),
  spot: (l) => say(l, "shaderStart.spot"), sum: (l) => say(l, "shaderStart.sum"),
};
const starter = (t, l) => t.start(STARTER_WORDS[t.id](l).split("\n"));
// A compiler message, by what it says, in the page's language ({what}: the name it quotes).
const COMPILER_WORDS = [
  [/syntax error/i, (l, a) => say(l, "shaderError.syntax", a)],
  [/undeclared identifier/i, (l, a) => say(l, "shaderError.undeclared", a)],
  [/no matching overloaded function/i, (l, a) => say(l, "shaderError.overload", a)],
  [/cannot convert|wrong operand types|type mismatch|dimension mismatch/i, (l, a) => say(l, "shaderError.types", a)],
  [/return/i, (l, a) => say(l, "shaderError.return", a)],
  [/redefinition/i, (l, a) => say(l, "shaderError.redefinition", a)],
];
// The probe's numbers shown term by term at the worst pixel (per light, then the colour).
const TERM_ROWS = [
  ["NdotL", (l) => say(l, "shaderCheck.ndotl")], ["diffuse", (l) => say(l, "shaderCheck.diffuse")],
  ["specular", (l) => say(l, "shaderCheck.specular")], ["att", (l) => say(l, "shaderCheck.att")],
  ["spot", (l) => say(l, "shaderCheck.spot")],
];

const el = (tag, props = {}, ...children) => {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
};
const fmt = (x) => (Number.isNaN(x) ? "NaN" : x.toFixed(3));
const toBase64 = (text) => btoa(String.fromCharCode(...new TextEncoder().encode(text))).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
const fromBase64 = (s) => new TextDecoder().decode(Uint8Array.from(atob(s.replace(/-/g, "+").replace(/_/g, "/")), (c) => c.charCodeAt(0)));

export function createShaderExercise({ store, frame, meshes, canvas, box }) {
  const lang = () => store.ui.lang;
  const saved = readSaved();
  let task = TASKS.find((t) => t.id === saved.task) || TASKS[0];
  let built = false, timer = null, checks = null, lastCheck = null, lastCompile = { ok: false, errors: [] };
  const ui = {};
  const linked = readLink();

  function readSaved() {
    try { return JSON.parse(localStorage.getItem(STORAGE_KEY)) || { code: {} }; } catch { return { code: {} }; }
  }
  function save() {
    saved.task = task.id;
    saved.code = { ...saved.code, [task.id]: ui.code.value };
    try { localStorage.setItem(STORAGE_KEY, JSON.stringify(saved)); } catch { /* storage full or off: the editor still works */ }
  }
  // ?shader=<task>.<base64url code> in the address: held until the student presses "load".
  function readLink() {
    const raw = new URLSearchParams(location.search).get("shader");
    if (!raw) return null;
    const [id, data] = raw.split(".");
    try {
      const code = fromBase64(data || "");
      return TASKS.some((t) => t.id === id) && code.length <= LINK_LIMIT ? { id, code } : { bad: true };
    } catch { return { bad: true }; }
  }

  function build() {
    built = true;
    ui.task = el("select", { id: "shader-task" });
    for (const t of TASKS) ui.task.append(el("option", { value: t.id }));
    ui.taskLabel = el("label", { htmlFor: "shader-task" });
    ui.intro = el("p", { id: "shader-intro", className: "shader-intro" });
    ui.lines = el("pre", { className: "shader-lines", ariaHidden: "true" });
    ui.code = el("textarea", { id: "shader-code", spellcheck: false, rows: 10, wrap: "off" });
    ui.code.setAttribute("autocapitalize", "off");
    ui.code.setAttribute("autocomplete", "off");
    ui.code.setAttribute("aria-describedby", "shader-compile");
    ui.codeLabel = el("label", { htmlFor: "shader-code", className: "shader-code-label" });
    const editor = el("div", { className: "shader-editor" }, ui.lines, ui.code);
    ui.compile = el("div", { id: "shader-compile", className: "shader-compile", role: "status" });
    ui.check = el("button", { type: "button", id: "shader-check" });
    ui.answer = el("button", { type: "button", id: "shader-answer" });
    ui.reset = el("button", { type: "button", id: "shader-reset" });
    ui.save = el("button", { type: "button", id: "shader-download" });
    ui.file = el("input", { type: "file", id: "shader-file", accept: ".glsl,.txt,text/plain", className: "shader-file" });
    ui.fileLabel = el("label", { htmlFor: "shader-file", className: "shader-file-label" });
    ui.link = el("button", { type: "button", id: "shader-link" });
    ui.linkOut = el("input", { type: "text", id: "shader-link-text", readOnly: true, hidden: true });
    ui.linkBox = el("div", { id: "shader-link-box", className: "shader-linked", hidden: true });
    ui.linkLoad = el("button", { type: "button", id: "shader-link-load" });
    ui.linkNote = el("p", {});
    ui.linkBox.append(ui.linkNote, ui.linkLoad);
    ui.result = el("div", { id: "shader-result", className: "shader-result", role: "status" });
    ui.verdict = el("p", { id: "shader-verdict" });
    ui.hint = el("p", { id: "shader-hint", className: "shader-hint" });
    ui.terms = el("table", { id: "shader-terms", className: "shader-terms" });
    // The difference overlay, over the view: yours | the project's | where they differ.
    ui.images = el("canvas", { id: "shader-diff", className: "shader-diff", width: 3, height: 1 });
    ui.imagesNote = el("p", { id: "shader-diff-note", className: "shader-diff-note" });
    ui.overlayClose = el("button", { type: "button", id: "shader-overlay-close" });
    ui.overlay = el("div", { id: "shader-overlay", className: "shader-overlay", hidden: true }, ui.images, ui.imagesNote, ui.overlayClose);
    canvas.parentElement.append(ui.overlay);
    ui.overlayClose.addEventListener("click", () => { ui.overlay.hidden = true; });
    ui.result.append(ui.verdict, ui.hint, ui.terms);
    ui.given = el("details", { className: "shader-given" });
    ui.givenTitle = el("summary", {});
    ui.givenBefore = el("pre", { id: "shader-given-before", className: "shader-given-code", tabIndex: 0 });
    ui.givenAfter = el("pre", { id: "shader-given-after", className: "shader-given-code", tabIndex: 0 });
    ui.given.append(ui.givenTitle, ui.givenBefore, ui.givenAfter);
    const row = (...c) => el("div", { className: "shader-row" }, ...c);
    box.append(ui.linkBox, row(ui.taskLabel, ui.task), ui.intro, ui.codeLabel, editor, ui.compile,
      row(ui.check, ui.answer, ui.reset), row(ui.save, ui.file, ui.fileLabel, ui.link), ui.linkOut, ui.result, ui.given);

    ui.task.addEventListener("change", () => { save(); choose(ui.task.value); });
    ui.code.addEventListener("input", () => { save(); numberLines(); clearResult(); schedule(); });
    ui.code.addEventListener("scroll", followText);
    new ResizeObserver(followText).observe(ui.code);
    ui.check.addEventListener("click", () => runCheck());
    ui.answer.addEventListener("click", () => setCode(task.answer));
    ui.reset.addEventListener("click", () => setCode(starter(task, lang())));
    ui.save.addEventListener("click", () => download(`shader-${task.id}.glsl`,
      new Blob([`// lighting-explorer shader: ${task.id}\n${ui.code.value}`], { type: "text/plain" })));
    ui.file.addEventListener("change", () => loadFile(ui.file.files[0]));
    ui.link.addEventListener("click", makeLink);
    ui.linkLoad.addEventListener("click", () => {
      if (!linked || linked.bad) return;
      ui.linkBox.hidden = true;
      choose(linked.id, linked.code);
    });
    store.subscribe(["lang"], () => {
      // a starter left as it was speaks the new language (one the student changed stays)
      if (LANGUAGES.some((l) => l !== lang() && ui.code.value === starter(task, l))) setCode(starter(task, lang()));
      else words();
    });
    if (linked) ui.linkBox.hidden = false;
    choose(task.id);
  }

  // The page's words (the language may change while the panel is open).
  function words() {
    const l = lang();
    ui.taskLabel.textContent = say(l, "shaderTask");
    [...ui.task.options].forEach((o) => { o.textContent = TASK_NAME[o.value](l); });
    ui.intro.textContent = say(l, "shaderIntro");
    ui.codeLabel.textContent = say(l, "shaderCode");
    ui.check.textContent = say(l, "shaderCheckButton");
    ui.answer.textContent = say(l, "shaderAnswer");
    ui.reset.textContent = say(l, "shaderReset");
    ui.save.textContent = say(l, "shaderDownload");
    ui.fileLabel.textContent = say(l, "shaderLoad");
    ui.link.textContent = say(l, "shaderLink");
    ui.linkOut.setAttribute("aria-label", say(l, "shaderLink"));
    ui.linkLoad.textContent = say(l, "shaderLinkLoad");
    ui.linkNote.textContent = linked && linked.bad ? say(l, "shaderLinkBad", { limit: LINK_LIMIT }) : say(l, "shaderLinkNote");
    ui.linkLoad.hidden = Boolean(linked && linked.bad);
    ui.givenTitle.textContent = say(l, "shaderGiven");
    showCompile();
    if (lastCheck) showCheck(lastCheck);
  }

  function choose(id, code) {
    task = TASKS.find((t) => t.id === id) || TASKS[0];
    ui.task.value = task.id;
    const [before, after] = slot(frame.renderer.files["lighting.glsl"], task);
    ui.givenBefore.textContent = before.trimEnd() + "\n\n// ▶ " + (task.cut || "") ;
    ui.givenAfter.textContent = after.trimStart();
    setCode(code !== undefined ? code : (saved.code[task.id] ?? starter(task, lang())));
  }

  function setCode(text) {
    ui.code.value = text;
    save();
    numberLines();
    clearResult();
    words();
    compileNow();
  }

  function numberLines(errorLines = new Set(lastCompile.errors.map((e) => e.line))) {
    const n = ui.code.value.split("\n").length;
    ui.lines.textContent = Array.from({ length: n }, (_, i) => `${errorLines.has(i + 1) ? "✗" : " "}${i + 1}`).join("\n");
    followText();
  }

  // The gutter beside the text: as far down as the text (its own bottom padding as tall as the
  // text box's horizontal scroll bar, so the last numbers reach the last lines), at its scroll.
  function followText() {
    const bar = Math.max(0, ui.code.offsetHeight - ui.code.clientHeight);
    ui.lines.style.paddingBottom = `calc(0.3rem + ${bar}px)`;
    ui.lines.scrollTop = ui.code.scrollTop;
  }

  function schedule() {
    clearTimeout(timer);
    timer = setTimeout(compileNow, DEBOUNCE_MS);
  }

  // The shader files with `code` in the task's slot; guarded (to draw): its loops bounded and
  // the colour marked where the guard stopped one.
  function filesWith(code, guarded = false) {
    const files = frame.renderer.files;
    const [before, after] = slot(files["lighting.glsl"], task);
    if (!guarded) return { ...files, "lighting.glsl": `${before}${MARK}\n${code}\n${after}` };
    const marked = Object.fromEntries(Object.entries(GUARD_MARKS).map(([f, [from, to]]) => [f, files[f].replace(from, to)]));
    return { ...files, ...marked, "lighting.glsl": `${before}${GUARD_DECLARATION}${MARK}\n${guardLoops(code)}\n${after}` };
  }
  // The #defines the student's code is drawn with (the sum gets the interpolated normal as it comes).
  const taskDefines = () => (task.unnormalized ? ["PITFALL_UNNORMALIZED"] : []);

  // Compile both stages of the student's shader; the errors on the student's own lines.
  function compileCode(code, shading = []) {
    const gl = frame.renderer.gl;
    const files = filesWith(code);
    const count = code.split("\n").length;
    const errors = [];
    for (const [stage, type] of [["shade.frag", gl.FRAGMENT_SHADER], ["shade.vert", gl.VERTEX_SHADER]]) {
      const source = assemble(files, stage, [...shading, ...taskDefines()]);
      const first = source.split("\n").indexOf(MARK) + 2;         // the assembled line of the student's line 1
      const shader = gl.createShader(type);
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
        for (const line of (gl.getShaderInfoLog(shader) || "").split("\n")) {
          const m = line.match(/^\s*ERROR:\s*\d+:(\d+):\s*(.*)$/);
          if (!m) continue;
          const at = Number(m[1]) - first + 1;
          errors.push({ line: at >= 1 && at <= count ? at : null, text: m[2].trim() });
        }
        if (!errors.length) errors.push({ line: null, text: (gl.getShaderInfoLog(shader) || "").trim() });
      }
      gl.deleteShader(shader);
      if (errors.length) break;
    }
    return { ok: errors.length === 0, errors };
  }

  function compileNow() {
    clearTimeout(timer);
    lastCompile = compileCode(ui.code.value);
    numberLines();
    showCompile();
  }

  function showCompile() {
    const l = lang();
    ui.compile.replaceChildren();
    ui.compile.classList.toggle("bad", !lastCompile.ok);
    if (lastCompile.ok) { ui.compile.textContent = say(l, "shaderCompiles"); return; }
    const list = el("ul", { id: "shader-errors" });
    const seen = new Set();
    for (const e of lastCompile.errors) {
      const what = (e.text.match(/'([^']*)'/) || [, ""])[1];
      const known = COMPILER_WORDS.find(([re]) => re.test(e.text));
      const sentence = known ? known[1](l, { what }) : say(l, "shaderError.other");
      const where = e.line ? say(l, "shaderError.line", { line: e.line }) : say(l, "shaderError.outside");
      const text = `${where}: ${sentence} (${e.text})`;
      if (seen.has(text)) continue;
      seen.add(text);
      list.append(el("li", { textContent: text }));
    }
    ui.compile.append(list);
  }

  function clearResult() {
    lastCheck = null;
    ui.result.hidden = true;
    ui.overlay.hidden = true;
  }

  // The check scenes, validated, once.
  async function checkScenes() {
    if (checks) return checks;
    const spec = await fetch("data/shader-checks.json").then((r) => r.json());
    const scenes = await Promise.all(spec.scenes.map(async (s) => ({
      name: s.name, scene: validate(s.scene || await fetch(s.file).then((r) => r.json()), store.ctx).scene })));
    checks = { size: spec.size, scenes };
    return checks;
  }

  // A renderer that draws with `files` into a size x size float target (the page's renderer, its
  // context and meshes, with other shader files and its own programs).
  function studentRenderer(files, size) {
    const r = Object.create(frame.renderer);
    r.files = files;
    r.programs = new Map();
    r.canvas = { width: size, height: size };
    return r;
  }
  function dropPrograms(r) {
    for (const p of r.programs.values()) r.gl.deleteProgram(p.program);
  }

  // Draw every check scene with `code` in the slot (or the project's own function): float RGBA images.
  function drawAll(code, list, size, defines, fbo) {
    const r = studentRenderer(filesWith(code, true), size);
    const gl = r.gl;
    const images = [];
    try {
      for (const { scene } of list) {
        const key = meshes.ensure(r, scene);
        gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
        r.draw(scene, key, [0, 0, size, size], { defines: [...shaderDefines(scene, false), ...defines], background: [0, 0, 0] });
        const out = new Float32Array(size * size * 4);
        gl.readPixels(0, 0, size, size, gl.RGBA, gl.FLOAT, out);
        images.push(out);
        if (gl.isContextLost()) break;
      }
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    return { images, renderer: r };
  }

  // The 8-bit value the page would show of one channel: NaN stays NaN.
  const byte = (v) => (Number.isNaN(v) ? NaN : Math.round(255 * Math.min(Math.max(v, 0), 1)));
  // Per pixel, the largest difference of the RGB channels in 1/255 (a NaN against a number: 255);
  // nan: the pixels where yours is NaN and the reference's a number (a NaN in both is no difference).
  function difference(a, b) {
    const n = a.length / 4, diff = new Float32Array(n);
    const nan = [];
    for (let p = 0; p < n; p++) {
      let d = 0, mineOnly = false;
      for (let c = 0; c < 3; c++) {
        const x = byte(a[4 * p + c]), y = byte(b[4 * p + c]);
        if (Number.isNaN(x) && Number.isNaN(y)) continue;
        if (Number.isNaN(x)) mineOnly = true;
        d = Math.max(d, Number.isNaN(x) || Number.isNaN(y) ? 255 : Math.abs(x - y));
      }
      diff[p] = d;
      if (mineOnly) nan.push(p);
    }
    return { diff, nan };
  }
  const same = (as, bs) => as.length === bs.length && as.every((a, i) => difference(a, bs[i]).diff.every((d) => d <= 1));

  async function runCheck() {
    compileNow();
    const l = lang();
    lastCheck = null;
    ui.result.hidden = false;
    ui.result.dataset.verdict = "";
    ui.hint.textContent = "";
    ui.terms.replaceChildren();
    ui.overlay.hidden = true;
    if (!lastCompile.ok) { show({ verdict: "compile" }); return; }
    ui.verdict.textContent = say(l, "shaderChecking");
    let result;
    try {
      const { size, scenes } = await checkScenes();
      const list = scenes.map((s) => (task.model ? { ...s, scene: { ...s.scene, specular_model: task.model } } : s));
      result = checkWith(list, size);
    } catch (e) {
      result = { verdict: frame.renderer.gl.isContextLost() ? "lost" : "error", error: String(e && e.message || e) };
    }
    frame.request();
    show(result);
  }

  function checkWith(list, size) {
    const gl = frame.renderer.gl;
    if (!frame.renderer.floatTargets) return { verdict: "error", error: "EXT_color_buffer_float" };
    const target = frame.renderer.floatTarget(size, size);
    const made = [];
    const draw = (code, defines) => { const d = drawAll(code, list, size, defines, target.fbo); made.push(d.renderer); return d; };
    try {
      const mine = draw(ui.code.value, taskDefines());
      if (gl.isContextLost()) return { verdict: "lost" };
      const stopped = mine.images.findIndex((img) => img.some((v) => v <= LOOP_MARK / 2));
      if (stopped >= 0) return { verdict: "loop", sceneIndex: stopped };
      const ref = draw(projectFunction(frame.renderer.files["lighting.glsl"], task), []);
      let worst = { d: -1 };
      const diffs = ref.images.map((img, s) => difference(mine.images[s], img));
      diffs.forEach(({ diff }, s) => diff.forEach((d, p) => { if (d > worst.d) worst = { d, s, p, diff }; }));
      const nan = diffs.some((x) => x.nan.length > 0);
      if (worst.d <= 1 && !nan) return { verdict: "pass" };
      if (nan) worst = nanPixel(list, size, diffs, mine) || worst;
      let pitfall = null;
      for (const [key, text] of Object.entries(task.pitfalls)) {
        const it = draw(text, taskDefines());
        if (!same(it.images, ref.images) && same(it.images, mine.images)) { pitfall = key; break; }
      }
      // The worst pixel (or the NaN named), y from the top (readPixels gives the bottom row first).
      const px = worst.p % size, py = size - 1 - Math.floor(worst.p / size);
      const { scene } = list[worst.s];
      const key = meshes.ensure(frame.renderer, scene);
      const probes = [worst.probe || mine.renderer.probe(scene, key, size, size, px, py, taskDefines()),
        ref.renderer.probe(scene, key, size, size, px, py, [])];
      // Lit per vertex, the picture's colour is the vertices' interpolated, not the probe's (at the pixel).
      const atVertex = scene.shading === "vertex";
      const drawn = atVertex ? [mine.images[worst.s], ref.images[worst.s]].map((img) => Array.from(img.slice(4 * worst.p, 4 * worst.p + 3))) : null;
      return { verdict: nan ? "nan" : "miss", worst: worst.d, scene: list[worst.s].name, sceneIndex: worst.s, px, py, size,
        images: [mine.images[worst.s], ref.images[worst.s]], diff: worst.diff, pitfall, probes, atVertex, drawn };
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (!gl.isContextLost()) { target.free(); made.forEach(dropPrograms); }
    }
  }

  // The NaN to name: a pixel where yours is NaN and the reference's a number, and where the probe
  // (the equation at that pixel) shows the NaN too. Scenes lit per pixel first: there the probe
  // computes what drew the pixel; lit per vertex, the NaN comes from a vertex and may not be at the pixel.
  const PROBES_PER_SCENE = 8;
  function nanPixel(list, size, diffs, mine) {
    const perVertex = (s) => (list[s].scene.shading === "vertex" ? 1 : 0);
    const order = diffs.map((_, s) => s).filter((s) => diffs[s].nan.length > 0).sort((a, b) => perVertex(a) - perVertex(b));
    if (!order.length) return null;
    const hasNaN = (pr) => pr && (pr.colour.some(Number.isNaN) || pr.lights.some((t) => TERM_ROWS.some(([k]) => Number.isNaN(t[k]))));
    for (const s of order) {
      const { nan } = diffs[s], { scene } = list[s];
      const key = meshes.ensure(frame.renderer, scene);
      for (let k = 0; k < Math.min(PROBES_PER_SCENE, nan.length); k++) {
        const p = nan[Math.floor((k * nan.length) / Math.min(PROBES_PER_SCENE, nan.length))];
        const probe = mine.renderer.probe(scene, key, size, size, p % size, size - 1 - Math.floor(p / size), taskDefines());
        if (hasNaN(probe)) return { d: diffs[s].diff[p], s, p, diff: diffs[s].diff, probe };
      }
    }
    const s = order[0];
    return { d: diffs[s].diff[diffs[s].nan[0]], s, p: diffs[s].nan[0], diff: diffs[s].diff };
  }

  function show(result) {
    lastCheck = result;
    showCheck(result);
  }

  function showCheck(r) {
    const l = lang();
    ui.result.hidden = false;
    ui.result.dataset.verdict = r.verdict;
    const verdicts = {
      pass: () => say(l, "shaderCheck.pass"),
      compile: () => say(l, "shaderCheck.compile"),
      lost: () => say(l, "shaderCheck.lost"),
      loop: () => say(l, "shaderCheck.loop", { scene: r.sceneIndex + 1, limit: LOOP_LIMIT }),
      error: () => say(l, "shaderCheck.error", { error: r.error }),
      nan: () => (r.atVertex ? say(l, "shaderCheck.nanVertex", { scene: r.sceneIndex + 1, x: r.px, y: r.py })
        : say(l, "shaderCheck.nan", { scene: r.sceneIndex + 1, x: r.px, y: r.py })),
      miss: () => say(l, "shaderCheck.miss", { worst: r.worst, scene: r.sceneIndex + 1, x: r.px, y: r.py }),
    };
    ui.verdict.textContent = verdicts[r.verdict]();
    ui.hint.textContent = r.pitfall ? say(l, "shaderCheck.pitfall", { name: say(l, `pitfall.${r.pitfall}`) }) + " " + say(l, `pitfallExplain.${r.pitfall}`) : "";
    ui.hint.dataset.pitfall = r.pitfall || "";
    ui.terms.replaceChildren();
    ui.overlay.hidden = !r.images;
    ui.overlayClose.textContent = say(l, "shaderOverlayClose");
    if (!r.images) return;
    drawImages(r);
    ui.imagesNote.textContent = `${say(l, "shaderCheck.where", { scene: r.sceneIndex + 1, worst: r.worst })} ${say(l, "shaderCheck.images")}`;
    const [mine, ref] = r.probes;
    if (!mine || !ref) return;
    ui.terms.append(el("caption", { textContent: say(l, "shaderCheck.terms", { x: r.px, y: r.py }) }),
      el("tr", {}, el("th", { scope: "col", textContent: "" }), el("th", { scope: "col", textContent: say(l, "shaderCheck.yours") }),
        el("th", { scope: "col", textContent: say(l, "shaderCheck.reference") })));
    let told = false;
    ref.lights.forEach((light, i) => {
      for (const [k, name] of TERM_ROWS) {
        const a = mine.lights[i][k], b = light[k];
        const off = Number.isNaN(a) !== Number.isNaN(b) || Math.abs(a - b) > 1e-3;
        const tr = el("tr", { className: off ? "off" : "" }, el("th", { scope: "row", textContent: `${name(l)} (${i + 1})` }),
          el("td", { textContent: fmt(a) }), el("td", { textContent: fmt(b) }));
        ui.terms.append(tr);
        if (off && !told && k !== "NdotL") {
          told = true;
          if (!r.pitfall) ui.hint.textContent = say(l, "shaderCheck.term", { term: name(l), yours: fmt(a), reference: fmt(b), ndotl: fmt(light.NdotL) });
        }
      }
    });
    const colour = (c) => c.map(fmt).join(", ");
    ui.terms.append(el("tr", { className: "off" }, el("th", { scope: "row", textContent: say(l, "shaderCheck.colour") }),
      el("td", { textContent: colour(mine.colour) }), el("td", { textContent: colour(ref.colour) })));
    if (r.drawn) ui.terms.append(el("tr", { className: "off" }, el("th", { scope: "row", textContent: say(l, "shaderCheck.drawn") }),
      el("td", { textContent: colour(r.drawn[0]) }), el("td", { textContent: colour(r.drawn[1]) })));
    if (!told && !r.pitfall && !r.atVertex) ui.hint.textContent = say(l, "shaderCheck.colourOnly");
  }

  // Yours | the project's | where they differ (black: within 1/255; red, brighter the larger, to 32/255).
  function drawImages(r) {
    const n = r.size, c = ui.images;
    c.width = 3 * n;
    c.height = n;
    const g = c.getContext("2d");
    const img = g.createImageData(3 * n, n);
    for (let y = 0; y < n; y++) {
      for (let x = 0; x < n; x++) {
        const src = (n - 1 - y) * n + x;        // the float images' rows run bottom first
        for (let k = 0; k < 2; k++) {
          const o = 4 * (y * 3 * n + k * n + x);
          for (let ch = 0; ch < 3; ch++) { const v = byte(r.images[k][4 * src + ch]); img.data[o + ch] = Number.isNaN(v) ? 255 * (ch !== 1) : v; }
          img.data[o + 3] = 255;
        }
        const d = r.diff[src], o = 4 * (y * 3 * n + 2 * n + x);
        img.data[o] = d <= 1 ? 0 : Math.min(255, 80 + (175 * d) / 32);
        img.data[o + 1] = d <= 1 ? 0 : 0;
        img.data[o + 2] = d <= 1 ? 0 : 0;
        img.data[o + 3] = 255;
      }
    }
    const o = 4 * (r.py * 3 * n + 2 * n + r.px);       // the worst pixel, in white
    img.data.set([255, 255, 255, 255], o);
    g.putImageData(img, 0, 0);
    c.setAttribute("role", "img");
    c.setAttribute("aria-label", say(lang(), "shaderCheck.images"));
  }

  function makeLink() {
    const l = lang();
    const code = ui.code.value;
    ui.linkOut.hidden = false;
    if (code.length > LINK_LIMIT) { ui.linkOut.value = say(l, "shaderLinkTooLong", { limit: LINK_LIMIT, length: code.length }); return; }
    const url = new URL(location.href);
    url.searchParams.set("shader", `${task.id}.${toBase64(code)}`);
    ui.linkOut.value = url.href;
    ui.linkOut.select();
  }

  async function loadFile(file) {
    const l = lang();
    ui.file.value = "";
    if (!file) return;
    if (file.size > FILE_LIMIT) { ui.compile.textContent = say(l, "shaderFileTooLarge", { limit: FILE_LIMIT }); return; }
    const text = await file.text();
    const head = text.match(FILE_HEAD);
    const id = head && TASKS.some((t) => t.id === head[1]) ? head[1] : task.id;
    save();
    choose(id, head ? text.slice(head[0].length) : text);
  }

  return {
    open() { if (!built) build(); else compileNow(); },
    close() { clearTimeout(timer); if (built) ui.overlay.hidden = true; },
    get task() { return task.id; },
    get compiled() { return lastCompile; },
    get result() { return lastCheck && { verdict: lastCheck.verdict, pitfall: lastCheck.pitfall || null, worst: lastCheck.worst }; },
    tasks: TASKS.map((t) => t.id),
    answer: (id) => TASKS.find((t) => t.id === id).answer,
    pitfalls: (id) => ({ ...TASKS.find((t) => t.id === id).pitfalls }),
    LINK_LIMIT,
  };
}
