// panels/speed-measure.js: speed against accuracy, live, in the user's own browser on the user's own GPU.
// For the scene in view, every method (fragment, vertex or flat shading) at a range of mesh details is
// drawn and timed (median of batches of frames, each frame waited for), and its picture held
// to fragment shading on the finest mesh (the stand-in for the truth here; build.py bench holds
// them to the exact surface). "auto" is the cheapest that keeps every pixel within 1/255, or, of
// those as fast as it (within its spread), the least model (contract.shading_about.order).

import { CONTRACT } from "../scene/contract.js";

// The details a study draws, per shape (data/params.json, as build.py bench).
export const DETAILS = Object.fromEntries(Object.entries(CONTRACT.shapes).map(([k, v]) => [k, v.study_details]));

// Pixels fit for a comparison: covered in both pictures, at least 2 pixels from the edge of
// coverage, and not beside a jump of the stand-in truth (more than JUMP steps between
// neighbours: a spot cone's edge, a specular gate, where any rounding may flip the pixel; the
// float64 reference marks these exactly, the page can only see them).
const JUMP = 48;
function comparable(a, b, w, h) {
  const ok = new Uint8Array(w * h);
  for (let y = 2; y < h - 2; y++) {
    for (let x = 2; x < w - 2; x++) {
      let all = true;
      for (let dy = -2; dy <= 2 && all; dy++) {
        for (let dx = -2; dx <= 2; dx++) {
          const k = 4 * ((y + dy) * w + x + dx);
          if (a[k + 3] === 0 || b[k + 3] === 0) { all = false; break; }
          if (Math.abs(dx) <= 1 && Math.abs(dy) <= 1) {
            const c = 4 * (y * w + x);
            for (let ch = 0; ch < 3; ch++) if (Math.abs(b[k + ch] - b[c + ch]) > JUMP) { all = false; break; }
          }
        }
      }
      ok[y * w + x] = all ? 1 : 0;
    }
  }
  return ok;
}

function maxError(a, b, ok) {
  let worst = 0;
  for (let i = 0; i < ok.length; i++) {
    if (!ok[i]) continue;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a[4 * i + c] - b[4 * i + c]));
  }
  return worst;
}

// Time and judge every method, one point (method, detail) per task: draw(scene) draws into the
// canvas; read() returns its RGBA bytes; between() is awaited before each point (the page answers
// clicks and keys, and draws, meanwhile); onPoint(done, total) after each; cancelled() true stops
// it, as does a canvas that changed size: the result is then null.
export async function measure(scene, { draw, read, finish, details, frames = 3, between = async () => {}, onPoint = () => {}, cancelled = () => false }) {
  const variant = (shading, detail) => ({ ...scene, shading, mesh: { ...scene.mesh, detail } });
  const finest = details[details.length - 1];
  const total = CONTRACT.shading_methods.length * details.length;
  await between();
  if (cancelled()) return null;
  draw(variant("fragment", finest));
  const truth = read().data.slice();
  const { width: w, height: h } = read();
  const points = [];
  for (const shading of CONTRACT.shading_methods) {
    for (const detail of details) {
      await between();
      if (cancelled()) return null;
      const s = variant(shading, detail);
      draw(s); finish();                                   // warm-up: compile, upload
      // Browsers round performance.now() (to 0.1 ms or coarser): time batches of finished
      // frames, each batch at least 15 ms, and keep the median batch's mean.
      const times = [];
      for (let i = 0; i < frames; i++) {
        let n = 0;
        const t0 = performance.now();
        let t1 = t0;
        while (t1 - t0 < 15 && n < 50) { draw(s); finish(); n++; t1 = performance.now(); }
        times.push((t1 - t0) / n);
      }
      times.sort((a, b) => a - b);
      const picture = read();
      if (picture.width !== w || picture.height !== h) return null;   // the view changed size: no comparison
      const px = picture.data;
      const error = maxError(px, truth, comparable(px, truth, w, h));
      const quartile = (q) => times[Math.min(times.length - 1, Math.floor(q * times.length))];
      points.push({ shading, detail, frame_ms: times[Math.floor(times.length / 2)], frame_ms_spread: [quartile(0.25), quartile(0.75)],
        max_error: error, meets: error <= 1 });
      onPoint(points.length, total);
    }
  }
  return points;
}

// The cheapest point within 1/255, and why, in the words of bench.py's choose(): of the points
// as fast as the cheapest (median at most its 75th percentile), the least model, then the
// coarsest mesh.
const LEAST_MODEL_FIRST = CONTRACT.shading_methods.slice().reverse();

export function choose(points) {
  const ok = points.filter((p) => p.meets);
  if (!ok.length) return { best: null, cheapest: null, others: [], why: "nothing measured keeps every pixel within 1/255" };
  const cheapest = cheapestOf(ok);
  const window = (cheapest.frame_ms_spread || [cheapest.frame_ms, cheapest.frame_ms])[1];
  const rank = (p) => [LEAST_MODEL_FIRST.indexOf(p.shading), p.detail, p.frame_ms];
  const before = (a, b) => { const [x, y] = [rank(a), rank(b)]; for (let i = 0; i < 3; i++) if (x[i] !== y[i]) return x[i] < y[i]; return false; };
  const best = ok.filter((p) => p.frame_ms <= window).reduce((a, b) => (before(b, a) ? b : a));
  const others = CONTRACT.shading_methods.filter((m) => m !== best.shading)
    .map((method) => ({ method, point: cheapestOf(ok.filter((p) => p.shading === method)) }));
  let why = `${best.shading} at detail ${best.detail}: ${best.frame_ms.toFixed(2)} ms`;
  if (best !== cheapest) why += ` (the least model among those as fast as ${cheapest.shading} at detail ${cheapest.detail}, ${cheapest.frame_ms.toFixed(2)} ms)`;
  for (const other of CONTRACT.shading_methods) {
    if (other === best.shading) continue;
    const rivals = ok.filter((p) => p.shading === other);
    if (rivals.length) {
      const r = cheapestOf(rivals);
      why += `; ${other} would need detail ${r.detail}: ${r.frame_ms.toFixed(2)} ms`;
    } else {
      why += `; ${other} shading meets it at no measured detail`;
    }
  }
  return { best, cheapest, others, why };   // why: in English, as bench.py says it; the page words it (panels/speed.js)
}

// The cheapest of points, null for none.
export function cheapestOf(points) {
  return points.length ? points.reduce((a, b) => (b.frame_ms < a.frame_ms ? b : a)) : null;
}
