// main.js: the Lighting Explorer page. The state is a scene (the scene-file format of
// tests/scenes/) plus the page's own settings; every change redraws and goes into the URL.
import { loadContext, SceneError } from "./scene.js";
import { buildMesh, parseTeapot } from "./geometry.js";
import { Renderer, WebGLUnavailable } from "./renderer.js";
import { loadShaderFiles } from "./shaders.js";
import { Controls } from "./controls.js";
import { clone, decodeHash, encodeHash, parseSceneLenient, readSceneText, sceneToFile, setAt } from "./state.js";
import { STRINGS, SHORTCUTS } from "./i18n.js";
import { attenuationPlot, lobePlot, spotPlot, tennisBalls } from "./plots.js";
import { generalEquation, probeEquation } from "./equation.js";
import { invert4, projectPoint, shaderDefines, viewProjection } from "./transforms.js";
import { choose, DETAILS, measure } from "./speed.js";
import { CONTRACT, pitfallDefines } from "./contract.js";

const $ = (sel) => document.querySelector(sel);
const canvas = $("#view");
const SHAPES = Object.keys(CONTRACT.shapes);
const VIEWS = CONTRACT.views;
const COMPARES = CONTRACT.compares;
const SHININESS_ROW = CONTRACT.shininess_row;
const VECTOR_COLOURS = { N: [1, 1, 1], L: [1, 0.85, 0.2], V: [0.3, 0.8, 1], R: [1, 0.3, 0.3], H: [0.4, 1, 0.4] };

// What the tests (and a curious student in the console) can reach.
const api = (window.lightingExplorer = { ready: false, error: null, messages: [] });

const app = {
  ctx: null, files: null, teapot: null, renderer: null, controls: null,
  scene: null, initialCamera: null, frozen: null, probe: null, lastFrameMs: null,
  ui: { view: "single", compare: "vertex-fragment", divider: 0.5, lang: "it", large: false, res: "fit", probe: null, light: 0, tennisN: 12, tilt: 30, pitfall: "" },
};
const t = () => STRINGS[app.ui.lang];

// ------------------------------------------------------------------------------------------
// Messages: visible, non-blocking, text only.

function notify(text, kind = "info") {
  api.messages.push(text);
  const box = $("#messages");
  const item = document.createElement("div");
  item.className = `msg ${kind}`;
  item.setAttribute("role", kind === "error" ? "alert" : "status");
  const span = document.createElement("span");
  span.textContent = text;
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "×";
  close.setAttribute("aria-label", t().close);
  close.addEventListener("click", () => item.remove());
  item.append(span, close);
  box.append(item);
  if (kind !== "error") setTimeout(() => item.remove(), 8000);
}

function setStatus(text, isError = false) {
  const s = $("#status");
  s.textContent = text;
  s.classList.toggle("error", isError);
}

// ------------------------------------------------------------------------------------------
// Meshes, cached by shape and detail.

function meshKey(scene) { return `${scene.mesh.shape}:${scene.mesh.detail}`; }

function ensureMesh(scene) {
  const key = meshKey(scene);
  if (!app.renderer.hasMesh(key)) {
    const mesh = buildMesh(scene.mesh, app.teapot);
    app.renderer.setMesh(key, mesh);
    app.meshes = app.meshes || new Map();
    app.meshes.set(key, mesh);
  }
  return key;
}

// ------------------------------------------------------------------------------------------
// The views: a list of panels, each a scene drawn into a rectangle of the canvas.

function variant(scene, change) { const s = clone(scene); change(s); return s; }

function panels(w, h) {
  const s = app.scene;
  switch (app.ui.view) {
    case "split": {
      const x = Math.round(w * app.ui.divider);
      let left = s, right;
      if (app.ui.compare === "vertex-fragment") {
        left = variant(s, (v) => { v.shading = "vertex"; });
        right = variant(s, (v) => { v.shading = "fragment"; });
      } else if (app.ui.compare === "phong-blinn") {
        left = variant(s, (v) => { v.specular_model = "phong"; });
        right = variant(s, (v) => { v.specular_model = "blinn-phong"; });
      } else {
        right = app.frozen || s;
      }
      return [{ scene: left, rect: [0, 0, w, h], scissor: [0, 0, x, h], label: app.ui.compare === "frozen" ? "" : labelOf(left) },
        { scene: right, rect: [0, 0, w, h], scissor: [x, 0, w - x, h], label: app.ui.compare === "frozen" ? "" : labelOf(right) }];
    }
    case "terms": {
      const names = CONTRACT.terms;
      const cw = Math.floor(w / 3), ch = Math.floor(h / 2);
      const list = names.map((n, i) => ({
        scene: variant(s, (v) => { for (const m of names) v.terms[m] = m === n && s.terms[m]; }),
        label: t()[`${n}T`],
        rect: [(i % 3) * cw, Math.floor(i / 3) * ch, cw, ch],
      }));
      list.push({ scene: s, label: t().sum, rect: [cw, ch, cw, ch] });
      return list.map((p) => ({ ...p, scissor: p.rect }));
    }
    case "shininess": {
      const cw = Math.floor(w / SHININESS_ROW.length);
      return SHININESS_ROW.map((n, i) => {
        const rect = [i * cw, Math.floor((h - cw) / 2), cw, Math.min(cw, h)];
        return { scene: variant(s, (v) => { v.material.shininess = n; }), label: `n = ${n}`, rect, scissor: rect };
      });
    }
    default:
      return [{ scene: s, rect: [0, 0, w, h], scissor: [0, 0, w, h], label: "" }];
  }
}

