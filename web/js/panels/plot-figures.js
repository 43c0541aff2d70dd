// panels/plot-figures.js: small SVG figures beside the controls, redrawn live: the attenuation factor against
// distance (next to the physical 1/d^2), the spot factor against angle, the specular lobes cos^n,
// and the lecture's tennis balls (Lambert's cosine law).
import { VECTOR_COLOURS, arrowGeometry } from "../view/arrows.js";

const NS = "http://www.w3.org/2000/svg";
const rgb = (c) => `rgb(${c.map((x) => Math.round(255 * x)).join(",")})`;

function svg(tag, attrs = {}, text) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

const W = 260, H = 166, M = { l: 40, r: 10, t: 10, b: 46 };   // room for 16-px words (21 in large text)

// A plot with its title above it, as page text (it wraps in a narrow column, and grows with
// large text): <figure class="plot-box"><figcaption class="plot-title">.
function titled(root, text) {
  const fig = document.createElement("figure");
  fig.className = "plot-box";
  const cap = document.createElement("figcaption");
  cap.className = "plot-title";
  cap.textContent = text;
  fig.append(cap, root);
  return fig;
}

// A legend in a strip of its own above the plot area, where no curve goes: [{text, class}], one row
// each (LEGEND_ROW high: 22-px words in large text), a short line of each series' style.
const LEGEND_ROW = 26;
function legend(root, items) {
  items.forEach((item, i) => {
    const y = LEGEND_ROW * i + 21, x = M.l + 6;
    root.append(svg("line", { x1: x, x2: x + 18, y1: y - 5, y2: y - 5, class: `series ${item.class} legend-key` }));
    root.append(svg("text", { x: x + 22, y, class: "legend", "text-anchor": "start" }, item.text));
  });
}

// A line chart: series [{points: [[x, y]], class, legend?}], axes from xr, yr; marks [{x, y, class}]:
// a dot on a curve (class "probe-mark ..."), with a dashed vertical line at each x.
function chart(name, xr, yr, xlabel, series, ticks = {}, marks = []) {
  const named = series.filter((s) => s.legend);
  const strip = named.length ? named.length * LEGEND_ROW + 4 : 0;     // the legend's strip, above the plot
  const svgRoot = svg("svg", { viewBox: `0 0 ${W} ${H + strip}`, class: "plot", role: "img", "aria-label": name });
  const root = svg("g", { transform: `translate(0 ${strip})` });
  svgRoot.append(root);
  const sx = (x) => M.l + ((x - xr[0]) / (xr[1] - xr[0])) * (W - M.l - M.r);
  const sy = (y) => H - M.b - ((y - yr[0]) / (yr[1] - yr[0])) * (H - M.t - M.b);
  root.append(svg("rect", { x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b, class: "frame" }));
  for (const x of ticks.x || [xr[0], (xr[0] + xr[1]) / 2, xr[1]]) {
    root.append(svg("line", { x1: sx(x), x2: sx(x), y1: H - M.b, y2: H - M.b + 4, class: "tick" }));
    root.append(svg("text", { x: sx(x), y: H - M.b + 4, dy: "0.85em", class: "tick-label", "text-anchor": "middle" }, String(x)));
  }
  for (const y of ticks.y || [yr[0], (yr[0] + yr[1]) / 2, yr[1]]) {
    root.append(svg("line", { x1: M.l - 4, x2: M.l, y1: sy(y), y2: sy(y), class: "tick" }));
    root.append(svg("text", { x: M.l - 6, y: sy(y), dy: "0.35em", class: "tick-label", "text-anchor": "end" }, String(y)));
  }
  root.append(svg("text", { x: (M.l + W - M.r) / 2, y: H - 3, class: "axis-label", "text-anchor": "middle" }, xlabel));
  const clip = `clip${Math.random().toString(36).slice(2)}`;
  const cp = svg("clipPath", { id: clip });
  cp.append(svg("rect", { x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b }));
  root.append(cp);
  for (const s of series) {
    const d = s.points.map(([x, y], i) => `${i ? "L" : "M"}${sx(x).toFixed(2)},${sy(Math.min(Math.max(y, yr[0] - 1), yr[1] + 1)).toFixed(2)}`).join("");
    root.append(svg("path", { d, class: `series ${s.class}`, "clip-path": `url(#${clip})` }));
  }
  for (const x of new Set(marks.filter((mk) => mk.x >= xr[0] && mk.x <= xr[1]).map((mk) => mk.x))) {
    root.append(svg("line", { x1: sx(x), x2: sx(x), y1: M.t, y2: H - M.b, class: "probe-line" }));
  }
  for (const mk of marks.filter((k) => k.x >= xr[0] && k.x <= xr[1])) {
    root.append(svg("circle", { cx: sx(mk.x).toFixed(2), cy: sy(Math.min(mk.y, yr[1])).toFixed(2), r: 3.5, class: mk.class }));
  }
  if (named.length) legend(svgRoot, named.map((s) => ({ text: s.legend, class: s.class })));
  return titled(svgRoot, name);
}

