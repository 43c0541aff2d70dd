// ui/controls.js: the control panel, built from data/params.json. Every parameter gets the control
// its type asks for; each element carries data-path (e.g. "lights.0.cutoff") so that a test, a
// shortcut or a script can find it, and the Python reference validates the same keys.
import { getAt, toStep } from "../core/values.js";
import { CONTRACT } from "../scene/contract.js";
import { enumValues } from "../scene/scene.js";
import { say, subscripted, valueWords } from "./i18n.js";

const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k === "text") e.textContent = v;
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children) if (c) e.append(c);
  return e;
};

let uid = 0;
// The light's fields each light type uses (the contract's light_fields); a field not named there applies to all.
const APPLIES_TO = CONTRACT.light_fields.applies_to;
// The components' names of a vec3 field (x, y, z unless named here).
// Where they are the equation's (c_1, c_2, c_3), the field's caption names them only there, once each.
const COMPONENTS = { attenuation: ["c_1", "c_2", "c_3"] };
const fmtNum = (v) => String(v);   // the value in use, every digit of it (0.60648, not 0.61)

// A colour's intensity slider: its step, and what a channel is rounded to after it moved.
const INTENSITY_STEP = 0.001;

// Slider position <-> value: linear, or cubic (fine-grained near 0, e.g. shininess 0..1000).
function sliderMap(spec) {
  const [lo, hi] = spec.slider || [spec.min, spec.max];
  if (spec.scale === "cubic") {
    // the value to the spec's step (876.47, not 876.467491: the number box shows it whole)
    const round = spec.step ? toStep(spec.step) : (v) => v;
    return { lo: 0, hi: 1000, step: 1, toValue: (t) => round(hi * (t / 1000) ** 3), toSlider: (v) => 1000 * Math.cbrt(Math.max(v, 0) / hi) };
  }
  const step = spec.step || (spec.type === "int" ? 1 : (hi - lo) / 1000);
  return { lo, hi, step, toValue: spec.step ? (t) => toStep(spec.step)(Number(t)) : Number, toSlider: Number };
}

export class Controls {
  // root: the panel; ctx: {params, materials}; onChange(path, value); build(scene, lang) words it in lang
  constructor(root, ctx, onChange) {
    this.root = root;
    this.ctx = ctx;
    this.onChange = onChange;
    this.syncers = [];
    this.onClamp = () => {};   // (text): a number typed was out of range, and was clamped
  }

  // The words of the parameter at `path` (["lights", 0, "cutoff"]: "param.lights.cutoff").
  label(path) { return say(this.lang, `param.${path.filter((p) => typeof p === "string").join(".")}`); }

  words(key, args) { return say(this.lang, key, args); }

  build(scene, lang) {
    this.lang = lang;
    this.scene = scene;
    this.syncers = [];
    this.root.replaceChildren();
    const groups = new Map();
    for (const field of this.ctx.params.scene.fields) {
      if (!groups.has(field.group)) groups.set(field.group, []);
      groups.get(field.group).push(field);
    }
    for (const [group, fields] of groups) {
      const box = el("details", { class: `group group-${group}`, open: group !== "view" }, el("summary", { text: say(this.lang, `group.${group}`) }));
      for (const field of fields) { const c = this.field(field, [field.key]); if (c) box.append(c); }
      this.root.append(box);
    }
    this.sync();
    this.root.dispatchEvent(new Event("controls-built"));   // the old controls gone: the lesson moves the step's anew
  }

  // Re-read every control's value from the scene (after a preset, an import, an orbit...).
  sync() { for (const s of this.syncers) s(); }

  emit(path, value) { this.onChange(path, value); this.sync(); }