function labelOf(scene) {
  return app.ui.compare === "vertex-fragment" ? scene.shading : scene.specular_model;
}

// ------------------------------------------------------------------------------------------
// Drawing

// The drawing buffer's size, and the canvas's size on the page (its aspect kept, no letterbox:
// a pixel on the page is a pixel of the image, for the probe and the gizmos).
function canvasSize() {
  const room = $(".stage").getBoundingClientRect().width;
  const tall = Math.max(200, window.innerHeight * 0.75);
  if (app.ui.res === "scene") {
    const { width, height } = app.scene.image;
    return { w: width, h: height, css: Math.min(room, (tall * width) / height) };
  }
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const cssW = room, cssH = Math.min(room * 0.75, tall);
  return { w: Math.max(64, Math.min(2048, Math.round(cssW * dpr))), h: Math.max(64, Math.min(2048, Math.round(cssH * dpr))), css: cssW };
}

let pending = false;
function requestDraw() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => { pending = false; try { draw(); } catch (e) { fail(e); } });
}

function draw() {
  if (!app.renderer || app.contextLost) return;
  const { w, h, css } = canvasSize();
  app.renderer.resize(w, h);
  canvas.style.width = `${css}px`;
  canvas.parentElement.style.width = `${css}px`;
  const gl = app.renderer.gl;
  const t0 = performance.now();
  app.renderer.clear(app.scene.image.background);
  const list = panels(w, h);
  let last = null;
  for (const p of list) {
    const key = ensureMesh(p.scene);
    const defines = shaderDefines(p.scene, true).concat(pitfallDefines(app.ui.pitfall));
    last = app.renderer.draw(p.scene, key, p.rect, { defines, background: p.scene.image.background, scissor: p.scissor });
    if (list.length === 1) api.uniforms = last;
  }
  if (app.probe && app.probe.panel < list.length) drawVectors(list[app.probe.panel]);
  gl.finish();
  app.lastFrameMs = performance.now() - t0;
  $("#frame-time").textContent = `${t().frame}: ${app.lastFrameMs.toFixed(1)} ms (${list.length}×, ${app.rendererName})`;
  app.panels = list;
  placeOverlays(list, w, h);
  updatePlots();
  saveToUrl();
}

function drawVectors(panel) {
  const p = app.probe.values;
  if (!p) return;
  const len = 0.5;
  const seg = (name, dir) => ({ from: p.P, to: p.P.map((x, i) => x + len * dir[i]), colour: VECTOR_COLOURS[name], name });
  const l = p.lights[Math.min(app.ui.light, p.lights.length - 1)];
  const segments = [seg("N", p.N), seg("V", p.V)];
  if (l) segments.push(seg("L", l.L), seg("R", l.R), seg("H", l.H));
  app.renderer.drawLines(panel.scene, panel.rect, segments);
  app.probe.segments = segments;
}

