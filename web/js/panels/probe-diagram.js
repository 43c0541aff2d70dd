// panels/probe-diagram.js: beside the view, the probed pixel's vectors in the plane of N and L (the
// lecture's figure): the surface as a line, N, L, R, V, H as arrows from the surface point (V and H
// projected into the plane where they lie out of it, as the caption says), and the angles θ
// (between N and L) and α (between R and V for Phong, N and H for Blinn-Phong) as arcs, in
// degrees. A button downloads it as an SVG file (opaque, with its own background).
import { say, wordsIn } from "../ui/i18n.js";
import { VECTOR_COLOURS, arrowGeometry, placeLabels } from "../view/arrows.js";
import { cross, dot, length, normalize, scale, sub } from "../math/vectors.js";
import { download } from "../ui/download.js";

const NS = "http://www.w3.org/2000/svg";
const W = 260, H = 200, O = [130, 150], ARROW = 110;      // the figure's size, the surface point, an arrow's length
const BACKGROUND = "#15171b", SURFACE = "#a7adb8", ARC = "#ffcf5a";
const HALO = { stroke: BACKGROUND, "stroke-width": 3, "paint-order": "stroke" };   // text readable over a line
const OUT_OF_PLANE_DEG = 1;                                // less than this out of the plane: in it
const deg = (rad) => (rad * 180) / Math.PI;
const angleBetween = (a, b) => deg(Math.acos(Math.max(-1, Math.min(1, dot(normalize(a), normalize(b))))));
const rgb = (c) => `rgb(${c.map((x) => Math.round(255 * x)).join(",")})`;

function svg(tag, attrs = {}, text) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

// The plane of N and L: n (up in the figure) and t (along the surface, towards L). Where L lies
// along N, t comes from V, else from any direction across N.
export function planeOf(N, L, V) {
  const n = normalize(N);
  for (const d of [L, V, [1, 0, 0], [0, 1, 0]]) {
    const t = sub(d, scale(n, dot(d, n)));
    if (length(t) > 1e-4 * length(d)) return { n, t: normalize(t), b: normalize(cross(n, normalize(t))) };
  }
  return null;
}

// An arc of radius r about O from direction a1 to a2 (figure angles, y up), the shorter way.
function arcPath(a1, a2, r) {
  const at = (a) => [O[0] + r * Math.cos(a), O[1] - r * Math.sin(a)];
  let d = a2 - a1;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d <= -Math.PI) d += 2 * Math.PI;
  const [x0, y0] = at(a1), [x1, y1] = at(a1 + d);
  return { path: `M ${x0} ${y0} A ${r} ${r} 0 0 ${d > 0 ? 0 : 1} ${x1} ${y1}`, middle: a1 + d / 2 };
}

