// common.js: what both sides of the peer benchmark share: the scene (validated by the page's own
// scene.js), the mesh (the page's own geometry.js), the timing loop and the read-back. The side
// (here.js: this page's renderer; threeside.js: three.js MeshPhongMaterial) only draws a frame.
import { loadContext, parseScene } from "/js/scene/scene.js";
import { buildMesh, parseTeapot } from "/js/mesh/shapes.js";

const side = new URLSearchParams(location.search).get("side");
const canvas = document.querySelector("#view");

// Read one pixel back: the GPU process must have drawn the frame (gl.finish returns early).
function syncer(gl) {
  const px = new Uint8Array(4);
  return () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
}

// Warm up, then `batches` batches of up to `frames` frames, every frame waited for by a pixel
// read; a batch's figure is its mean frame time. Slow points get fewer frames a batch (at least
// minFrames) so that a batch stays near budgetMs: frames_per_batch says how many were drawn.
function timeFrames(frame, gl, { batches, frames, warmup, minFrames, budgetMs }) {
  const sync = syncer(gl);
  const warm = [];
  for (let i = 0; i < warmup; i++) {
    const t0 = performance.now();
    frame(); sync();
    warm.push(performance.now() - t0);
  }
  const estimate = Math.max(warm[warm.length - 1], 0.05);
  const n = Math.max(minFrames, Math.min(frames, Math.floor(budgetMs / estimate)));
  const batch_ms = [];
  for (let b = 0; b < batches; b++) {
    const t0 = performance.now();
    for (let i = 0; i < n; i++) { frame(); sync(); }
    batch_ms.push((performance.now() - t0) / n);
  }
  const sorted = batch_ms.slice().sort((a, b) => a - b);
  return { median_ms: sorted[Math.floor(sorted.length / 2)], batch_ms, frames_per_batch: n, warmup_ms: warm };
}

// The whole drawing buffer as base64 RGBA, bottom row first (as gl.readPixels gives it).
function readBack(gl) {
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const data = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
  let bin = "";
  for (let i = 0; i < data.length; i += 0x8000) bin += String.fromCharCode.apply(null, data.subarray(i, i + 0x8000));
  return { width: w, height: h, base64: btoa(bin) };
}

function rendererString(gl) {
  const ext = gl.getExtension("WEBGL_debug_renderer_info");
  return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
}

let ctx = null, teapot = null;

// spec: {scene (raw scene file), timing: {...}, variants: [names], image: bool}.
async function loadOnce() {
  if (ctx) return;
  const [c, text] = await Promise.all([loadContext("/"), fetch("/data/utah-teapot.txt").then((r) => r.text())]);
  ctx = c;
  teapot = parseTeapot(text);
}

async function run(spec) {
  await loadOnce();
  const scene = parseScene(spec.scene, ctx, "peer scene");
  const mesh = buildMesh(scene.mesh, teapot);
  canvas.width = scene.image.width;
  canvas.height = scene.image.height;
  const module = side === "three" ? await import("./threeside.js") : await import("./here.js");
  const drawer = await module.makeSide(canvas, scene, mesh, spec.variants || []);
  const timing = timeFrames(drawer.frame, drawer.gl, spec.timing);
  drawer.frame();
  return { side, triangles: drawer.triangles, ...timing, renderer: rendererString(drawer.gl), version: drawer.version, mesh: drawer.mesh,
    image: spec.image ? readBack(drawer.gl) : null, userAgent: navigator.userAgent };
}

// Diagnosis (levers.py): several renderers in one page, each on its own canvas (the page's
// renderer unpatched, each variant, three.js), their batches taken in turn so that a change in
// the machine's load falls on all of them alike. Returns per canvas what run() returns.
async function runInTurn(spec) {
  await loadOnce();
  const scene = parseScene(spec.scene, ctx, "peer scene");
  const mesh = buildMesh(scene.mesh, teapot);
  const here = await import("./here.js"), three = await import("./threeside.js");
  const drawers = [];
  for (const c of spec.canvases) {
    const cv = document.createElement("canvas");
    cv.width = scene.image.width;
    cv.height = scene.image.height;
    cv.style.width = "64px";
    document.body.append(cv);
    drawers.push(await (c.side === "three" ? three : here).makeSide(cv, scene, mesh, c.variants || []));
  }
  const t = spec.timing, out = drawers.map(() => ({ batch_ms: [] }));
  const sync = drawers.map((d) => syncer(d.gl));
  const n = drawers.map((d, i) => {
    const warm = [];
    for (let k = 0; k < t.warmup; k++) { const t0 = performance.now(); d.frame(); sync[i](); warm.push(performance.now() - t0); }
    return Math.max(t.minFrames, Math.min(t.frames, Math.floor(t.budgetMs / Math.max(warm[warm.length - 1], 0.05))));
  });
  for (let b = 0; b < t.batches; b++) {
    drawers.forEach((d, i) => {
      const t0 = performance.now();
      for (let k = 0; k < n[i]; k++) { d.frame(); sync[i](); }
      out[i].batch_ms.push((performance.now() - t0) / n[i]);
    });
  }
  return drawers.map((d, i) => {
    const sorted = out[i].batch_ms.slice().sort((a, b) => a - b);
    d.frame();
    return { ...spec.canvases[i], median_ms: sorted[Math.floor(sorted.length / 2)], batch_ms: out[i].batch_ms,
      frames_per_batch: n[i], triangles: d.triangles, renderer: rendererString(d.gl), image: readBack(d.gl) };
  });
}

window.peer = { ready: true, side, run, runInTurn };
