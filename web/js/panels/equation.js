// panels/equation.js: the lighting equation in MathML, and the probed pixel's numbers term by term,
// from the shader's own values (Renderer.probe) up to the 8-bit colour. Built with the DOM:
// nothing is ever inserted as HTML.
import { probeReadout } from "./probe-readout.js";

const MML = "http://www.w3.org/1998/Math/MathML";

function m(tag, ...children) {
  const e = document.createElementNS(MML, tag);
  for (const c of children) e.append(typeof c === "string" ? document.createTextNode(c) : c);
  return e;
}
const mi = (s) => m("mi", s), mo = (s) => m("mo", s), mn = (s) => m("mn", s);
const sub = (a, b) => m("msub", mi(a), mi(b));
const sup = (a, b) => m("msup", a, b);
const row = (...c) => m("mrow", ...c);
const paren = (...c) => row(mo("("), ...c, mo(")"));
const num = (x) => (Math.abs(x) < 5e-7 ? "0" : x.toFixed(4).replace(/\.?0+$/, "") || "0");
// A vector's numbers, (x, y, z): a row whose commas are joints a line may break at (math()).
const vec = (v) => {
  const r = row(mo("("), ...v.flatMap((x, i) => (i ? [mo(","), mn(num(x))] : [mn(num(x))])), mo(")"));
  r.dataset.joints = "";
  return r;
};
// A line of the equation that wraps, where its column is narrow, at its own joints: before a
// "+" or a "→", after a "," or a "="; each piece its own <math>, the line a block of them (layout.css).
const BREAK_BEFORE = new Set(["+", "→"]), BREAK_AFTER = new Set([",", "="]);
const isMo = (c, set) => c.localName === "mo" && set.has(c.textContent);
function math(...c) {
  const line = document.createElement("div");
  line.className = "math-line";
  let piece = [];
  const close = () => { if (piece.length) line.append(m("math", row(...piece))); piece = []; };
  for (const x of c.flatMap((x) => (x !== BREAK && x.dataset && "joints" in x.dataset ? [...x.children] : [x]))) {
    if (x === BREAK) { close(); continue; }
    if (isMo(x, BREAK_BEFORE)) close();
    piece.push(x);
    if (isMo(x, BREAK_AFTER)) close();
  }
  close();
  return line;
}
const BREAK = Symbol("break");   // a joint math() may break at, inside a bracket the eye keeps

// A term of the equation, marked data-term; switched off in `terms` (scene.terms), it is dimmed
// and struck through (class "term-off").
function termOf(terms) {
  return (name, ...c) => {
    const r = row(...c);
    r.dataset.term = name;
    if (terms[name] === false) r.setAttribute("class", "term-off");
    return r;
  };
}
// (R·V)^n for Phong, (N·H)^n for Blinn-Phong; two models (a split's halves, left | right): both, in
// that order, under one n, (R·V | N·H)^n (short enough for the card's column in large text)
const dotOf = (model) => (model === "phong" ? [mi("R"), mo("·"), mi("V")] : [mi("N"), mo("·"), mi("H")]);
const flat = (s) => { const b = mo(s); b.setAttribute("stretchy", "false"); return b; };   // its glyph's height, not the row's: "|" is tall
const specularFactor = (model) => sup(Array.isArray(model) ? row(flat("("), ...dotOf(model[0]), flat("|"), ...dotOf(model[1]), flat(")"))
  : paren(...dotOf(model)), mi("n"));
const diffuseTerm = (term) => term("diffuse", sub("I", "d"), sub("k", "d"), mi("max"), paren(mi("N"), mo("·"), mi("L"), mo(","), mn("0")));

// The general equation, as the scene's specular model writes it (or the two a split draws, [left, right]); a term switched off in `terms`
// (scene.terms) is dimmed and struck through (class "term-off"), each term marked data-term.
export function generalEquation(model, terms = {}) {
  const term = termOf(terms);
  return math(mi("I"), mo("="), term("emission", sub("k", "e")), BREAK, mo("+"), term("ambient", sub("I", "ga"), sub("k", "a")), mo("+"),
    m("munder", mo("∑"), mi("i")), sub("att", "i"), sub("spot", "i"), mo("("),
    term("ambient", sub("I", "a"), sub("k", "a")), mo("+"),
    diffuseTerm(term),
    mo("+"), term("specular", sub("I", "s"), sub("k", "s"), specularFactor(model)), mo(")"));
}