// Light gizmos, panel labels, the split divider and the vectors' names, over the canvas.
function placeOverlays(list, w, h) {
  const overlay = $("#overlay");
  overlay.replaceChildren();
  const box = canvas.getBoundingClientRect();
  const sx = box.width / w, sy = box.height / h;
  for (const p of list) {
    if (!p.label) continue;
    const d = document.createElement("div");
    d.className = "panel-label";
    d.textContent = p.label;
    d.style.left = `${(p.scissor[0] + 4) * sx}px`;
    d.style.top = `${(p.scissor[1] + 4) * sy}px`;
    overlay.append(d);
  }
  $("#divider").hidden = app.ui.view !== "split";
  $("#divider").style.left = `${app.ui.divider * 100}%`;
  if (app.ui.view === "single" || app.ui.view === "split") placeGizmos(overlay, w, h, sx, sy);
  if (app.probe && app.probe.segments) {
    const panel = list[app.probe.panel];
    const vp = viewProjection(panel.scene.camera, panel.rect[2], panel.rect[3]);
    for (const s of app.probe.segments) {
      const { ndc, w: depth } = projectPoint(vp, s.to);
      if (depth <= 0) continue;
      const d = document.createElement("div");
      d.className = "vector-label";
      d.textContent = s.name;
      d.style.color = `rgb(${s.colour.map((c) => Math.round(255 * c)).join(",")})`;
      d.style.left = `${(panel.rect[0] + ((ndc[0] + 1) / 2) * panel.rect[2]) * sx}px`;
      d.style.top = `${(panel.rect[1] + ((1 - ndc[1]) / 2) * panel.rect[3]) * sy}px`;
      overlay.append(d);
    }
  }
}

// Where a light's handle sits: its position, or for a directional light a point it comes from.
function gizmoPoints(light, camera) {
  if (light.type === "directional") {
    const d = light.direction, n = Math.hypot(...d);
    return { main: camera.target.map((c, i) => c - (2.2 * d[i]) / n) };
  }
  const out = { main: light.position };
  if (light.type === "spot") {
    const d = light.direction, n = Math.hypot(...d);
    out.aim = light.position.map((c, i) => c + (0.8 * d[i]) / n);
  }
  return out;
}

function placeGizmos(overlay, w, h, sx, sy) {
  const vp = viewProjection(app.scene.camera, w, h);
  app.scene.lights.forEach((light, i) => {
    const pts = gizmoPoints(light, app.scene.camera);
    for (const [role, p] of Object.entries(pts)) {
      const { ndc, w: depth } = projectPoint(vp, p);
      if (depth <= 0) continue;
      const g = document.createElement("div");
      g.className = `gizmo ${light.type} ${role}`;
      g.dataset.light = String(i);
      g.dataset.role = role;
      g.title = `${t().light} ${i + 1} (${light.type})`;
      g.textContent = role === "main" ? String(i + 1) : "→";
      g.style.left = `${((ndc[0] + 1) / 2) * w * sx}px`;
      g.style.top = `${((1 - ndc[1]) / 2) * h * sy}px`;
      g.addEventListener("pointerdown", (e) => startGizmoDrag(e, i, role, p));
      overlay.append(g);
    }
  });
}

// Drag a handle in the plane through it that faces the camera.
function startGizmoDrag(e, i, role, start) {
  e.preventDefault();
  e.stopPropagation();
  const [w, h] = [canvas.width, canvas.height];
  const inv = invert4(viewProjection(app.scene.camera, w, h));
  const cam = app.scene.camera;
  const f = cam.target.map((c, k) => c - cam.eye[k]);
  const fn = Math.hypot(...f);
  const forward = f.map((c) => c / fn);
  const move = (ev) => {
    const box = canvas.getBoundingClientRect();
    const nx = ((ev.clientX - box.left) / box.width) * 2 - 1, ny = 1 - ((ev.clientY - box.top) / box.height) * 2;
    const a = projectPoint(inv, [nx, ny, -1]).ndc, b = projectPoint(inv, [nx, ny, 1]).ndc;
    const dir = b.map((c, k) => c - a[k]);
    const denom = dir.reduce((s, c, k) => s + c * forward[k], 0);
    if (Math.abs(denom) < 1e-12) return;
    const tt = start.reduce((s, c, k) => s + (c - a[k]) * forward[k], 0) / denom;
    const p = a.map((c, k) => c + tt * dir[k]);
    const light = app.scene.lights[i];
    if (light.type === "directional") {
      const d = cam.target.map((c, k) => c - p[k]);
      if (Math.hypot(...d) > 1e-6) light.direction = d;
    } else if (role === "main") {
      light.position = p;
    } else {
      const d = p.map((c, k) => c - light.position[k]);
      if (Math.hypot(...d) > 1e-6) light.direction = d;
    }
    app.controls.sync();
    changed();
  };
  const up = () => { window.removeEventListener("pointermove", move); window.removeEventListener("pointerup", up); };
  window.addEventListener("pointermove", move);
  window.addEventListener("pointerup", up);
}

// ------------------------------------------------------------------------------------------
// Camera: orbit by dragging, zoom by the wheel, click to probe.

