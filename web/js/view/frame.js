// view/frame.js: the picture. It holds the renderer (made anew after a lost WebGL context; the state
// is the store's, so nothing else is lost) and draws the frame: the view's panels (view/views.js), each
// with its mesh's edges over it where the wireframe is on, at most once per animation frame however many changes came. A frame draws
// and does nothing else: plots, overlays, the URL and the panels follow the store themselves.
import { Renderer } from "../gl/renderer.js";
import { createFrameTimer } from "../gl/frame-time.js";
import { shaderDefines } from "../gl/uniforms.js";
import { wordsIn } from "../ui/i18n.js";
import { canvasLayout, panels } from "./views.js";
import { redrawnBy } from "../scene/settings.js";
import { createAdaptive, watchMovement } from "./adaptive.js";
import { embedded } from "../ui/embed.js";

// The store's topics that change the picture.
const DRAWN = ["scene", "frozen", "target", "aside", ...redrawnBy("frame")];
const GAP_MS = 250;   // a longer interval between two frames while something moves is a pause, not a frame's cost

// The #defines a panel is drawn with: the scene's, specialized (gl/uniforms.js), and the pitfall's
// where the panel draws it (view/views.js panels).
export const panelDefines = (p) => shaderDefines(p.scene, true).concat(p.defines);

// The GPU's name as WebGL tells it, shortened: "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device
// (Subzero) (0x0000C0DE)), SwiftShader driver)" -> "SwiftShader Device (Subzero)"; Firefox's class
// of renderer kept whole: "llvmpipe, or similar" -> "llvmpipe (or similar)".
export function shortRendererName(full) {
  const similar = full.match(/^(.+), or similar$/);
  if (similar) return `${shortRendererName(similar[1])} (or similar)`;
  let s = full.replace(/^ANGLE \((.*)\)$/, "$1");
  const parts = s.split(/,\s*(?![^()]*\))/);            // commas outside parentheses
  s = parts.length > 1 ? parts[1] : parts[0];
  s = s.replace(/\s*\(0x[0-9a-f]+\)/gi, "").trim();         // device ids
  const api = s.match(/^(?:Vulkan|OpenGL(?: ES)?|Direct3D\d*|Metal)[\s\d.]*\((.*)\)$/);
  return (api ? api[1] : s) || full;
}

// The width the stage's children beside the view take (with their gaps) where the stage is a row
// (step 8's table of materials, style.css); 0 where they sit above or under it.
function besideWidth(stage, wrap) {
  const style = getComputedStyle(stage);
  if (style.display !== "flex" || !style.flexDirection.startsWith("row")) return 0;
  const gap = parseFloat(style.columnGap) || 0;
  return [...stage.children].filter((e) => e !== wrap && e.getClientRects().length).reduce((w, e) => w + e.getBoundingClientRect().width + gap, 0);
}

// The renderer's name, honestly: gl.RENDERER where it names the GPU (Firefox, which deprecates the
// debug extension), else the debug extension's, except WebKit's "Apple GPU", which it says of every
// GPU: off Apple's machines WebKit's own "WebKit WebGL" is the true answer.
const GENERIC = ["WebKit WebGL", "Mozilla"];
export function rendererName(gl) {
  const plain = gl.getParameter(gl.RENDERER);
  if (plain && !GENERIC.includes(plain)) return shortRendererName(plain);
  const dbg = gl.getExtension("WEBGL_debug_renderer_info");
  const full = dbg && gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL);
  if (!full || (full === "Apple GPU" && !/Mac|iPhone|iPad/.test(navigator.platform))) return plain || "WebGL2";
  return shortRendererName(full);
}