  field(spec, path) {
    // A mesh from a file: its name and a way back to the built-in shapes, no shape or detail.
    const key = path.join(".");
    if (this.scene.mesh.file && (key === "mesh.shape" || key === "mesh.detail")) {
      if (key === "mesh.detail") return null;
      const back = el("button", { type: "button", "data-path": key, text: this.words("builtInShapes") });
      back.addEventListener("click", () => this.emit(["mesh"], { shape: spec.default, detail: CONTRACT.shapes[spec.default].default_detail, file: null }));
      return el("div", { class: "ctl" }, el("span", { text: `${this.words("meshFile")}: ${this.scene.mesh.file}` }), back);
    }
    switch (spec.type) {
      case "object": {
        const box = el("fieldset", { class: "object" }, el("legend", { text: this.label(path) }));
        for (const f of spec.fields) { const c = this.field(f, [...path, f.key]); if (c) box.append(c); }
        return box;
      }
      case "list": return this.lights(spec, path);
      case "number": case "int": return this.number(spec, path);
      case "vec3": return this.vec3(spec, path);
      case "rgb": return this.rgb(spec, path);
      case "enum": return this.select(spec, path);
      case "bool": return this.checkbox(spec, path);
      default: return null;   // mesh.file: scene files only (build.py draws those)
    }
  }

  // The parameter's words, its symbol as the lecture writes it (k_a: k with a subscript a), its unit.
  caption(spec, path, id) {
    const symbol = spec.symbol ? el("span", { class: "symbol" }, " ", ...subscripted(spec.symbol)) : null;
    return el("label", { for: id }, this.label(path), symbol,
      spec.unit ? el("span", { class: "unit", text: ` (${say(this.lang, `unit.${spec.unit}`)})` }) : null);
  }

  // A light's D in the lecture's words, under its caption (issue 18: "direzione D" was read nowhere):
  // where the light travels; the lecture's L, towards the light, is -D/|D| for a directional light;
  // a spot's D is where it points (spot_direction). Its words follow the light's type as it changes.
  directionHint(path) {
    if (path.filter((p) => typeof p === "string").join(".") !== "lights.direction") return null;
    const hint = el("p", { class: "ctl-hint" });
    const words = () => {
      const spot = getAt(this.scene, path.slice(0, -1)).type === "spot";
      hint.textContent = spot ? say(this.lang, "directionHintSpot") : say(this.lang, "directionHint");
    };
    words();
    this.syncers.push(words);
    return hint;
  }

  // A slider (where there is a range) and a number box for the exact value.
  // suffix: what tells this box from its row's others (" x", " r"), for its name to a screen reader.
  numberPair(spec, path, index, get, set, suffix = "") {
    // mesh.detail: its range is the current shape's (data/params.json, contract.shapes)
    if (spec.max_from === "shapes") spec = { ...spec, max: CONTRACT.shapes[this.scene.mesh.shape].max_detail };
    const id = `c${++uid}`;
    const key = path.join(".") + (index === undefined ? "" : `.${index}`);
    const map = sliderMap(spec);
    const hasSlider = Number.isFinite(map.lo) && Number.isFinite(map.hi);
    const name = `${this.label(path)}${suffix}`;
    const slider = hasSlider ? el("input", { type: "range", min: map.lo, max: map.hi, step: map.step, "data-path": key, "data-role": "slider", "aria-label": name }) : null;
    const box = el("input", { type: "number", id, step: spec.type === "int" ? 1 : "any", min: spec.min, max: spec.max, "data-path": key, "data-role": "number", "aria-label": name });
    const clampToSpec = (v) => {
      if (spec.also && spec.also.includes(v)) return v;
      if (spec.min !== undefined) v = Math.max(spec.min, v);
      if (spec.max !== undefined) v = Math.min(spec.max, v);
      return spec.type === "int" ? Math.round(v) : v;
    };
    if (slider) slider.addEventListener("input", () => { set(clampToSpec(map.toValue(Number(slider.value)))); });
    box.addEventListener("change", () => {
      const v = Number(box.value);
      if (box.value === "" || !Number.isFinite(v)) { box.value = fmtNum(get()); return; }
      const used = clampToSpec(v);
      set(used);
      box.value = fmtNum(get());             // what is in use, even while the box has the focus
      const clamped = used !== v;
      box.classList.toggle("clamped", clamped);
      box.title = clamped ? say(this.lang, "clampedTo", { typed: String(v), used: fmtNum(used),
        lo: spec.min ?? "-∞", hi: spec.max ?? "∞" }) : "";
      if (clamped) this.onClamp(box.title);
    });
    this.syncers.push(() => {
      const v = get();
      if (slider) slider.value = String(map.toSlider(v));
      if (document.activeElement !== box) box.value = fmtNum(v);
      if (box.classList.contains("clamped") && Number(box.value) !== v) { box.classList.remove("clamped"); box.title = ""; }
      if (spec.key === "detail" && slider) {
        const cap = CONTRACT.shapes[this.scene.mesh.shape].max_detail;
        slider.max = box.max = cap;
      }
    });
    return { slider, box, id };
  }