// The figure of probe `values` for light `light`: {root (svg), caption, theta, alpha}.
export function probeDiagram(values, light, model, lang, large) {
  const words = wordsIn(lang);
  const l = values.lights[Math.min(light, values.lights.length - 1)];
  const plane = planeOf(values.N, l.L, values.V);
  const font = large ? 16 : 12, stroke = large ? 3.5 : 2.5;
  const sizes = { shaft: stroke, head: large ? 14 : 11, width: large ? 12 : 9 };
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, width: W * 2, height: H * 2, class: "probe-diagram-svg", role: "img",
    "aria-label": words("diagramLabel"), "font-family": "system-ui, sans-serif" });
  root.append(svg("title", {}, words("diagramLabel")), svg("rect", { x: 0, y: 0, width: W, height: H, fill: BACKGROUND }));
  // The surface: a line through the point, hatched below.
  root.append(svg("line", { x1: 10, y1: O[1], x2: W - 10, y2: O[1], stroke: SURFACE, "stroke-width": stroke }));
  for (let x = 18; x < W - 10; x += 14) root.append(svg("line", { x1: x, y1: O[1] + 2, x2: x - 8, y2: O[1] + 10, stroke: SURFACE, "stroke-width": 1 }));
  root.append(svg("text", { x: W - 12, y: O[1] + 24, "text-anchor": "end", fill: SURFACE, "font-size": font * 0.85 }, words("diagramSurface")));
  // Each vector in the plane's coordinates (along t, along n), and how far out of the plane it is.
  const vectors = { N: values.N, L: l.L, R: l.R, V: values.V, H: l.H };
  const flat = {}, outOf = {};
  for (const [name, v] of Object.entries(vectors)) {
    const u = normalize(v);
    flat[name] = [dot(u, plane.t), dot(u, plane.n)];
    outOf[name] = deg(Math.asin(Math.min(1, Math.abs(dot(u, plane.b)))));
  }
  const direction = (name) => Math.atan2(flat[name][1], flat[name][0]);
  // The angles, true (in 3D), drawn as arcs between the drawn arrows.
  const theta = angleBetween(values.N, l.L);
  const [a, b, alpha] = model === "phong" ? ["R", "V", angleBetween(l.R, values.V)] : ["N", "H", angleBetween(values.N, l.H)];
  const angleLabels = [];
  for (const [name, from, to, r, value] of [["theta", "N", "L", 34, theta], ["alpha", a, b, 56, alpha]]) {
    const arc = arcPath(direction(from), direction(to), r);
    root.append(svg("path", { d: arc.path, fill: "none", stroke: ARC, "stroke-width": stroke * 0.6, "data-arc": name }));
    const text = `${name === "theta" ? "θ" : "α"} = ${value.toFixed(1)}°`;
    angleLabels.push({ x: O[0] + (r + font) * Math.cos(arc.middle), y: O[1] - (r + font) * Math.sin(arc.middle), w: text.length * font * 0.62, h: font * 1.2, name, text });
  }
  // The arrows, and their names beyond their tips (pushed apart where two would meet).
  const labels = [], segments = [[[10, O[1]], [W - 10, O[1]]]];   // the surface, then each arrow
  for (const name of ["N", "L", "R", "V", "H"]) {
    const [x, y] = flat[name];
    const tip = [O[0] + ARROW * x, O[1] - ARROW * y];
    const { base, head } = arrowGeometry(O[0], O[1], tip[0], tip[1], sizes);
    const colour = rgb(VECTOR_COLOURS[name]);
    const g = svg("g", { "data-vector": name });
    g.append(svg("line", { x1: O[0], y1: O[1], x2: base[0], y2: base[1], stroke: colour, "stroke-width": stroke }),
      svg("polygon", { points: head.map((p) => p.join(",")).join(" "), fill: colour }));
    root.append(g);
    segments.push([O, tip]);
    labels.push({ x: O[0] + (ARROW + font) * x, y: O[1] - (ARROW + font) * y, w: font * 0.9, h: font * 1.3, name, colour });
  }
  // The names beyond the tips, then the angles by their arcs: each moved off the arrows and the others.
  placeLabels([...labels, ...angleLabels], segments, { bounds: [0, 0, W, H] });
  for (const lab of labels) {
    root.append(svg("text", { x: lab.x, y: lab.y + font * 0.4, "text-anchor": "middle", fill: lab.colour, "font-size": font * 1.1, "font-weight": 700, "data-label": lab.name, ...HALO }, lab.name));
  }
  for (const lab of angleLabels) {
    root.append(svg("text", { x: lab.x, y: lab.y + font * 0.35, "text-anchor": "middle", fill: ARC, "font-size": font, "data-angle": lab.name, ...HALO }, lab.text));
  }
  // The caption: the plane, the angles, and what was projected into the plane.
  const projected = ["V", "H"].filter((n) => outOf[n] >= OUT_OF_PLANE_DEG);
  const which = Math.min(light, values.lights.length - 1) + 1;
  const parts = [say(lang, "diagramCaption", { light: which }),
    `${words("diagramTheta")}; ${model === "phong" ? words("diagramAlphaPhong") : words("diagramAlphaBlinn")}.`];
  if (projected.length) {
    const args = { names: projected.join(words("diagramAnd")), angles: projected.map((n) => `${outOf[n].toFixed(1)}°`).join(words("diagramAnd")) };
    parts.push(projected.length > 1 ? say(lang, "diagramProjected", args) : say(lang, "diagramProjectedOne", args));
  }
  const caption = parts.join(" ");
  root.append(svg("desc", {}, caption));
  return { root, caption, theta, alpha, projected };
}

// The figure in `box` (#probe-diagram: a holder, a caption, the export button), following the store.
export function createProbeDiagram({ store, box }) {
  const holder = box.querySelector("#probe-diagram-figure"), caption = box.querySelector("#probe-diagram-caption");
  let shown = null;
  function show() {
    const probe = store.probe;
    box.hidden = !probe || !probe.values.lights.length;
    if (box.hidden) { holder.replaceChildren(); shown = null; return; }
    shown = probeDiagram(probe.values, store.ui.light, probe.scene.specular_model, store.ui.lang, store.ui.large);
    holder.replaceChildren(shown.root);
    caption.textContent = shown.caption;
  }
  box.querySelector("#export-diagram").addEventListener("click", () => {
    if (!shown) return;
    const text = `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(shown.root)}\n`;
    download("probe-diagram.svg", new Blob([text], { type: "image/svg+xml" }));
  });
  store.subscribe(["probe", "lang", "large", "light"], show);
  show();
}