function setupCanvasInput() {
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => {
    if (e.button !== 0) return;
    drag = { x: e.clientX, y: e.clientY, moved: false };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (!drag.moved && Math.hypot(dx, dy) < 4) return;
    drag.moved = true;
    drag.x = e.clientX; drag.y = e.clientY;
    orbit(-dx * 0.01, dy * 0.01, 1);
  });
  canvas.addEventListener("pointerup", (e) => {
    if (drag && !drag.moved) {
      const box = canvas.getBoundingClientRect();
      probeAt(Math.floor(((e.clientX - box.left) / box.width) * canvas.width), Math.floor(((e.clientY - box.top) / box.height) * canvas.height));
    }
    drag = null;
  });
  canvas.addEventListener("wheel", (e) => { e.preventDefault(); orbit(0, 0, Math.exp(e.deltaY * 0.001)); }, { passive: false });
  const divider = $("#divider");
  divider.addEventListener("pointerdown", (e) => {
    e.preventDefault();
    const move = (ev) => {
      const box = canvas.getBoundingClientRect();
      app.ui.divider = Math.min(0.95, Math.max(0.05, (ev.clientX - box.left) / box.width));
      requestDraw();
    };
    const up = () => { window.removeEventListener("pointermove", move); window.removeEventListener("pointerup", up); };
    window.addEventListener("pointermove", move);
    window.addEventListener("pointerup", up);
  });
}

function orbit(dAzimuth, dElevation, zoom) {
  const cam = app.scene.camera;
  const v = cam.eye.map((c, i) => c - cam.target[i]);
  let r = Math.hypot(...v);
  let az = Math.atan2(v[0], v[2]);
  let el = Math.asin(Math.max(-1, Math.min(1, v[1] / r)));
  az += dAzimuth;
  el = Math.max(-1.55, Math.min(1.55, el + dElevation));
  r = Math.max(cam.near * 2, Math.min(cam.far * 0.5, r * zoom));
  cam.eye = [cam.target[0] + r * Math.cos(el) * Math.sin(az), cam.target[1] + r * Math.sin(el), cam.target[2] + r * Math.cos(el) * Math.cos(az)];
  app.probe = null;
  app.controls.sync();
  changed();
}

function resetCamera() {
  app.scene.camera = clone(app.initialCamera);
  app.probe = null;
  app.controls.sync();
  changed();
}

// ------------------------------------------------------------------------------------------
// The probe: the shader's own numbers at the clicked pixel.

function probeAt(px, py) {
  const list = app.panels || panels(canvas.width, canvas.height);
  const index = list.findIndex((p) => px >= p.scissor[0] && px < p.scissor[0] + p.scissor[2] && py >= p.scissor[1] && py < p.scissor[1] + p.scissor[3]);
  if (index < 0) return;
  const panel = list[index];
  const key = ensureMesh(panel.scene);
  const values = app.renderer.probe(panel.scene, key, panel.rect[2], panel.rect[3], px - panel.rect[0], py - panel.rect[1]);
  const pixel = app.renderer.readPixels();
  const k = 4 * (py * pixel.width + px);
  const pixel8 = [pixel.data[k], pixel.data[k + 1], pixel.data[k + 2]];
  app.probe = values ? { panel: index, values, pixel: [px, py], pixel8 } : null;
  app.ui.probe = values ? `${px},${py}` : null;
  api.probe = values ? { ...values, pixel8, scene: panel.scene.shading } : null;
  showProbe(values, panel.scene, pixel8);
  requestDraw();
}

function showProbe(values, scene, pixel8) {
  const box = $("#probe-values");
  box.replaceChildren();
  if (!values) {
    const p = document.createElement("p");
    p.textContent = app.probe === null && app.ui.probe ? t().noSurface : t().probeHint;
    box.append(p);
    return;
  }
  const { box: lines, sum } = probeEquation(values, scene, t(), pixel8);
  api.probe.sum = sum;
  box.append(lines);
}

// ------------------------------------------------------------------------------------------
// Plots

function updatePlots() {
  const select = $("#plot-light");
  if (select.options.length !== app.scene.lights.length) {
    select.replaceChildren(...app.scene.lights.map((_, i) => {
      const o = document.createElement("option");
      o.value = String(i);
      o.textContent = `${t().light} ${i + 1}`;
      return o;
    }));
    app.ui.light = Math.min(app.ui.light, Math.max(app.scene.lights.length - 1, 0));
    select.value = String(app.ui.light);
  }
  const light = app.scene.lights[Math.min(app.ui.light, app.scene.lights.length - 1)];
  const plots = $("#plots-figures");
  plots.replaceChildren();
  if (light) plots.append(attenuationPlot(light, t()), spotPlot(light, t()));
  plots.append(lobePlot(app.scene.material.shininess, t()));
  const { svg, received, expected } = tennisBalls(app.ui.tennisN, app.ui.tilt, t());
  $("#tennis-figure").replaceChildren(svg);
  api.tennis = { received, expected };
  $("#equation").replaceChildren(generalEquation(app.scene.specular_model));
}

