// exercises/compute.js: "compute it, as an exam asks" (issue 19 §3). The seed (setting `seed`,
// exercises/random.js) and the try of it (setting `try`: "new pixel" is the next) make a sphere, one light and a material with numbers a hand can use, and
// picks a pixel of the sphere; the probe (panels/probe.js) reads the shader's own numbers there.
// The page shows N, L, V (3 decimals), the light and the material, and hides the result (the
// probe's panel is hidden while this is open: style.css); the student types, step by step,
// N·L, the diffuse term I_d k_d max(N·L, 0), the specular term I_s k_s max(R·V, 0)^n (Phong) or
// I_s k_s max(N·H, 0)^n (Blinn-Phong), then the 8-bit colour round(255 min(sum, 1)).
// Each answer is computed from the shown numbers (float64: what a hand gets from them) and held to
// it within tolerances() below (the shown N, L, V are the shader's own, rounded); a wrong one that is one of the lecture's
// mistakes (the max forgotten, R instead of H, the exponent, the ambient, the 255, the clamp)
// gets that step named. Built with the DOM: nothing is inserted as HTML.
import { say, valueWords } from "../ui/i18n.js";
import { clone } from "../core/values.js";
import { validate } from "../scene/scene.js";
import { CONTRACT } from "../scene/contract.js";
import { seeded, streamSeed } from "./random.js";

const MML = "http://www.w3.org/1998/Math/MathML";
const SHOWN = 0.0005;    // a shown vector's component, rounded to 3 decimals: off by at most this
const CARRIED = 0.0005;  // a number carried along the way with 3 decimals
const TYPED = 0.005;     // an answer typed with 2 decimals
const SHININESS = [1, 2, 4, 5, 8, 10, 16, 20, 32];
const STEPS = ["ndotl", "diffuse", "specular", "colour"];
const RGB = ["R", "G", "B"];
// the light types without a cone (contract.light_fields: the cutoff is a spot's alone)
const NO_CONE = CONTRACT.light_types.filter((t) => !CONTRACT.light_fields.applies_to.cutoff.includes(t));

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const l1 = (a) => Math.abs(a[0]) + Math.abs(a[1]) + Math.abs(a[2]);
const round3 = (x) => Math.round(x * 1000) / 1000 || 0;
const fmt = (x) => String(round3(x));
const fmtVec = (v) => `(${v.map(fmt).join(", ")})`;
const times = (a, b) => a.map((x, i) => x * b[i]);

// The exercise's scene from the seed: a sphere, one directional or point light from the viewer's
// side (a point light with c1 = 1, c2 = c3 = 0: att = 1), tenths everywhere, n a small integer.
function exerciseScene(r, ctx) {
  const tenth = (lo, hi) => r.integer(lo, hi) / 10;
  const grey = (v) => [v, v, v];
  const specular_model = r.pick(CONTRACT.specular_models);
  const type = r.pick(NO_CONE);
  const from = [r.integer(-4, 4), r.integer(-3, 4), r.integer(2, 4)];   // where the light is, or comes from
  const light = { type, ambient: grey(tenth(2, 4)), diffuse: grey(tenth(7, 10)), specular: grey(1), attenuation: [1, 0, 0] };
  if (CONTRACT.light_fields.applies_to.position.includes(type)) light.position = from; else light.direction = from.map((c) => -c);
  const material = { ambient: [tenth(1, 4), tenth(1, 4), tenth(1, 4)], diffuse: [tenth(2, 9), tenth(2, 9), tenth(2, 9)],
    specular: grey(tenth(3, 9)), shininess: r.pick(SHININESS), emission: [0, 0, 0] };
  const raw = { mesh: { shape: "sphere" }, material, lights: [light], global_ambient: [0, 0, 0], shading: "fragment", specular_model };
  return validate(raw, ctx).scene;
}