  number(spec, path) {
    const { slider, box, id } = this.numberPair(spec, path, undefined, () => getAt(this.scene, path), (v) => this.emit(path, v));
    return el("div", { class: "ctl" }, this.caption(spec, path, id), el("div", { class: "row" }, slider, box));
  }

  vec3(spec, path) {
    const wrap = el("div", { class: "ctl vec3" });
    const id = `c${++uid}`;
    const named = COMPONENTS[spec.key];
    wrap.append(this.caption(named ? { ...spec, symbol: null } : spec, path, id));
    const hint = this.directionHint(path);
    if (hint) wrap.append(hint);
    (named || ["x", "y", "z"]).forEach((axis, i) => {
      const comp = { ...spec, type: "number", min: spec.min, max: spec.max };
      const { slider, box } = this.numberPair(comp, path, i, () => getAt(this.scene, path)[i], (v) => {
        const next = getAt(this.scene, path).slice();
        next[i] = v;
        if (spec.nonzero && next.every((c) => c === 0)) return;          // never a zero direction
        if (spec.nonzero_components && next[i] === 0) return;
        this.emit(path, next);
      }, ` ${axis.replace("_", "")}`);
      wrap.append(el("div", { class: "row" }, el("span", { class: "axis" }, ...subscripted(axis)), slider, box));
    });
    return wrap;
  }

  // A colour: a swatch that shows it and picks another, a slider for its intensity (its largest
  // channel, the hue kept), and the exact r, g, b for a scene file.
  rgb(spec, path) {
    const id = `c${++uid}`;
    const key = path.join(".");
    const picker = el("input", { type: "color", id, "data-path": key, "data-role": "colour" });
    const intensity = el("input", { type: "range", min: 0, max: 1, step: INTENSITY_STEP, "data-path": key, "data-role": "intensity", "aria-label": `${this.label(path)} ${this.words("intensity")}` });
    const get = () => getAt(this.scene, path);
    const split = () => { const c = get(); const m = Math.max(...c); return { m, hue: m > 0 ? c.map((x) => x / m) : [1, 1, 1] }; };
    const hex = (c) => "#" + c.map((x) => Math.round(255 * x).toString(16).padStart(2, "0")).join("");
    picker.addEventListener("input", () => {
      this.emit(path, [1, 3, 5].map((i) => parseInt(picker.value.slice(i, i + 2), 16) / 255));
    });
    intensity.addEventListener("input", () => {
      const { hue } = split();
      this.emit(path, hue.map((x) => toStep(INTENSITY_STEP)(x * Number(intensity.value))));   // each channel to the slider's step
    });
    const exact = el("div", { class: "row exact" });
    ["r", "g", "b"].forEach((channel, i) => {
      const { box } = this.numberPair({ type: "number", min: 0, max: 1 }, path, i, () => get()[i], (v) => {
        const next = get().slice();
        next[i] = v;
        this.emit(path, next);
      }, ` ${channel}`);
      box.removeAttribute("id");
      exact.append(el("span", { class: "pair" }, el("span", { class: "axis", text: channel }), box));   // a name stays with its box
    });
    this.syncers.push(() => {
      picker.value = hex(get());
      intensity.value = String(split().m);
    });
    return el("div", { class: "ctl rgb" }, this.caption(spec, path, id), el("div", { class: "row" }, picker, intensity), exact);
  }

  select(spec, path) {
    const id = `c${++uid}`;
    const values = enumValues(spec, this.ctx);
    const s = el("select", { id, "data-path": path.join(".") });
    if (spec.default === null) s.append(el("option", { value: "", text: this.words("none") }));
    for (const v of values) {
      const star = spec.values_from === "materials" && this.ctx.materials[v].lecture ? " ★" : "";
      s.append(el("option", { value: v, text: valueWords(this.lang, spec.key, v, CONTRACT) + star }));
    }
    s.addEventListener("change", () => this.emit(path, s.value === "" ? null : s.value));
    this.syncers.push(() => { const v = getAt(this.scene, path); s.value = v === null ? "" : v; });
    // The star explained where it is used: the lecture's own table of materials.
    const note = spec.values_from === "materials" ? el("p", { class: "note star-note", text: this.words("lectureStar") }) : null;
    return el("div", { class: "ctl" }, this.caption(spec, path, id), s, note);
  }