// ------------------------------------------------------------------------------------------
// State changes, the URL, import and export

function changed(path) {
  if (path && path[0] === "material" && path[1] === "preset" && app.scene.material.preset) {
    const p = app.ctx.materials[app.scene.material.preset];
    for (const k of ["ambient", "diffuse", "specular", "shininess"]) app.scene.material[k] = clone(p[k]);
    app.controls.sync();
  }
  if (path && path[0] === "mesh" && path[1] === "shape") {
    app.scene.mesh.detail = CONTRACT.shapes[app.scene.mesh.shape].default_detail;
    app.controls.sync();
  }
  if (path && path[0] !== "camera") {   // the probed numbers no longer hold
    app.probe = null;
    app.ui.probe = null;
  }
  if (!app.probe) { api.probe = null; showProbe(null); }
  api.scene = app.scene;
  try { draw(); } catch (e) { fail(e); }   // at once: a slider moves the picture as it moves
}

function onControl(path, value) {
  setAt(app.scene, path, value);
  changed(path);
}

let urlTimer = null;
function saveToUrl() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => {
    const ui = { view: app.ui.view, cmp: app.ui.compare, div: app.ui.divider.toFixed(3), lang: app.ui.lang,
      large: app.ui.large ? 1 : null, res: app.ui.res, light: app.ui.light || null, pit: app.ui.pitfall || null };
    const hash = encodeHash(app.scene, ui, app.ctx);
    const url = `${location.pathname}${location.search}${hash}`;
    history.replaceState(null, "", url);
    api.url = location.href;
  }, 50);
}

// A decoded hash: scene and settings, keeping what was valid and saying what was not.
function applyHash(hash) {
  const { sceneText, ui } = decodeHash(hash);
  const problems = [];
  if (ui.lang === "it" || ui.lang === "en") app.ui.lang = ui.lang;   // first: the messages are in it
  if (sceneText !== null) {
    const r = readSceneText(sceneText, app.ctx, "URL", app.ui.lang);
    app.scene = r.scene;
    problems.push(...r.problems);
  }
  const pick = (key, allowed, target) => {
    if (ui[key] === undefined) return;
    if (allowed.includes(ui[key])) app.ui[target] = ui[key];
    else problems.push(`URL: ${key}=${ui[key]} is not allowed; allowed: ${allowed.join(", ")}`);
  };
  pick("view", VIEWS, "view");
  pick("cmp", COMPARES, "compare");
  pick("lang", ["it", "en"], "lang");
  pick("res", ["fit", "scene"], "res");
  pick("pit", CONTRACT.pitfalls.map((p) => p.key), "pitfall");
  if (ui.div !== undefined) {
    const d = Number(ui.div);
    if (d >= 0.05 && d <= 0.95) app.ui.divider = d;
    else problems.push(`URL: div=${ui.div} is out of range; allowed: a number in [0.05, 0.95]`);
  }
  if (ui.large !== undefined) app.ui.large = ui.large === "1";
  if (ui.light !== undefined) {
    const l = Number(ui.light);
    if (Number.isInteger(l) && l >= 0 && l < Math.max(app.scene.lights.length, 1)) app.ui.light = l;
    else problems.push(`URL: light=${ui.light} is not a light of the scene`);
  }
  return problems;
}

function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function exportScene() {
  const text = JSON.stringify(sceneToFile(app.scene, app.ctx), null, 2) + "\n";
  download("scene.json", new Blob([text], { type: "application/json" }));
  api.exported = text;
}

async function importScene(file) {
  const r = readSceneText(await file.text(), app.ctx, file.name, app.ui.lang);
  for (const p of r.problems) notify(p, "error");
  if (r.unreadable) return;   // nothing imported: the state stays as it was
  loadScene(r.scene);
}

function loadScene(scene) {
  app.scene = scene;
  app.initialCamera = clone(scene.camera);
  app.frozen = null;
  app.probe = null;
  app.ui.light = 0;
  app.controls.build(app.scene, app.ui.lang);
  changed();
}

// ------------------------------------------------------------------------------------------
// Presenting: language, large text, full screen, shortcuts, help.