const range = (a, b, n) => Array.from({ length: n + 1 }, (_, i) => a + ((b - a) * i) / n);

// Ticks for [lo, hi]: the roundest step (0.25, 0.5, 1, 2, 5, 10, ...) that gives at most 7,
// and the range widened to whole steps: {range: [a, b], ticks}.
export function niceRange(lo, hi) {
  const span = Math.max(hi - lo, 1e-6);
  let step = 0.25;
  for (let k = 0; span / step > 6; k++) step = [0.5, 1, 2][k % 3] * 10 ** Math.floor(k / 3);
  const a = Math.floor(lo / step + 1e-9) * step, b = Math.max(Math.ceil(hi / step - 1e-9) * step, a + step);
  const ticks = range(a, b, Math.round((b - a) / step)).map((x) => Number(x.toFixed(6)));
  return { range: [ticks[0], ticks[ticks.length - 1]], ticks };
}

// The lecture's two attenuations against d over `ds` ([d_min, d_max], the scene's distances from
// the light): min(1/(c1 + c2 d + c3 d^2), 1) and the physical 1/(c d^2), c = physical's c3
// (view/views.js INVERSE_SQUARE). probedD: the probed pixel's d, marked on both curves, or null.
export function attenuationPlot(light, words, ds, physical, probedD = null) {
  const [c1, c2, c3] = light.attenuation;
  const att = (d) => { const den = c1 + c2 * d + c3 * d * d; return den <= 1 ? 1 : 1 / den; };
  const inverseSquare = (d) => 1 / (physical[0] + physical[1] * d + physical[2] * d * d);
  const { range: xr, ticks } = niceRange(ds[0], ds[1]);
  const xs = range(xr[0], xr[1], 200).filter((d) => d > 0);
  const marks = probedD === null ? [] : [{ x: probedD, y: att(probedD), class: "probe-mark main" },
    { x: probedD, y: inverseSquare(probedD), class: "probe-mark physical" }];
  const fig = chart(words("attenuationPlot"), xr, [0, 1.1], words("distance"), [
    { points: xs.map((d) => [d, att(d)]), class: "main", legend: words("legendLectureShort") },   // short: whole in the column in large text
    { points: xs.map((d) => [d, inverseSquare(d)]), class: "physical", legend: words("legendPhysical") },
  ], { x: ticks, y: [0, 0.5, 1] }, marks);
  const readout = document.createElement("p");
  readout.className = "plot-readout";
  readout.textContent = probedD === null ? words("plotProbeHint")
    : words("plotProbe", { d: probedD.toFixed(3), physical: inverseSquare(probedD).toFixed(3), lecture: att(probedD).toFixed(3) });
  fig.append(readout);
  return fig;
}

// angle: the probed pixel's angle from the spot's axis, degrees (marked), or null.
export function spotPlot(light, words, angle = null) {
  const cutoff = light.cutoff, e = light.exponent;
  const max = cutoff === 180 ? 180 : 90;
  const f = (a) => {
    if (light.type !== "spot" || cutoff === 180) return 1;
    const s = Math.cos((a * Math.PI) / 180);
    if (s < Math.cos((cutoff * Math.PI) / 180)) return 0;
    return e === 0 ? 1 : s <= 0 ? 0 : s ** e;
  };
  const as = range(0, max, 360);
  return chart(words("spotPlot"), [0, max], [0, 1.1], `${words("angle")} (°)`, [{ points: as.map((a) => [a, f(a)]), class: "main" }],
    { x: max === 180 ? [0, 45, 90, 135, 180] : [0, 30, 60, 90], y: [0, 0.5, 1] }, angle === null ? [] : [{ x: angle, y: f(angle), class: "probe-mark main" }]);
}