// N·L on the unit sphere at pixel p of a w x h view (the exercise's camera: eye, target, fov_y),
// null where the pixel's ray misses the sphere: where the exercise looks for its pixel.
function sphereNdotL(scene, [px, py], w, h) {
  const { eye, target, up, fov_y: fov } = scene.camera;
  const norm = (v) => { const l = Math.hypot(...v); return v.map((c) => c / l); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const f = norm(target.map((c, i) => c - eye[i])), s = norm(cross(f, up)), u = cross(s, f);
  const t = Math.tan((fov * Math.PI) / 360);
  const x = ((2 * (px + 0.5)) / w - 1) * t * (w / h), y = (1 - (2 * (py + 0.5)) / h) * t;
  const d = norm(f.map((c, i) => c + x * s[i] + y * u[i]));
  const b = dot(eye, d), c = dot(eye, eye) - 1, disc = b * b - c;          // |eye + t d| = 1
  if (disc <= 0) return null;
  const P = eye.map((e, i) => e + (-b - Math.sqrt(disc)) * d[i]);          // N = P on the unit sphere
  const light = scene.lights[0];
  const L = light.type === "directional" ? norm(light.direction.map((c) => -c)) : norm(light.position.map((c, i) => c - P[i]));
  return dot(P, L);
}

// What a hand computes from the shown numbers (float64), with the lecture's mistakes beside it.
// shown: {N, L, V} rounded; scene: the exercise's. Returns the values and the mistaken ones.
function byHand({ N, L, V }, scene) {
  const m = scene.material, light = scene.lights[0], n = m.shininess;
  const NL = dot(N, L), NV = dot(N, V);
  const R = N.map((c, i) => 2 * NL * c - L[i]);                          // R = 2(N·L)N − L
  const LV = L.map((c, i) => c + V[i]), lengthLV = Math.hypot(...LV);
  const H = LV.map((c) => c / lengthLV);                                  // H = (L + V) / |L + V|
  const RV = dot(R, V), NH = dot(N, H);
  const phong = scene.specular_model === "phong";
  const D = phong ? RV : NH, other = phong ? NH : RV;
  const raise = (x) => (n === 0 ? 1 : Math.max(x, 0) ** n);               // max(x, 0)^n
  const gate = (x) => (NL > 0 ? x : 0);                                   // no highlight on the unlit side
  const Id = times(light.diffuse, m.diffuse), Is = times(light.specular, m.specular);
  const ambient = times(light.ambient, m.ambient).map((c, i) => c + scene.global_ambient[i] * m.ambient[i]);
  const diffuse = Id.map((c) => c * Math.max(NL, 0));
  const specular = Is.map((c) => c * gate(raise(D)));
  const sum = (...terms) => [0, 1, 2].map((i) => terms.reduce((s, t) => s + t[i], m.emission[i]));
  const eight = (v) => v.map((c) => Math.round(255 * Math.min(Math.max(c, 0), 1)));
  const total = sum(ambient, diffuse, specular);
  return { NL, NV, R, H, LV: lengthLV, D, n, phong, Id, Is, raise, diffuse, specular, total, eight: eight(total),
    mistakes: {
      ndotl: { lReversed: -NL, nv: NV },
      diffuse: { noMax: NL < 0 ? Id.map((c) => c * NL) : null, noCos: Id },
      specular: { [phong ? "hInsteadOfR" : "rInsteadOfH"]: Is.map((c) => c * gate(raise(other))),
        noExponent: n !== 1 ? Is.map((c) => c * gate(Math.max(D, 0))) : null},
      colour: { noAmbient: eight(sum(diffuse, specular)), no255: total.map((c) => Math.min(Math.max(c, 0), 1)),
        noClamp: total.some((c) => c > 1) ? total.map((c) => Math.round(255 * c)) : null },
    } };
}

// How far a hand calculation from the shown numbers can land from the shader's, per step:
// N·L from 3-decimal N and L: |ΔN·L| ≤ 0.0005 (|N|₁ + |L|₁), carried with 3 decimals (+0.0005);
// the diffuse term is I_d k_d times that; the specular dot (R·V or N·H) by the same bounds through
// R = 2(N·L)N − L or H = (L + V)/|L + V|, then through x^n at the dot (its slope: n x^(n−1));
// each answer typed with 2 decimals (+0.005); the 8-bit colour: 255 times the three terms' bounds
// with each term typed at 2 decimals, +1 for the rounding to an integer.
function tolerances({ N, L, V }, hand) {
  const dNL = SHOWN * (l1(N) + l1(L)) + CARRIED;
  const dR = N.map((c) => 2 * dNL * Math.abs(c) + 2 * Math.abs(hand.NL) * SHOWN + SHOWN + CARRIED);
  const dPhong = dot(dR, V.map(Math.abs)) + SHOWN * l1(hand.R) + CARRIED;        // R·V
  const dH = (4 * SHOWN * Math.sqrt(3)) / Math.max(hand.LV, 1e-3) + CARRIED;      // each component of H
  const dBlinn = dH * l1(N) + SHOWN * l1(hand.H) + CARRIED;                      // N·H
  const dD = hand.phong ? dPhong : dBlinn;
  const f = (x) => (hand.NL > 0 ? hand.raise(x) : 0);
  const spread = Math.max(Math.abs(f(hand.D + dD) - f(hand.D)), Math.abs(f(hand.D) - f(hand.D - dD)));
  const diffuse = hand.Id.map((c) => c * dNL);
  const specular = hand.Is.map((c) => c * spread);
  return { ndotl: dNL + TYPED, diffuse: diffuse.map((c) => c + TYPED), specular: specular.map((c) => c + TYPED),
    colour: diffuse.map((c, i) => 255 * (c + specular[i] + 3 * TYPED) + 1) };
}

// A typed number: "0.42", "0,42" (the Italian comma), "-0.3", "−0.3"; null if it is not one.
export function readNumber(text) {
  const t = text.trim().replace("−", "-");
  if (!/^[-+]?(\d+([.,]\d*)?|[.,]\d+)$/.test(t)) return null;
  return Number(t.replace(",", "."));
}

const within = (typed, want, tol) => want !== null && typed.every((x, i) => Math.abs(x - [want].flat()[i]) <= [tol].flat()[i]);

// MathML helpers: a symbol with a subscript, an operator, a number; a line of them.
function m(tag, ...children) {
  const e = document.createElementNS(MML, tag);
  for (const c of children) e.append(typeof c === "string" ? document.createTextNode(c) : c);
  return e;
}
const mi = (s) => m("mi", s), mo = (s) => m("mo", s), mn = (s) => m("mn", s);
const sym = (a, b) => m("msub", mi(a), mi(b));
const math = (...c) => m("math", m("mrow", ...c));

// rooms: {store, frame, probe, canvas, box} (exercises/exercises.js).
export function createCompute({ store, frame, probe, canvas, box }) {
  let ex = null;          // the exercise now: {seed, try, scene, pixel, shown, answers, hand, tol}
  let saved = null;       // the student's scene, given back on close
  let isOpen = false;
  const verdicts = {};    // step -> {verdict, mistake}
  const words = (key, args) => say(store.ui.lang, key, args);

  // A new exercise from the seed's try: its scene loaded and drawn, then a pixel of the sphere probed.
  function make() {
    const seed = store.ui.seed, tried = store.ui.try;
    const r = seeded(streamSeed(seed, "compute", tried));   // compute's own sequence of the lecturer's seed
    const scene = exerciseScene(r, store.ctx);
    store.set({ view: "single", pitfall: "" });
    store.loadScene(scene);
    frame.drawNow();
    const w = canvas.width, h = canvas.height;
    // one try in three at a pixel where the light is behind the surface (N·L < 0), as an exam asks
    // too; the sphere's own N·L at a pixel (its ray hits the unit sphere at P, N = P) picks it
    const behind = r.next() < 1 / 3;
    // the probe's numbers at p, or null where it finds no surface: the round sphere's outline
    // lies just outside its triangles', so a pixel there is hit by the ray and not by the mesh
    const probed = (p) => { probe.probeAt(p[0], p[1]); return store.probe && store.probe.values.lights.length ? store.probe.values : null; };
    let found = null, pixel = null, first = null;
    for (let k = 0; k < 60 && !pixel; k++) {
      const p = [r.integer(0, w - 1), r.integer(0, h - 1)];
      const NL = sphereNdotL(scene, p, w, h);
      const wanted = NL !== null && (behind ? NL < -0.15 : NL > 0.15);
      if (NL === null || (!wanted && first)) continue;
      const values = probed(p);
      if (!values) continue;
      if (!first) first = { p, values };
      if (wanted) { pixel = p; found = values; }
    }
    if (!pixel && first) { pixel = first.p; found = probed(pixel); }   // the probe shows the pixel taken
    if (!found) { ex = null; return; }
    const light = found.lights[0];
    const shown = { N: found.N.map(round3), L: light.L.map(round3), V: found.V.map(round3) };
    const hand = byHand(shown, scene);
    // the answers are computed from the numbers shown (float64), so a hand that uses them gets them
    ex = { seed, try: tried, scene, pixel, shown, hand, tol: tolerances(shown, hand),
      answers: { ndotl: hand.NL, diffuse: hand.diffuse, specular: hand.specular, colour: hand.eight } };
    for (const s of STEPS) delete verdicts[s];
  }

  // Check one step's typed numbers: {verdict: "right" | "wrong" | "malformed", mistake}.
  function check(step, typed) {
    if (typed.some((x) => x === null)) return { verdict: "malformed", mistake: null };
    if (within(typed, ex.answers[step], ex.tol[step])) return { verdict: "right", mistake: null };
    for (const [name, value] of Object.entries(ex.hand.mistakes[step])) {
      const tol = name === "no255" ? ex.tol.colour.map((t) => t / 255) : ex.tol[step];
      if (value !== null && within(typed, value, tol)) return { verdict: "wrong", mistake: name };
    }
    return { verdict: "wrong", mistake: null };
  }

  // The words of a step's verdict.
  function verdictText(step, { verdict, mistake }) {
    if (verdict === "malformed") return words("compute.malformed");
    if (verdict === "right") {
      const a = ex.answers[step];
      return words("compute.right", { value: step === "ndotl" ? fmt(a) : step === "colour" ? `(${a.join(", ")})` : fmtVec(a) });
    }
    const at = words("compute.at", { n: STEPS.indexOf(step) + 1 });
    const MISTAKE = {
      lReversed: () => words("compute.mistake.lReversed"), nv: () => words("compute.mistake.nv"),
      noMax: () => words("compute.mistake.noMax"), noCos: () => words("compute.mistake.noCos"),
      rInsteadOfH: () => words("compute.mistake.rInsteadOfH"), hInsteadOfR: () => words("compute.mistake.hInsteadOfR"),
      noExponent: () => words("compute.mistake.noExponent", { n: fmt(ex.hand.n) }),
      noAmbient: () => words("compute.mistake.noAmbient"), no255: () => words("compute.mistake.no255"),
      noClamp: () => words("compute.mistake.noClamp"),
    };
    const HINT = { ndotl: () => words("compute.hint.ndotl"), diffuse: () => words("compute.hint.diffuse"),
      specular: () => words("compute.hint.specular"), colour: () => words("compute.hint.colour") };
    return `${at} ${mistake ? MISTAKE[mistake]() : `${words("compute.wrong")} ${HINT[step]()}`}`;
  }

  const el = (tag, props = {}, ...children) => {
    const e = document.createElement(tag);
    Object.assign(e, props);
    e.append(...children);
    return e;
  };

  // The given numbers, as lines of symbols.
  function givens() {
    const { scene, shown, pixel } = ex, light = scene.lights[0], mat = scene.material;
    const vec = (v) => mn(fmtVec(v));
    // a line of "symbol = value" pieces, each its own <math>: a narrow column wraps between them
    const line = (...pieces) => el("p", { className: "compute-line" }, ...pieces.map(([a, b, v]) => math(b ? sym(a, b) : mi(a), mo("="), v)));
    const lines = [
      el("p", {}, words("compute.model", { model: valueWords(store.ui.lang, "specular_model", scene.specular_model), x: pixel[0], y: pixel[1] })),
      el("p", {}, words("compute.vectors")),
      line(["N", "", vec(shown.N)], ["L", "", vec(shown.L)], ["V", "", vec(shown.V)]),
      el("p", {}, light.position && CONTRACT.light_fields.applies_to.position.includes(light.type) ? words("compute.point", { p: fmtVec(light.position) }) : words("compute.directional", { d: fmtVec(light.direction) })),
      line(["I", "a", vec(light.ambient)], ["I", "d", vec(light.diffuse)], ["I", "s", vec(light.specular)]),
      line(["k", "a", vec(mat.ambient)], ["k", "d", vec(mat.diffuse)], ["k", "s", vec(mat.specular)], ["n", "", mn(fmt(mat.shininess))]),
      line(["k", "e", vec(mat.emission)], ["I", "ga", vec(scene.global_ambient)]),
    ];
    return el("div", { className: "compute-given" }, el("h3", {}, words("compute.given")), ...lines);
  }

  // One step's form: its inputs (one, or R, G, B), Check, and its verdict line.
  function stepForm(step, index) {
    const model = valueWords(store.ui.lang, "specular_model", ex.scene.specular_model);
    const LEGEND = { ndotl: () => words("compute.step.ndotl"), diffuse: () => words("compute.step.diffuse"),
      specular: () => words("compute.step.specular", { model }), colour: () => words("compute.step.colour") };
    const legendText = LEGEND[step]();
    const names = step === "ndotl" ? ["N·L"] : RGB;
    const inputs = names.map((name, i) => el("input", { id: `compute-${step}-${i}`, type: "text", inputMode: "decimal", autocomplete: "off", spellcheck: false, size: 6 }));
    const fields = inputs.map((input, i) => el("span", { className: "compute-field" }, el("label", { htmlFor: input.id }, names[i]), input));
    const button = el("button", { type: "submit", id: `compute-check-${step}` }, words("compute.check"));
    const verdict = el("p", { id: `compute-verdict-${step}`, className: "compute-verdict" });
    verdict.setAttribute("role", "status");
    const form = el("form", { id: `compute-step-${step}`, className: "compute-step" },
      el("fieldset", {}, el("legend", {}, `${index + 1}. ${legendText}`), ...fields, button), verdict);
    const show = () => {
      const v = verdicts[step];
      verdict.textContent = v ? verdictText(step, v) : "";
      verdict.dataset.verdict = v ? v.verdict : "";
      verdict.dataset.mistake = v && v.mistake ? v.mistake : "";
      inputs.forEach((input) => input.removeAttribute("aria-invalid"));
      if (v && v.verdict === "malformed") inputs.forEach((input) => { if (readNumber(input.value) === null) input.setAttribute("aria-invalid", "true"); });
    };
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      verdicts[step] = check(step, inputs.map((input) => readNumber(input.value)));
      show();
      const bad = inputs.find((input) => input.hasAttribute("aria-invalid"));
      if (bad) bad.focus();
    });
    show();
    return form;
  }

  // The room's words and numbers, drawn anew (the typed values kept: a change of language).
  function render() {
    const typed = Object.fromEntries([...box.querySelectorAll("input")].map((i) => [i.id, i.value]));
    if (!ex) { box.replaceChildren(el("p", {}, words("compute.noPixel"))); return; }
    const newButton = el("button", { type: "button", id: "compute-new" }, words("compute.new"));
    // the next try of the same seed: the seed (and the match's targets and score under it) stays
    newButton.addEventListener("click", () => { focusFirst = true; store.set({ try: (store.ui.try + 1) % 1000000 }); });
    const showButton = el("button", { type: "button", id: "compute-show" }, words("compute.show"));
    const solution = el("p", { id: "compute-solution", hidden: true });
    solution.setAttribute("aria-live", "polite");
    showButton.addEventListener("click", () => {
      const a = ex.answers;
      solution.textContent = words("compute.solution", { ndotl: fmt(a.ndotl), diffuse: fmtVec(a.diffuse), specular: fmtVec(a.specular), colour: `(${a.colour.join(", ")})` });
      solution.hidden = false;
    });
    box.replaceChildren(el("p", { className: "note" }, words("compute.intro")), givens(), ...STEPS.map(stepForm),
      el("div", { className: "compute-actions" }, newButton, showButton), solution);
    for (const [id, value] of Object.entries(typed)) { const i = box.querySelector(`#${id}`); if (i) i.value = value; }
  }

  let focusFirst = false;  // a new pixel by its button: the keyboard goes on at the first box
  function fresh() {
    if (!isOpen) return;
    if (!ex || ex.seed !== store.ui.seed || ex.try !== store.ui.try) { make(); box.replaceChildren(); }
    render();
    const first = box.querySelector("#compute-ndotl-0");
    if (focusFirst && first) first.focus();
    focusFirst = false;
  }
  store.subscribe(["seed", "try"], fresh);
  store.subscribe(["lang"], () => { if (isOpen) render(); });

  return {
    open() {
      isOpen = true;
      saved = clone(store.scene);
      ex = null;
      fresh();
    },
    close() {
      isOpen = false;
      ex = null;
      box.replaceChildren();
      if (saved) store.restoreScene(saved);
      saved = null;
    },
    // For the test hook: the exercise as shown, the shader's answers, the verdicts.
    get exercise() {
      return ex && { seed: ex.seed, try: ex.try, pixel: ex.pixel, shown: ex.shown, model: ex.scene.specular_model, type: ex.scene.lights[0].type,
        answers: ex.answers, tolerance: ex.tol };
    },
    get verdicts() { return clone(verdicts); },
  };
}