function applyLanguage() {
  document.documentElement.lang = app.ui.lang;
  for (const e of document.querySelectorAll("[data-t]")) e.textContent = t()[e.dataset.t];
  for (const e of document.querySelectorAll("[data-t-title]")) e.title = t()[e.dataset.tTitle];
  for (const o of document.querySelectorAll("#view-mode option")) o.textContent = t()[o.value];
  const cmpNames = { "vertex-fragment": "vertexFragment", "phong-blinn": "phongBlinn", frozen: "frozen" };
  for (const o of document.querySelectorAll("#compare option")) o.textContent = t()[cmpNames[o.value]];
  for (const o of document.querySelectorAll("#resolution option")) o.textContent = t()[o.value === "fit" ? "fit" : "sceneSize"];
  const pitfall = $("#pitfall");   // the pitfalls of the contract, in the page's language
  pitfall.replaceChildren(pitfall.options[0], ...CONTRACT.pitfalls.map((p) => {
    const o = document.createElement("option");
    o.value = p.key;
    o.textContent = p.label[app.ui.lang];
    return o;
  }));
  pitfall.value = app.ui.pitfall;
  const list = $("#shortcut-list");
  list.replaceChildren();
  for (const [key, words] of SHORTCUTS) {
    const dt = document.createElement("dt"), dd = document.createElement("dd");
    const kbd = document.createElement("kbd");
    kbd.textContent = key;
    dt.append(kbd);
    dd.textContent = words[app.ui.lang];
    list.append(dt, dd);
  }
  if (app.controls && app.scene) { app.controls.strings = t(); app.controls.build(app.scene, app.ui.lang); }
  $("#plot-light").replaceChildren();   // rebuilt in the new language at the next draw
  showProbe(app.probe ? app.probe.values : null, app.scene, app.probe ? app.probe.pixel8 : null);
}

// ------------------------------------------------------------------------------------------
// Speed against accuracy, here and now; and the charts of build.py bench.

const one = new Uint8Array(4);

function runMeasure() {
  const { w, h } = canvasSize();
  app.renderer.resize(w, h);
  const details = DETAILS[app.scene.mesh.shape];
  const points = measure(app.scene, {
    details,
    draw: (s) => app.renderer.draw(s, ensureMesh(s), [0, 0, w, h], { defines: shaderDefines(s, true) }),
    read: () => app.renderer.readPixels(),
    // gl.finish() may return before the GPU process is done; reading a pixel back cannot
    finish: () => { const gl = app.renderer.gl; gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one); },
  });
  const table = $("#speed-table");
  table.replaceChildren();
  const head = document.createElement("tr");
  for (const c of ["detail", "vertex ms", "vertex max error", "fragment ms", "fragment max error"]) {
    const th = document.createElement("th"); th.textContent = c; head.append(th);
  }
  table.append(head);
  for (const d of details) {
    const tr = document.createElement("tr");
    const cells = [String(d)];
    for (const sh of ["vertex", "fragment"]) {
      const p = points.find((q) => q.shading === sh && q.detail === d);
      cells.push(p.frame_ms.toFixed(2), `${p.max_error}/255${p.meets ? " ✓" : ""}`);
    }
    for (const c of cells) { const td = document.createElement("td"); td.textContent = c; tr.append(td); }
    table.append(tr);
  }
  const result = choose(points);
  $("#speed-result").textContent = `${t().chosen}: ${result.why} (${app.rendererName}, ${w}x${h})`;
  api.speed = { points, ...result };
  draw();
  return result;
}

function runAuto() {
  const { best, why } = runMeasure();
  if (best) {
    app.scene.shading = best.shading;
    app.scene.mesh.detail = best.detail;
    app.controls.sync();
    changed(["shading"]);
  }
  api.auto = { best, why };
}

async function loadBenchCharts() {
  try {
    const r = await fetch("bench/bench.json");
    if (!r.ok) return;
    const bench = await r.json();
    const m = bench.machine;
    $("#bench-machine").textContent = `${m.renderer_full}, ${m.cpus} CPUs${m.quick ? " (quick run)" : ""}: ` +
      Object.entries(bench.studies).map(([k, v]) => `${k}: ${v.auto_why}`).join("; ") +
      ". Vertex shading stops paying at: " + Object.entries(bench.scaling.crossover_triangles_by_size)
        .map(([size, n]) => `${size}x${size}: ${n === null ? "never, up to the finest mesh" : `${n} triangles`}`).join(", ") + ".";
    const box = $("#bench-charts");
    box.replaceChildren(...[...Object.keys(bench.studies), "scaling"].map((name) => {
      const img = document.createElement("img");
      img.src = `bench/${name}.png`;
      img.alt = name;
      img.className = "chart";
      return img;
    }));
  } catch (e) { /* no bench yet: the panel measures live only */ }
}