  checkbox(spec, path) {
    const id = `c${++uid}`;
    const c = el("input", { type: "checkbox", id, "data-path": path.join(".") });
    c.addEventListener("change", () => this.emit(path, c.checked));
    this.syncers.push(() => { c.checked = getAt(this.scene, path); });
    return el("div", { class: "ctl check" }, c, this.caption(spec, path, id));
  }

  // The lights: one panel each, added and removed (at most max_items).
  lights(spec, path) {
    const box = el("div", { class: "lights" });
    const render = () => {
      box.replaceChildren();
      const lights = getAt(this.scene, path);
      lights.forEach((light, i) => {
        const panel = el("details", { class: "light", open: i === 0, "data-light": i },
          el("summary", { text: `${this.words("light")} ${i + 1}` }));
        const remove = el("button", { type: "button", class: "remove", "data-action": `remove-light-${i}`, text: this.words("removeLight") });
        remove.addEventListener("click", () => { lights.splice(i, 1); this.onChange(path, lights); this.build(this.scene, this.lang); });
        panel.append(remove);
        const unused = el("details", { class: "unused" }, el("summary")), fields = [];
        for (const f of spec.item.fields) {
          const c = this.field(f, [...path, i, f.key]);
          if (c) { c.dataset.field = f.key; panel.append(c); fields.push(c); }
        }
        const anchor = document.createComment("fields the type does not use");
        panel.append(anchor);
        // What the light's type does not use waits, closed, at the end of its panel.
        this.syncers.push(() => {
          const type = getAt(this.scene, [...path, i, "type"]);
          unused.querySelector("summary").textContent = `${this.words("unusedBy")} ${valueWords(this.lang, "type", type, CONTRACT)}`;
          for (const c of fields) {                 // in params.json's order, each where it belongs
            if (!panel.contains(c)) continue;       // put first by the lesson (lesson/lesson.js): left there
            const applies = !APPLIES_TO[c.dataset.field] || APPLIES_TO[c.dataset.field].includes(type);
            if (applies) anchor.before(c); else unused.append(c);
          }
          if (unused.children.length > 1) anchor.after(unused); else unused.remove();
        });
        box.append(panel);
      });
      const add = el("button", { type: "button", "data-action": "add-light", text: this.words("addLight"), disabled: lights.length >= CONTRACT.max_lights });
      add.addEventListener("click", () => {
        const fresh = {};
        for (const f of spec.item.fields) fresh[f.key] = Array.isArray(f.default) ? f.default.slice() : f.default;
        lights.push(fresh);
        this.onChange(path, lights);
        this.build(this.scene, this.lang);
      });
      box.append(add);
    };
    render();
    return box;
  }
}


// A finger that lands on a slider sets its value there at once; if the finger then swipes up or down
// the browser scrolls (touch-action: pan-y, style.css) and cancels the pointer: the value it had is
// put back (a student scrolling the card moved the light's direction unnoticed).
export function keepSlidersFromSwipes(root = document) {
  let held = null;   // {slider, value, id}: the slider a finger is on, its value before
  root.addEventListener("pointerdown", (e) => {
    held = e.pointerType === "touch" && e.target.matches && e.target.matches("input[type=range]")
      ? { slider: e.target, value: e.target.value, id: e.pointerId } : null;
  }, true);
  root.addEventListener("pointerup", () => { held = null; }, true);
  root.addEventListener("pointercancel", (e) => {
    if (!held || e.pointerId !== held.id) return;
    const { slider, value } = held;
    held = null;
    if (slider.value === value) return;
    slider.value = value;
    slider.dispatchEvent(new Event("input", { bubbles: true }));
    slider.dispatchEvent(new Event("change", { bubbles: true }));
  }, true);
}