// The specular lobes as a polar plot: r(theta) = cos(theta)^n about the mirror direction, one
// for each n of `ns` (the shininess row's four, or the scene's one), each in its colour and named
// in a legend at the top left; the lobes then stand to the right, clear of it (the widest, n = 1, is
// a circle of diameter r: within r/2 of the axis).
// probed: {n, dot} of the probed pixel (its n and R·V or N·H), marked on its lobe at its angle α
// from R (or N) with its (cos α)^n, or null.
export function lobePlot(ns, words, probed = null) {
  const shown = ns.map((n) => Number(n.toPrecision(4)));
  const name = `${words("lobePlot")}, n = ${shown.join(", ")}`;
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, class: "plot", role: "img", "aria-label": name });
  const cy = H - 12, r = Math.min(W / 2 - 10, cy - M.t);      // the lobe stays below the title
  const cx = ns.length > 1 ? W - 6 - r / 2 : W / 2;              // beside the legend where there is one
  root.append(svg("line", { x1: Math.max(2, cx - r), x2: Math.min(W - 2, cx + r), y1: cy, y2: cy, class: "tick" }));
  root.append(svg("line", { x1: cx, x2: cx, y1: cy, y2: cy - r, class: "tick" }));
  ns.forEach((n, k) => {
    const pts = range(-90, 90, 360).map((deg) => {
      const a = (deg * Math.PI) / 180, c = Math.cos(a);
      const v = n === 0 ? 1 : c <= 0 ? 0 : c ** n;
      return [cx + r * v * Math.sin(a), cy - r * v * Math.cos(a)];
    });
    const colour = ns.length > 1 ? `lobe-${k}` : "main";
    root.append(svg("path", { d: pts.map(([x, y], i) => `${i ? "L" : "M"}${x.toFixed(2)},${y.toFixed(2)}`).join(""), class: `series ${colour}`, "data-n": String(shown[k]) }));
    if (ns.length < 2) return;
    const y = M.t + 18 + 24 * k;
    root.append(svg("line", { x1: 4, x2: 16, y1: y - 5, y2: y - 5, class: `series ${colour} legend-key` }));
    root.append(svg("text", { x: 19, y, class: "legend" }, `n = ${shown[k]}`));
  });
  if (probed) {          // the probed pixel: α = arccos(R·V), its (cos α)^n along that direction
    const a = Math.acos(Math.max(-1, Math.min(1, probed.dot))), v = probed.dot <= 0 ? 0 : probed.dot ** probed.n;
    const [x, y] = [cx + r * Math.sin(a), cy - r * Math.cos(a)], [mx, my] = [cx + r * v * Math.sin(a), cy - r * v * Math.cos(a)];
    root.append(svg("line", { x1: cx, y1: cy, x2: x, y2: y, class: "probe-line" }));
    root.append(svg("circle", { cx: mx.toFixed(2), cy: my.toFixed(2), r: 3.5, class: "probe-mark main" }));
  }
  return titled(root, name);
}