function toggleTerm(term) { app.scene.terms[term] = !app.scene.terms[term]; app.controls.sync(); changed(["terms", term]); }

function setView(view) { app.ui.view = view; $("#view-mode").value = view; $("#compare-box").hidden = view !== "split"; app.probe = null; changed(); }

function onKey(e) {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  if (e.target.closest && e.target.closest("input, select, textarea")) return;
  const k = e.key.toLowerCase();
  const actions = {
    a: () => toggleTerm("ambient"), d: () => toggleTerm("diffuse"), s: () => toggleTerm("specular"), e: () => toggleTerm("emission"),
    v: () => { app.scene.shading = app.scene.shading === "vertex" ? "fragment" : "vertex"; app.controls.sync(); changed(["shading"]); },
    b: () => { app.scene.specular_model = app.scene.specular_model === "phong" ? "blinn-phong" : "phong"; app.controls.sync(); changed(["specular_model"]); },
    m: () => { app.scene.mesh.shape = SHAPES[(SHAPES.indexOf(app.scene.mesh.shape) + 1) % SHAPES.length]; changed(["mesh", "shape"]); },
    1: () => setView("single"), 2: () => setView("split"), 3: () => setView("terms"), 4: () => setView("shininess"),
    r: resetCamera, f: toggleFullscreen, g: toggleLarge, l: () => setLanguage(app.ui.lang === "it" ? "en" : "it"),
    h: () => toggleHelp(), "?": () => toggleHelp(),
    escape: () => { toggleHelp(false); app.probe = null; app.ui.probe = null; changed(); },
  };
  if (actions[k]) { e.preventDefault(); actions[k](); }
}

