// panels/speed.js: speed against accuracy, here and now (panels/speed-measure.js). "Measure here" times every
// method at the study's details of the mesh in view on this device and holds each picture to
// fragment shading on the finest mesh; "auto" applies the cheapest within 1/255. Beside it the
// charts of build.py bench (web/bench/), and the frame time in the view's bar. A measurement runs
// one point per task with its progress shown; "cancel" or Esc (ui/keys.js) stops it, and nothing is applied.
import { CONTRACT } from "../scene/contract.js";
import { say, valueWords } from "../ui/i18n.js";
import { choose, DETAILS, measure } from "./speed-measure.js";
import { shaderDefines } from "../gl/uniforms.js";
import { fail } from "../ui/messages.js";
import { clone } from "../core/values.js";

const METHODS = CONTRACT.shading_methods;

export function createSpeedPanel({ store, frame, meshes, boxes }) {
  const { table, result, machine, charts, frameTime, measureButton, autoButton, busy, progress, step, cancelButton } = boxes;
  const words = (key, args) => say(store.ui.lang, key, args);
  const one = new Uint8Array(4);
  let speed, auto, measured = null, bench = null, lastFrame = null, running = null;
  // Between two points: the view as the store is (the last point drew over it), then a frame.
  const between = () => { frame.drawNow(); return new Promise((go) => requestAnimationFrame(() => setTimeout(go, 0))); };

  function showBusy(done, total) {
    busy.hidden = running === null;
    measureButton.disabled = autoButton.disabled = running !== null;
    if (running === null) return;
    progress.max = total;
    progress.value = done;
    step.textContent = words("measureStep", { done, total });
  }

  // The measurement, to its end: the choice (panels/speed-measure.js choose()), or null where it was cancelled.
  async function runMeasure() {
    if (running) return null;                      // one at a time
    const { w, h } = frame.applyLayout();
    const renderer = frame.renderer;
    const scene = clone(store.scene);              // the scene as it was asked for, whatever changes meanwhile
    const details = DETAILS[scene.mesh.shape];
    const run = running = { cancelled: false };
    showBusy(0, CONTRACT.shading_methods.length * details.length);
    let points;
    try {
      points = await measure(scene, {
        details, between,
        draw: (s) => renderer.draw(s, meshes.ensure(renderer, s), [0, 0, w, h], { defines: shaderDefines(s, true) }),
        read: () => renderer.readPixels(),
        // gl.finish() may return before the GPU process is done; reading a pixel back cannot
        finish: () => { const gl = renderer.gl; gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one); },
        onPoint: showBusy,
        cancelled: () => run.cancelled || renderer !== frame.renderer,
      });
    } finally {
      running = null;
      showBusy();
      frame.drawNow();
    }
    if (!points) { result.textContent = words("measureCancelled"); return null; }
    const chosen = choose(points);
    speed = { points, ...chosen };
    measured = { details, points, why: chosen.why, chosen, size: `${w}x${h}` };
    showMeasured();
    return chosen;
  }

  function cancel() { if (running) running.cancelled = true; }

  async function runAuto() {
    const chosen = await runMeasure();
    if (!chosen) return;                           // cancelled: nothing applied
    const { best, why } = chosen;
    if (best) {
      store.editScene(["shading"], best.shading);
      store.editScene(["mesh", "detail"], best.detail);
    }
    auto = { best, why };
  }

  function cells(tag, texts) {
    const tr = document.createElement("tr");
    for (const text of texts) { const c = document.createElement(tag); c.textContent = text; tr.append(c); }
    return tr;
  }

  function showMeasured() {
    if (!measured) return;
    const head = [words("speedDetail")];
    for (const m of METHODS) { const method = words(`method.${m}`); head.push(words("speedMs", { method }), words("speedError", { method })); }
    table.replaceChildren(cells("th", head), ...measured.details.map((d) => {
      const row = [String(d)];
      for (const method of METHODS) {
        const p = measured.points.find((q) => q.shading === method && q.detail === d);
        row.push(p.frame_ms.toFixed(2), `${p.max_error}/255${p.meets ? " ✓" : ""}`);
      }
      return cells("td", row);
    }));
    result.textContent = `${words("chosen")}: ${verdict(measured.chosen)} (${frame.rendererName}, ${measured.size})`;
  }

  async function loadBench() {
    try {
      const r = await fetch("bench/bench.json");
      if (!r.ok) return;
      bench = await r.json();
    } catch (e) { return; }   // no bench yet: the panel measures live only
    charts.replaceChildren(...[...Object.keys(bench.studies), "scaling"].map((name) => {
      const img = document.createElement("img");
      img.src = `bench/${name}.png`;
      img.alt = studyName(name);
      img.dataset.study = name;
      img.className = "chart";
      return img;
    }));
    showBench();
  }

  // The choice and its reason in the page's language, from choose()'s result (panels/speed-measure.js).
  function verdict({ best, cheapest, others }) {
    if (!best) return words("verdictNone");
    const lang = store.ui.lang;
    const how = (method) => valueWords(lang, "shading", method, CONTRACT);
    const at = (p) => ({ method: how(p.shading), detail: p.detail, ms: p.frame_ms.toFixed(2) });
    let text = words("verdictBest", at(best));
    if (cheapest && best !== cheapest) text += words("verdictCheapest", at(cheapest));
    for (const { method, point } of others) {
      text += point ? words("verdictRival", at(point)) : words("verdictNoRival", { method: how(method) });
    }
    return text;
  }

  // A study of bench.json in the page's words: its name, and its choice as the page makes it.
  function studyWords(name, study) {
    const points = study.points.filter((p) => p.specular_model === study.auto.specular_model);
    return `${studyName(name)}: ${verdict(choose(points))}`;
  }

  const studyName = (name) => words(`study.${name}`);

  function showBench() {
    if (!bench) return;
    const m = bench.machine;
    const crossovers = Object.entries(bench.scaling.crossover_triangles_by_size)
      .map(([size, n]) => `${size}x${size}: ${n === null ? words("benchNever") : words("benchTriangles", { n })}`).join(", ");
    machine.textContent = words("benchMachine", {
      renderer: m.renderer_full, cpus: m.cpus, quick: m.quick ? words("benchQuick") : "",
      studies: Object.entries(bench.studies).map(([k, v]) => studyWords(k, v)).join("; "), crossovers,
    });
  }

  // After each frame: how long a frame takes and how that was measured (gl/frame-time.js), the
  // page's frames per second, how many panels, on what.
  function showFrameTime(stats) {
    lastFrame = stats || lastFrame;
    if (!lastFrame) return;
    const f = lastFrame;
    const ms = f.ms === null ? words("frameWaiting") : `${f.ms.toFixed(1)} ms`;
    const how = f.method === "gpu" ? words("frameGpu") : words("frameSync");
    const rate = f.fps > 0 ? `${f.fps.toFixed(0)} ${words("fps")}` : words("frameIdle");   // no frame drawn in the last second
    const reduced = f.reduced ? ` · ${words("frameReduced", f.reduced)}` : "";   // view/adaptive.js
    frameTime.textContent = `${words("frame")}: ${ms} (${how}) · ${rate} (${f.panels}×, ${frame.rendererName})${reduced}`;
    frameTime.dataset.reduced = f.reduced ? `${f.reduced.w}x${f.reduced.h}` : "";
    frameTime.dataset.ms = f.ms === null ? "" : String(f.ms);
    frameTime.dataset.method = f.method;
  }

  measureButton.addEventListener("click", () => { runMeasure().catch(fail); });
  autoButton.addEventListener("click", () => { runAuto().catch(fail); });
  cancelButton.addEventListener("click", cancel);
  store.subscribe(["lang"], () => {
    showMeasured(); showBench(); showFrameTime();
    if (running) step.textContent = words("measureStep", { done: progress.value, total: progress.max });
    for (const img of charts.querySelectorAll("img[data-study]")) img.alt = studyName(img.dataset.study);
  });
  setInterval(() => { if (lastFrame) showFrameTime(frame.frameTime); }, 1000);   // fps falls when nothing is drawn
  loadBench();

  return {
    runMeasure, showFrameTime, cancel,
    get speed() { return speed; },
    get auto() { return auto; },
  };
}
