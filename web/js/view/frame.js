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

// The store's topics that change the picture.
const DRAWN = ["scene", "frozen", "target", ...redrawnBy("frame")];

// The #defines a panel is drawn with: the scene's, specialized (gl/uniforms.js), and the pitfall's
// where the panel draws it (view/views.js panels).
export const panelDefines = (p) => shaderDefines(p.scene, true).concat(p.defines);

// The GPU's name as WebGL tells it, shortened: "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device
// (Subzero) (0x0000C0DE)), SwiftShader driver)" -> "SwiftShader Device (Subzero)".
export function shortRendererName(full) {
  let s = full.replace(/^ANGLE \((.*)\)$/, "$1");
  const parts = s.split(/,\s*(?![^()]*\))/);            // commas outside parentheses
  s = parts.length > 1 ? parts[1] : parts[0];
  s = s.replace(/\s*\(0x[0-9a-f]+\)/gi, "").trim();         // device ids
  const api = s.match(/^(?:Vulkan|OpenGL(?: ES)?|Direct3D\d*|Metal)[\s\d.]*\((.*)\)$/);
  return (api ? api[1] : s) || full;
}

function rendererName(gl) {
  const dbg = gl.getExtension("WEBGL_debug_renderer_info");
  if (!dbg) return "WebGL2";
  return shortRendererName(gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL));
}

// onError(e) for a frame that failed; onLost(), onRestored() for the WebGL context. Throws
// WebGLUnavailable where the browser has no WebGL2.
// onBusy(true) before a large mesh is built, onBusy(false) once it is drawn.
export function createFrame({ canvas, files, store, meshes, onError, onLost, onRestored, onBusy = () => {} }) {
  let renderer = new Renderer(canvas, files);
  let timer = null;                // made with the first frame (createFrameTimer asks the GPU process)
  let lost = false, pending = false, restored = 0;
  const drawnListeners = [];
  const last = { panels: [], uniforms: undefined };
  let name = null;

  // The canvas sized for the store's view (a drawing buffer that changes size is cleared). On a
  // wide page the stage has a height of its own (layout.css) and the view fills it; on a narrow
  // one the page scrolls, and the view takes its width and at most 60 % of the window's height.
  function applyLayout() {
    const stage = canvas.closest(".stage"), wrap = canvas.parentElement;
    const box = stage.getBoundingClientRect();
    const fills = window.innerWidth > 820;
    // The room left by whatever else the stage shows (nothing now; a caption above it once cut the view).
    const others = [...stage.children].filter((e) => e !== wrap).reduce((h, e) => h + e.getBoundingClientRect().height, 0);
    const roomH = fills ? box.height - others : Math.min(box.width * 0.75, window.innerHeight * 0.6);
    const layout = canvasLayout(store.ui, store.scene, box.width, roomH, window.devicePixelRatio);
    renderer.resize(layout.w, layout.h);
    canvas.style.width = `${layout.css[0]}px`;
    canvas.style.height = `${layout.css[1]}px`;
    canvas.parentElement.style.width = `${layout.css[0]}px`;
    // Where no surface is the canvas holds alpha 0 (the goldens' coverage): what shows through
    // is the scene's background, as in the saved image (the compared panels share the scene's).
    const [r, g, b] = store.scene.image.background.map((c) => Math.round(255 * c));
    canvas.style.backgroundColor = `rgb(${r}, ${g}, ${b})`;
    return layout;
  }

  function drawNow() {
    pending = false;
    if (lost) return;
    const { w, h } = applyLayout();
    const list = panels(store, w, h, wordsIn(store.ui.lang));
    timer = timer || createFrameTimer(renderer.gl);
    timer.begin();
    // Clear once: one panel over the whole canvas clears its own rectangle as it draws.
    const whole = list.length === 1 && list[0].scissor.every((v, i) => v === [0, 0, w, h][i]);
    if (!whole) renderer.clear(store.scene.image.background);
    for (const p of list) {
      const key = meshes.ensure(renderer, p.scene);
      const values = renderer.draw(p.scene, key, p.rect, { defines: panelDefines(p), background: p.scene.image.background, scissor: p.scissor });
      if (store.ui.wire) renderer.drawWire(p.scene, key, p.rect, { scissor: p.scissor });
      if (list.length === 1) last.uniforms = values;
    }
    timer.end();
    last.panels = list;
    const stats = { ...timer.reading, panels: list.length, w, h };
    for (const fn of drawnListeners) fn(stats);
  }

  function request() {
    if (pending) return;
    pending = true;
    const draw = () => { try { drawNow(); } catch (e) { onError(e); } };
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

  // Draw now if a change waits for its frame: the canvas as the store is now.
  function flush() {
    store.flush();
    if (pending) drawNow();
  }

  store.subscribe(DRAWN, request);
  window.addEventListener("resize", request);
  canvas.addEventListener("webglcontextlost", (e) => { e.preventDefault(); lost = true; onLost(); });
  canvas.addEventListener("webglcontextrestored", () => {
    lost = false;
    renderer = new Renderer(canvas, files);    // programs and buffers anew; the state is kept
    timer = null;
    restored += 1;
    onRestored();
    request();
  });

  return {
    request, drawNow, drawAt, flush, applyLayout,
    get rendererName() { return name || (name = rendererName(renderer.gl)); },
    afterDraw(fn) { drawnListeners.push(fn); },   // fn({ms, method, fps, samples, panels}) after each frame (gl/frame-time.js)
    get frameTime() { return timer && { ...timer.reading, panels: last.panels.length }; },
    get renderer() { return renderer; },
    get panels() { return last.panels; },     // the panels of the last frame, as drawn
    get uniforms() { return last.uniforms; }, // the uniforms of the last single-panel frame
    get restored() { return restored; },      // how many times the context came back
  };
}
