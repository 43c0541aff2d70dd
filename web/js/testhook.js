// testhook.js: window.lightingExplorer, what the tests (and a curious student in the console) can
// reach. This is the one module that writes it, and it holds nothing of its own: every entry
// reads the page's rooms (the store, the frame, the panels, io) at the moment it is asked.
import { log } from "./ui/messages.js";
import { SETTINGS } from "./scene/settings.js";

// RGBA of the canvas as the store is now, row 0 at the top, deflated (the browser's own raw
// deflate) and then base64: a drawing is mostly runs of one colour, so a 2.6-MB canvas crosses to a
// test harness as tens of kilobytes (zlib.decompress(data, -15) in Python undoes it).
async function readPixels(frame) {
  frame.drawNow();
  const p = frame.renderer.readPixels();
  const deflated = new Blob([p.data]).stream().pipeThrough(new CompressionStream("deflate-raw"));
  const bytes = new Uint8Array(await new Response(deflated).arrayBuffer());
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return { width: p.width, height: p.height, deflated: btoa(bin) };
}

// rooms: {store, frame, meshes, probe, plots, speed, io} once the page is built, else null;
// ready: the page has drawn (or given up).
export function exposeHook(rooms = null, ready = false) {
  const entries = { ready: () => ready, error: () => log.error, messages: () => log.texts, settings: () => SETTINGS };
  if (rooms) {
    const { store, frame, meshes, probe, plots, speed, io, lesson, history, exercises } = rooms;
    Object.assign(entries, {
      scene: () => store.scene,
      uniforms: () => frame.uniforms,
      renderer: () => frame.renderer,
      restored: () => frame.restored,
      probe: () => probe.found,
      tennis: () => plots.tennis,
      speed: () => speed.speed,
      auto: () => speed.auto,
      exported: () => io.exported,
      url: () => io.url,
      mesh: () => meshes.get(meshes.keyOf(store.scene)),
      meshes: () => () => meshes.all(),
      readPixels: () => () => readPixels(frame),
      viewSize: () => frame.size,
      adaptive: () => frame.adaptive,   // the adaptive resolution's rule (view/adaptive.js): a test tells it the frames' intervals   // [w, h]: the view's pixels (the drawing buffer is smaller while something moves)
      panels: () => frame.panels.map((p) => ({ rect: p.rect, label: p.label })),   // the last frame's, in the canvas's pixels
      draw: () => () => frame.drawNow(),
      measure: () => () => speed.runMeasure(),
      ui: () => store.ui,
      rendererName: () => frame.rendererName,
      step: () => store.ui.step,
      lesson: () => lesson.steps.map((s) => ({ file: s.file, panel: s.panel, controls: s.controls, ui: s.ui, title: s.title })),
      status: () => document.querySelector("#status").textContent,
      history: () => history.steps,
      exercises: () => exercises.kinds,   // each kind's room (exercises/<kind>.js): what it exposes to a test
    });
  }
  const hook = {};
  for (const [name, get] of Object.entries(entries)) Object.defineProperty(hook, name, { get, enumerable: true });
  window.lightingExplorer = hook;
}