// The equation as the lesson has built it up by its step, in the lecture's order (ambient +
// reflection + emission; the attenuation and the spot factor, once taught, on the sum over the
// lights): `taught` the parts taught up to the step, `now` the step's own (lesson/lesson.js
// taughtAt; the parts: model, ambient, diffuse, specular, sum, global_ambient, attenuation, spot).
// A part not yet taught is the lecture's word ("luce finale = ambiente + riflessione + emissione");
// where I_ga first appears, one line says it is OpenGL's. The nodes to show: none before "model".
export function lessonEquation(model, terms, { taught, now }, words) {
  if (!taught.has("model")) return [];
  const has = (part) => taught.has(part), term = termOf(terms), word = (text) => m("mtext", text);
  const ambient = term("ambient", ...(has("ambient") ? [sub("I", "a"), sub("k", "a")] : [word(words("term.ambient"))]));
  const diffuse = has("diffuse") ? diffuseTerm(term) : term("diffuse", word(words("term.diffuse")));
  const specular = term("specular", ...(has("specular") ? [sub("I", "s"), sub("k", "s"), specularFactor(model)] : [word(words("term.specular"))]));
  const emission = term("emission", has("sum") ? sub("k", "e") : word(words("term.emission")));
  let line;
  if (!has("sum")) {
    // one light, no sum yet: "riflessione" until one of its two kinds is taught
    const reflection = has("diffuse") || has("specular") ? [diffuse, mo("+"), specular]
      : [term("reflection", word(words("reflection")))];
    if (terms.diffuse === false && terms.specular === false && reflection.length === 1) reflection[0].setAttribute("class", "term-off");
    const gap = m("mspace");
    gap.setAttribute("width", "0.28em");            // "=" as far from a word as from a symbol
    line = math(word(words("finalLight")), gap, mo("="), ambient, mo("+"), ...reflection, mo("+"), emission);
  } else {
    line = math(mi("I"), mo("="), ...(has("global_ambient") ? [term("ambient", sub("I", "ga"), sub("k", "a")), mo("+")] : []),
      m("munder", mo("∑"), mi("i")), ...(has("attenuation") ? [sub("att", "i")] : []), ...(has("spot") ? [sub("spot", "i")] : []),
      mo("("), ambient, mo("+"), diffuse, mo("+"), specular, mo(")"), mo("+"), emission);
  }
  if (!now.has("global_ambient")) return [line];
  const note = document.createElement("p");
  note.className = "note";
  note.append(m("math", sub("I", "ga")), ` ${words("globalAmbientNote")}`);
  return [line, note];
}

const add = (a, b) => a.map((x, i) => x + b[i]);

// The probe's sum before the clamp: k_e + I_ga k_a + the sum over the lights of their three terms.
export function probeSum(probe) {
  let sum = add(probe.emission, probe.globalAmbient);
  for (const l of probe.lights) sum = add(sum, add(l.I_ambient, add(l.I_diffuse, l.I_specular)));
  return sum;
}

// The probe's numbers as MathML lines; `pixel8` the framebuffer's 8-bit colour there; `readout`
// panels/probe-readout.js's (n, d, the spot's angle with the factors they make).
export function probeEquation(probe, scene, words, pixel8, readout = probeReadout(probe, scene)) {
  const box = document.createElement("div");
  box.className = "probe-lines";
  const line = (...c) => box.append(math(...c));
  const note = (text) => { const p = document.createElement("p"); p.className = "note"; p.textContent = text; box.append(p); };
  line(mi("P"), mo("="), vec(probe.P), mo(","), mi("N"), mo("="), vec(probe.N), mo(","), mi("V"), mo("="), vec(probe.V));
  line(sub("k", "e"), mo("="), vec(probe.emission), mo(","), sub("I", "ga"), sub("k", "a"), mo("="), vec(probe.globalAmbient));
  const sum = probeSum(probe);
  probe.lights.forEach((l, i) => {
    const k = String(i + 1);
    // a fresh copy at each use: a DOM node stands in one place only
    const dotName = () => dotOf(scene.specular_model);
    const dotValue = scene.specular_model === "phong" ? l.RdotV : l.NdotH;
    line(m("msub", mi("L"), mn(k)), mo("="), vec(l.L), mo(","), mi("N"), mo("·"), mi("L"), mo("="), mn(num(l.NdotL)), mo(","),
      ...(scene.specular_model === "phong" ? [mi("R"), mo("="), vec(l.R)] : [mi("H"), mo("="), vec(l.H)]),
      mo(","), ...dotName(), mo("="), mn(num(dotValue)));
    const r = readout.lights[i];
    // max(N·L, 0), then n with the factor it makes: (R·V)^n = (R·V's value)^n = the factor, where
    // the scene has a specular term at all (k_s not zero, the term on)
    const specular = scene.terms.specular !== false && scene.material.specular.some((c) => c > 0);
    line(mi("max"), paren(mi("N"), mo("·"), mi("L"), mo(","), mn("0")), mo("="), mn(num(l.diffuse)),
      ...(specular ? [mo(","), mi("n"), mo("="), mn(num(readout.n)), mo(","),
        sup(paren(...dotName()), mi("n")), mo("="), sup(paren(mn(num(Math.max(r.dot, 0)))), mn(num(readout.n))), mo("="), mn(num(r.factor))] : []));
    // d with att (a positional light), the angle γ from the spot's axis with the spot factor
    line(...(r.d === null ? [] : [mi("d"), mo("="), mn(num(r.d)), mo(",")]), m("msub", mi("att"), mn(k)), mo("="), mn(num(l.att)), mo(","),
      ...(r.angle === null ? [] : [mi("γ"), mo("="), mn(`${r.angle.toFixed(1)}°`), mo(",")]), m("msub", mi("spot"), mn(k)), mo("="), mn(num(l.spot)));
    if (r.angle !== null) note(words("probeSpotAngle", { cutoff: num(r.cutoff), exponent: num(r.exponent) }));
    line(mi(words("term.ambient")), mo("="), vec(l.I_ambient), mo(","), mi(words("term.diffuse")), mo("="), vec(l.I_diffuse), mo(","), mi(words("term.specular")), mo("="), vec(l.I_specular));
  });
  line(mi(words("sum")), mo("="), vec(sum), mo("→"), mi(words("clamped")), mo("="), vec(probe.colour), mo("→"), mi(words("eightBit")), mo("="),
    mn(`(${probe.colour.map((c) => Math.round(255 * Math.min(Math.max(c, 0), 1))).join(", ")})`));
  if (scene.shading === "vertex") note(`${words("vertexNote")}: (${pixel8.join(", ")}).`);
  if (scene.shading === "flat") note(`${words("flatNote")}: (${pixel8.join(", ")}).`);
  return { box, sum };
}