// N parallel rays fall straight down on a patch of width 1 tilted by `tilt` degrees, θ between
// its normal N and the light's direction L (up): the patch receives about N cos θ of them, and
// none past 90°, where it turns its back to the light (the lecture: "else 0, oggetto in ombra di se
// stesso"). pixel: {NdotL} of the probed pixel the tilt was set from (panels/plots.js), or null;
// then the count is N times that N·L, shown beside it. Returns {svg, readout, received, expected}:
// readout the lines (θ, the count, N cos θ) shown as the page's text under the figure, whatever its scale.
export function tennisBalls(n, tilt, words, pixel = null) {
  const shadow = tilt > 90;
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, class: "plot tennis", role: "img", "aria-label": words("tennis") });
  // The patch turns about (cx, y0) and stays inside the figure at any tilt, clear of the caption
  // at the bottom: half its width fits between the rays' start and the caption.
  const top = 12, bottom = H - 24, y0 = (top + bottom) / 2, patch = bottom - top;
  const cx = W / 2;
  const t = (tilt * Math.PI) / 180, c = Math.cos(t), s = Math.sin(t);
  const half = (patch / 2) * Math.abs(c);     // the patch's half-width as the rays see it
  let received = 0;
  for (let i = 0; i < n; i++) {
    const x = cx - patch / 2 + (patch * (i + 0.5)) / n;        // one ray per 1/N of the untilted patch
    const onPatch = Math.abs(x - cx) <= half;
    const hit = onPatch && !shadow && tilt < 90;               // its front, the side N points to, receives it
    received += hit;
    const yHit = onPatch ? y0 - (x - cx) * (s / c) : bottom + 6;   // past 90° the ray stops on the patch's back
    root.append(svg("line", { x1: x, x2: x, y1: 8, y2: yHit, class: hit ? "ray hit" : "ray miss" }));
    root.append(svg("circle", { cx: x, cy: onPatch ? yHit - 3 : bottom + 6, r: 2.5, class: hit ? "ball hit" : "ball miss" }));
  }
  root.append(svg("line", { x1: cx - (patch / 2) * c, y1: y0 + (patch / 2) * s, x2: cx + (patch / 2) * c, y2: y0 - (patch / 2) * s, class: "patch" }));
  const cosTheta = pixel ? pixel.NdotL : c;
  const expected = n * Math.max(cosTheta, 0);
  const shown = Number(tilt.toFixed(1));
  // the readout: θ, the count, N cos θ ("oggetto in ombra di se stesso" past 90°), the pixel's N·L
  const readout = [`θ = ${shown}°;`, `${words("received")}: ${received} / ${n};`,
    shadow ? `N cos θ < 0 → 0: ${words("selfShadow")}` : `N cos θ = ${expected.toFixed(2)}`];
  if (pixel) readout.push(`${words("tennisPixel")} = ${pixel.NdotL.toFixed(3)}`);
  // N (the patch's normal) and L (towards the light, up) from the patch's centre, θ between them.
  const R = 44, sizes = { shaft: 2, head: 8, width: 7 };
  const N = [-s, -c], L = [0, -1];          // figure coordinates, y down
  for (const [name, d] of [["L", L], ["N", N]]) {
    const tip = [cx + R * d[0], y0 + R * d[1]];
    const { base, head } = arrowGeometry(cx, y0, tip[0], tip[1], sizes);
    const colour = rgb(VECTOR_COLOURS[name]);
    const g = svg("g", { "data-vector": name });
    g.append(svg("line", { x1: cx, y1: y0, x2: base[0], y2: base[1], stroke: colour, "stroke-width": sizes.shaft }),
      svg("polygon", { points: head.map((p) => p.join(",")).join(" "), fill: colour }));
    root.append(g);
  }
  const arcR = 20, at = (a, r) => [cx - r * Math.sin(a), y0 - r * Math.cos(a)];   // a: from L towards N
  const steps = Math.max(2, Math.ceil(tilt / 3));
  const arc = range(0, t, steps).map((a, i) => `${i ? "L" : "M"}${at(a, arcR).map((v) => v.toFixed(2)).join(",")}`).join("");
  root.append(svg("path", { d: arc, class: "angle-arc", "data-arc": "theta" }));
  // the names beyond the tips (L to the right of its tip, N beyond its own), θ beside its arc, off the arrows
  const [nx, ny] = [cx + (R + 9) * N[0], y0 + (R + 9) * N[1]];
  const thetaAt = at(tilt < 24 ? t + (14 * Math.PI) / 180 : t / 2, arcR + 9);
  root.append(svg("text", { x: cx + 6, y: y0 - R + 6, class: "vector-name", fill: rgb(VECTOR_COLOURS.L), "data-label": "L" }, "L"),
    svg("text", { x: nx, y: ny + 4, class: "vector-name", fill: rgb(VECTOR_COLOURS.N), "text-anchor": "middle", "data-label": "N" }, "N"),
    svg("text", { x: thetaAt[0], y: thetaAt[1] + 4, class: "angle-name", "text-anchor": "middle", "data-angle": "theta" }, "θ"));
  return { svg: root, readout, received, expected };
}