function toggleHelp(show) { const h = $("#help"); h.hidden = show === undefined ? !h.hidden : !show; }
function toggleLarge() { app.ui.large = !app.ui.large; document.body.classList.toggle("large", app.ui.large); requestDraw(); }
function toggleFullscreen() {
  if (document.fullscreenElement) document.exitFullscreen();
  else if (document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(() => {});
}
function setLanguage(lang) { app.ui.lang = lang; $("#language").value = lang; applyLanguage(); requestDraw(); }

function setupPage() {
  $("#view-mode").addEventListener("change", (e) => setView(e.target.value));
  $("#compare").addEventListener("change", (e) => { app.ui.compare = e.target.value; if (e.target.value === "frozen") app.frozen = clone(app.scene); changed(); });
  $("#freeze").addEventListener("click", () => { app.frozen = clone(app.scene); app.ui.compare = "frozen"; $("#compare").value = "frozen"; changed(); });
  $("#resolution").addEventListener("change", (e) => { app.ui.res = e.target.value; app.probe = null; changed(); });
  $("#language").addEventListener("change", (e) => setLanguage(e.target.value));
  $("#reset-camera").addEventListener("click", resetCamera);
  $("#save-image").addEventListener("click", () => { draw(); canvas.toBlob((b) => download("lighting-explorer.png", b), "image/png"); });
  $("#export-scene").addEventListener("click", exportScene);
  $("#import-scene").addEventListener("change", (e) => { if (e.target.files[0]) importScene(e.target.files[0]); e.target.value = ""; });
  $("#copy-link").addEventListener("click", () => {
    saveToUrl();
    setTimeout(() => { (navigator.clipboard ? navigator.clipboard.writeText(location.href) : Promise.reject()).then(() => notify(t().linkCopied), () => notify(location.href)); }, 60);
  });
  $("#fullscreen").addEventListener("click", toggleFullscreen);
  $("#large-text").addEventListener("click", toggleLarge);
  $("#help-button").addEventListener("click", () => toggleHelp());
  $("#help-close").addEventListener("click", () => toggleHelp(false));
  $("#plot-light").addEventListener("change", (e) => { app.ui.light = Number(e.target.value) || 0; requestDraw(); });
  $("#pitfall").addEventListener("change", (e) => { app.ui.pitfall = e.target.value; app.probe = null; changed(); });
  $("#measure").addEventListener("click", () => { try { runMeasure(); } catch (e) { fail(e); } });
  $("#auto").addEventListener("click", () => { try { runAuto(); } catch (e) { fail(e); } });
  $("#tennis-n").addEventListener("input", (e) => { app.ui.tennisN = Number(e.target.value); updatePlots(); });
  $("#tennis-tilt").addEventListener("input", (e) => { app.ui.tilt = Number(e.target.value); updatePlots(); });
  document.addEventListener("keydown", onKey);
  window.addEventListener("resize", requestDraw);
  window.addEventListener("hashchange", () => {
    if (decodeHash(location.hash).sceneText === null) return;
    if (location.href === api.url) return;
    for (const p of applyHash(location.hash)) notify(p, "error");
    loadScene(app.scene);
  });
  canvas.addEventListener("webglcontextlost", (e) => { e.preventDefault(); app.contextLost = true; notify(t().contextLost); });
  canvas.addEventListener("webglcontextrestored", () => {
    app.contextLost = false;
    app.renderer = new Renderer(canvas, app.files);     // programs and buffers anew; the state is kept
    notify(t().contextRestored);
    api.restored = (api.restored || 0) + 1;
    requestDraw();
  });
  setupCanvasInput();
}

function fail(e) {
  api.error = e.message;
  setStatus(e instanceof SceneError || e instanceof WebGLUnavailable ? e.message : `Error: ${e.message}`, true);
  if (!(e instanceof SceneError) && !(e instanceof WebGLUnavailable)) console.error(e);
}

// ------------------------------------------------------------------------------------------

async function main() {
  const [ctx, files, teapotText] = await Promise.all([loadContext(), loadShaderFiles(),
    fetch("data/utah-teapot.txt").then((r) => r.text())]);
  Object.assign(app, { ctx, files, teapot: parseTeapot(teapotText) });
  const problems = [];
  const params = new URLSearchParams(location.search);
  const sceneUrl = params.get("scene");
  app.scene = parseSceneLenient({}, ctx, "default").scene;
  if (sceneUrl) {
    app.ui.res = "scene";     // a scene file is drawn at its own size, as its golden image
    const response = await fetch(sceneUrl);
    if (!response.ok) problems.push(`${sceneUrl}: cannot load the scene file (HTTP ${response.status})`);
    else {
      const r = readSceneText(await response.text(), ctx, sceneUrl, app.ui.lang);
      app.scene = r.scene;
      problems.push(...r.problems);
    }
  }
  if (location.hash) problems.push(...applyHash(location.hash));
  app.initialCamera = clone(app.scene.camera);
  try {
    app.renderer = new Renderer(canvas, files);
  } catch (e) {
    if (e instanceof WebGLUnavailable) {
      document.body.classList.add("no-webgl");
      $("#fatal").textContent = t().noWebGL2;
      $("#fatal").hidden = false;
      api.error = e.message;
      api.ready = true;
      return;
    }
    throw e;
  }
  const dbg = app.renderer.gl.getExtension("WEBGL_debug_renderer_info");
  app.rendererName = dbg ? app.renderer.gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL).replace(/^ANGLE \((.*)\)$/, "$1").split(",").slice(0, 2).join(",") : "WebGL2";
  app.controls = new Controls($("#controls"), ctx, t(), onControl);
  setupPage();
  $("#language").value = app.ui.lang;
  $("#view-mode").value = app.ui.view;
  $("#compare").value = app.ui.compare;
  $("#compare-box").hidden = app.ui.view !== "split";
  $("#resolution").value = app.ui.res;
  $("#pitfall").value = app.ui.pitfall;
  loadBenchCharts();
  document.body.classList.toggle("large", app.ui.large);
  applyLanguage();
  app.controls.strings = t();
  app.controls.build(app.scene, app.ui.lang);
  if (!app.renderer.fragmentHighp) notify(t().highpMissing, "error");
  for (const p of problems) notify(p, "error");
  api.error = problems[0] || null;
  draw();
  const probe = decodeHash(location.hash).ui.probe;
  if (probe && /^\d+,\d+$/.test(probe)) { const [x, y] = probe.split(",").map(Number); if (x < canvas.width && y < canvas.height) probeAt(x, y); }
  setStatus(`${app.scene.mesh.shape}, ${app.scene.shading}, ${app.scene.specular_model}`);
  Object.assign(api, {
    scene: app.scene, app, meshes: () => app.meshes,
    get mesh() { return app.meshes.get(meshKey(app.scene)); },
    renderer: app.renderer,
    // RGBA of the canvas, row 0 at the top, as base64 (a quarter-million numbers cross to a
    // test harness much faster as one string).
    readPixels: () => {
      draw();
      const p = app.renderer.readPixels();
      let bin = "";
      for (let i = 0; i < p.data.length; i += 0x8000) bin += String.fromCharCode.apply(null, p.data.subarray(i, i + 0x8000));
      return { width: p.width, height: p.height, base64: btoa(bin) };
    },
    draw: () => draw(),
    measure: () => runMeasure(),
    ready: true,
  });
}

main().catch((e) => { fail(e); api.ready = true; });