// onError(e) for a frame that failed; onLost(), onRestored() for the WebGL context. Throws
// WebGLUnavailable where the browser has no WebGL2.
// onBusy(true) before a large mesh is built, onBusy(false) once it is drawn.
export function createFrame({ canvas, files, store, meshes, onError, onLost, onRestored, onBusy = () => {} }) {
  let renderer = new Renderer(canvas, files);
  let timer = null;                // made with the first frame (createFrameTimer asks the GPU process)
  let lost = false, pending = false, restored = 0;
  const drawnListeners = [];
  // reduced: the last frame's {w, h} where it was drawn smaller; moving: its {at, scale} where it was drawn while something moved
  const last = { panels: [], uniforms: undefined, reduced: null, moving: null };
  let name = null;
  let size = [canvas.width, canvas.height];   // the canvas in the view's pixels (the layout's), whatever the buffer drawn while moving
  // While something moves, a lower resolution that keeps the frame in its budget (view/adaptive.js);
  // not while a probe is kept (its numbers and its pixel are the full picture's) or where `adapt` is off.
  const adaptive = createAdaptive({ enabled: () => store.ui.adapt && !store.ui.probe,
    onRest: () => { if (!store.ui.playing) store.catchUp(); if (last.reduced) request(); } });   // (a frame slower than REST_MS while the animation plays is no rest: the panels stay paced)
  // During a drag or the animation the panels beside the view follow at most every PACE_MS (store.js),
  // where `adapt` is on; they catch up when the pointer lets go or the animation stops.
  store.paceWhile(() => store.ui.adapt && (store.ui.playing || adaptive.dragging));
  store.subscribe(["playing"], () => { if (!store.ui.playing) store.catchUp(); });
  const moving = () => { if (store.ui.playing) adaptive.moved(); return adaptive.scale < 1; };

  // The canvas sized for the store's view (a drawing buffer that changes size is cleared). On a
  // wide page the stage has a height of its own (layout.css) and the view fills it; on a narrow
  // one the page scrolls, and the view takes its width and at most 60 % of the window's height;
  // embedded in a deck's frame (ui/embed.js) the view fills the frame at any size.
  function applyLayout() {
    const stage = canvas.closest(".stage"), wrap = canvas.parentElement;
    const box = stage.getBoundingClientRect();
    const fills = window.innerWidth > 820 || embedded();
    // The room left by whatever else the stage shows: beside the view (step 8's table, style.css) its
    // width, above or under it its height.
    const besideW = besideWidth(stage, wrap);
    const others = besideW ? 0 : [...stage.children].filter((e) => e !== wrap).reduce((h, e) => h + e.getBoundingClientRect().height, 0);
    const roomH = fills ? box.height - others : Math.min(box.width * 0.75, window.innerHeight * 0.6);
    const layout = canvasLayout(store.ui, store.scene, box.width - besideW, roomH, window.devicePixelRatio);
    // the drawing buffer keeps the smaller picture of a frame drawn while moving (resizing clears it)
    // until the next frame; the canvas's size in the view's pixels stays the layout's (size below)
    const smaller = last.reduced && last.reduced.of[0] === layout.w && last.reduced.of[1] === layout.h;
    if (!smaller) { renderer.resize(layout.w, layout.h); last.reduced = null; }
    size = [layout.w, layout.h];
    canvas.style.width = `${layout.css[0]}px`;
    canvas.style.height = `${layout.css[1]}px`;
    canvas.parentElement.style.width = `${layout.css[0]}px`;
    // Where no surface is the canvas holds alpha 0 (the goldens' coverage): what shows through
    // is the scene's background, as in the saved image (the compared panels share the scene's).
    const [r, g, b] = store.scene.image.background.map((c) => Math.round(255 * c));
    canvas.style.backgroundColor = `rgb(${r}, ${g}, ${b})`;
    return layout;
  }

  // A frame at full resolution; with `reducible`, at the adaptive scale while something moves: the
  // canvas's drawing buffer made smaller and stretched by the page over the same place (the GPU
  // draws and the browser composites fewer pixels; the panels' places stay the full canvas's).
  function drawNow(reducible = false) {
    pending = false;
    if (lost) return;
    const { w, h } = applyLayout();
    const list = panels(store, w, h, wordsIn(store.ui.lang), store.aside);
    const k = reducible ? adaptive.scale : 1;
    const [dw, dh] = k < 1 ? [Math.max(1, Math.round(w * k)), Math.max(1, Math.round(h * k))] : [w, h];
    const drawn = k < 1 ? panels(store, dw, dh, wordsIn(store.ui.lang), store.aside) : list;
    timer = timer || createFrameTimer(renderer.gl, (ms, measured) => adaptive.learn(ms, measured));
    const drawnScale = k < 1 ? Math.sqrt((dw * dh) / (w * h)) : 1;
    timer.begin(drawnScale);          // the sample, when it comes, is of this frame's scale
    // the interval from the last frame while it moves: what that frame really cost (view/adaptive.js)
    const now = performance.now();
    if (adaptive.moving && last.moving && now - last.moving.at < GAP_MS) adaptive.gap(now - last.moving.at, last.moving.scale);
    last.moving = adaptive.moving ? { at: now, scale: drawnScale } : null;
    renderer.resize(dw, dh);
    last.reduced = k < 1 ? { w: dw, h: dh, of: [w, h] } : null;
    // Clear once: one panel over the whole canvas clears its own rectangle as it draws.
    const whole = drawn.length === 1 && drawn[0].scissor.every((v, i) => v === [0, 0, dw, dh][i]);
    if (!whole) renderer.clear(store.scene.image.background);
    for (const p of drawn) {
      const key = meshes.ensure(renderer, p.scene);
      const values = renderer.draw(p.scene, key, p.rect, { defines: panelDefines(p), background: p.scene.image.background, scissor: p.scissor });
      if (store.ui.wire) renderer.drawWire(p.scene, key, p.rect, { scissor: p.scissor });
      if (list.length === 1) last.uniforms = values;
    }
    timer.end();
    last.panels = list;
    const stats = { ...timer.reading, panels: list.length, w, h, reduced: last.reduced && { w: dw, h: dh } };
    for (const fn of drawnListeners) fn(stats);
  }

  function request() {
    if (pending) return;
    pending = true;
    const draw = () => { try { drawNow(moving()); } catch (e) { onError(e); } };
    requestAnimationFrame(() => {
      if (!pending) return;             // drawn already, on demand
      if (!meshes.large(store.scene)) { draw(); return; }
      // A large mesh to build: say so, and build once that is painted (a task after this frame).
      onBusy(true);
      setTimeout(() => { if (pending) draw(); onBusy(false); }, 0);
    });
  }

  // The view drawn now at w x h pixels (a slide, view/snapshot.js): the canvas holds it until the
  // next frame, which gives it the page's size back.
  function drawAt(w, h) {
    store.flush();
    renderer.resize(w, h);
    renderer.clear(store.scene.image.background);
    for (const p of panels(store, w, h, wordsIn(store.ui.lang))) {
      const key = meshes.ensure(renderer, p.scene);
      renderer.draw(p.scene, key, p.rect, { defines: panelDefines(p), background: p.scene.image.background, scissor: p.scissor });
      if (store.ui.wire) renderer.drawWire(p.scene, key, p.rect, { scissor: p.scissor });
    }
    pending = false;
    request();
  }

  // Draw now if a change waits for its frame: the canvas as the store is now (with `full`, at full
  // resolution: drawn again if the last frame was not).
  function flush({ full = false } = {}) {
    store.flush();
    if (pending || (full && last.reduced)) drawNow(!full && moving());
  }

  store.subscribe(DRAWN, request);
  window.addEventListener("resize", request);
  watchMovement(window, adaptive.moved, () => { adaptive.released(); store.catchUp(); });
  canvas.addEventListener("webglcontextlost", (e) => { e.preventDefault(); lost = true; onLost(); });
  canvas.addEventListener("webglcontextrestored", () => {
    lost = false;
    renderer = new Renderer(canvas, files);    // programs and buffers anew; the state is kept
    timer = null;
    restored += 1;
    onRestored();
    request();
  });

  // The panels of a w x h canvas with no side set aside (default: the canvas as it is, the view's pixels).
  const wholePanels = (w = size[0], h = size[1]) => panels(store, w, h, wordsIn(store.ui.lang));

  // The view as a fresh page lays it out, where the open drawer narrows it (on a wide page a column of
  // its own, layout.css) or a question's box has a side of it set aside: {w, h, panels} in the canvas
  // of the room with the drawer closed (its column and one gap given back to the view, the height as
  // now), the whole canvas's panels; null where neither changes anything. A link names it.
  function linkView() {
    const drawer = canvas.ownerDocument.querySelector(".layout > .drawer.open");
    if (!drawer || getComputedStyle(drawer).position === "fixed") {
      if (!store.aside) return null;
      return { w: size[0], h: size[1], panels: wholePanels() };
    }
    const stage = canvas.closest(".stage");
    const roomW = stage.getBoundingClientRect().width - besideWidth(stage, canvas.parentElement), roomH = parseFloat(canvas.style.height);
    const gap = parseFloat(getComputedStyle(drawer.parentElement).columnGap) || 0;
    const { w, h } = canvasLayout(store.ui, store.scene, roomW + drawer.getBoundingClientRect().width + gap, roomH, window.devicePixelRatio);
    return { w, h, panels: panels(store, w, h, wordsIn(store.ui.lang)) };
  }

  return {
    request, drawNow, drawAt, flush, applyLayout, linkView, wholePanels,
    get rendererName() { return name || (name = rendererName(renderer.gl)); },
    get moving() { return adaptive.moving; },   // something moves (view/adaptive.js): the URL waits
    get adaptive() { return adaptive; },      // the adaptive resolution's rule (view/adaptive.js)
    afterDraw(fn) { drawnListeners.push(fn); },   // fn({ms, method, fps, samples, panels}) after each frame (gl/frame-time.js)
    get frameTime() { return timer && { ...timer.reading, panels: last.panels.length, reduced: last.reduced && { w: last.reduced.w, h: last.reduced.h } }; },
    get size() { return size; },              // [w, h]: the canvas in the view's pixels, where a pointer's pixel is counted
    get renderer() { return renderer; },
    get panels() { return last.panels; },     // the panels of the last frame, as drawn
    get uniforms() { return last.uniforms; }, // the uniforms of the last single-panel frame
    get restored() { return restored; },      // how many times the context came back
  };
}
