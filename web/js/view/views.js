// view/views.js: what the canvas shows, as data. The canvas's size; the views (single, split, one
// panel per term, the shininess row), each a list of panels: a scene drawn into a rectangle of
// the canvas; and the probe's vectors. Pure functions of the store's state: the frame draws
// them (view/frame.js), the overlays name them (view/overlays.js), the probe finds its panel in them.
import { clone } from "../core/values.js";
import { CONTRACT, pitfallDefines } from "../scene/contract.js";
import { valueWords } from "../ui/i18n.js";
import { VECTOR_COLOURS } from "./arrows.js";
import { modelMatrix, projectPoint, viewProjection } from "../math/matrices.js";
import { add, dot, length, normalize, scale, sub } from "../math/vectors.js";

export const RESOLUTIONS = ["fit", "scene"];
const VECTOR_LENGTH = 0.5;

// The drawing buffer's size w x h, and the canvas's size on the page, css [width, height] (no
// letterbox: a pixel on the page is a pixel of the image, for the probe and the handles).
// roomW x roomH: the room the page gives the view (view/frame.js measures it).
export function canvasLayout(ui, scene, roomW, roomH, dpr) {
  roomW = Math.max(64, roomW);
  roomH = Math.max(64, roomH);
  if (ui.res === "scene") {
    const { width, height } = scene.image;
    const k = Math.min(roomW / width, roomH / height);
    return { w: width, h: height, css: [width * k, height * k] };
  }
  dpr = Math.min(dpr || 1, 2);
  const clamp = (n) => Math.max(64, Math.min(2048, Math.round(n * dpr)));
  const w = clamp(roomW), h = clamp(roomH);
  return { w, h, css: [w / dpr, h / dpr] };
}

function variant(scene, change) { const s = clone(scene); change(s); return s; }

// The panels of the view in a w x h canvas: [{scene, rect, scissor, label, defines}], rect and
// scissor [x, y, w, h] in pixels from the top left; `words` the page's words (ui/i18n.js); defines:
// the pitfall's (contract.pitfalls) where the panel draws it. aside: {side, share} where a box over
// the view (the lesson's question, lesson/questions.js) needs a column or a band of the canvas set
// aside, off the objects: the panels are laid out in the rest, each showing what it shows in the
// whole canvas, smaller (a narrower panel's field of view widened, as the match's halves do), so
// nothing is cut off and a pixel named by its share of the view is found again (samePixel);
// null: the whole canvas.
export function panels(state, w, h, words, aside = null) {
  if (!aside) return panelsIn(state, w, h, words);
  const whole = panelsIn(state, w, h, words), [x, y, rw, rh] = besideAside(aside, w, h);
  const moved = ([a, b, c, d]) => [a + x, b + y, c, d];
  return panelsIn(state, rw, rh, words).map((p, k) => {
    const [, , w0, h0] = whole[k].rect, [, , w1, h1] = p.rect;
    return { ...p, scene: widened(p.scene, (w0 / h0) / (w1 / h1)), rect: moved(p.rect), scissor: moved(p.scissor) };
  });
}
// The canvas's rectangle [x, y, w, h] the panels keep beside an aside {side: "left" | "right" | "top" | "bottom", share}.
function besideAside({ side, share }, w, h) {
  const across = side === "left" || side === "right", cut = Math.round(share * (across ? w : h));
  if (across) return [side === "left" ? cut : 0, 0, w - cut, h];
  return [0, side === "top" ? cut : 0, w, h - cut];
}
// Pixel [px, py] of layout `from` where layout `to` draws the same point of the same panel's
// picture: the offset from the panel's centre scaled as its picture is, by the panels' heights (a
// camera keeps its vertical field of view), or where `to`'s panels are widened to show what
// `from`'s show (beside an aside) by the smaller ratio of their sizes; null where it falls in no
// panel of `from`, or outside its panel in `to`.
export function samePixel(from, to, px, py, widened = false) {
  const k = panelAt(from, px, py);
  if (k < 0 || !to[k]) return null;
  const [x0, y0, w0, h0] = from[k].rect, [x1, y1, w1, h1] = to[k].rect, s = widened ? Math.min(w1 / w0, h1 / h0) : h1 / h0;
  const pixel = [Math.floor(x1 + w1 / 2 + (px - x0 - w0 / 2) * s), Math.floor(y1 + h1 / 2 + (py - y0 - h0 / 2) * s)];
  return panelAt(to, ...pixel) === k ? pixel : null;
}

function panelsIn(state, w, h, words) {
  const { ui } = state;
  if (state.target) return matchPanels(state.scene, state.target, w, h, words);
  if (ui.view === "split") return splitPanels(state.scene, ui, state.frozen, w, h, words);
  // Outside the split view every panel draws the pitfall (there is nothing beside it to mislead).
  const defines = pitfallDefines(ui.pitfall);
  return viewPanels(state.scene, ui, w, h, words).map((p) => ({ ...p, defines }));
}

function viewPanels(s, ui, w, h, words) {
  switch (ui.view) {
    case "terms": {
      const names = CONTRACT.terms;
      const cw = Math.floor(w / 3), ch = Math.floor(h / 2);
      const list = names.map((n, i) => ({
        scene: variant(s, (v) => { for (const m of names) v.terms[m] = m === n && s.terms[m]; }),
        label: words(`term.${n}`),
        rect: [(i % 3) * cw, Math.floor(i / 3) * ch, cw, ch],
      }));
      list.push({ scene: s, label: words("sum"), rect: [cw, ch, cw, ch] });
      return list.map((p) => ({ ...p, scissor: p.rect }));
    }
    case "shininess": {
      // square panels, as many a row as makes them largest (a row of four, or two rows of two), centred
      const row = CONTRACT.shininess_row;
      const side = (c) => Math.min(Math.floor(w / c), Math.floor(h / Math.ceil(row.length / c)));
      const cols = [row.length, Math.ceil(row.length / 2), 1].reduce((a, c) => (side(c) > side(a) ? c : a));
      const cw = side(cols), x0 = Math.floor((w - cols * cw) / 2), y0 = Math.floor((h - Math.ceil(row.length / cols) * cw) / 2);
      return row.map((n, i) => {
        const rect = [x0 + (i % cols) * cw, y0 + Math.floor(i / cols) * cw, cw, cw];
        return { scene: variant(s, (v) => { v.material.shininess = n; }), label: `n = ${n}`, rect, scissor: rect };
      });
    }
    default:
      return [{ scene: s, rect: [0, 0, w, h], scissor: [0, 0, w, h], label: "" }];
  }
}

// What a comparison sets apart, where its halves differ by one setting of the scene: {key, values:
// [left, right]} ("vertex-fragment", "flat-vertex", ...: two shading methods; "phong-blinn": the
// two specular models), else null (before | after, pitfall | correct).
export function comparedSetting(compare) {
  const methods = compare.split("-");
  if (methods.length === 2 && methods.every((m) => CONTRACT.shading_methods.includes(m))) return { key: "shading", values: methods };
  if (compare === "phong-blinn") return { key: "specular_model", values: ["phong", "blinn-phong"] };
  return null;
}

// "inverse-square": the lecture's physical law f = 1/(c d_L^2), c = 1, on the left (c1 = c2 = 0,
// c3 = 1, drawn without the cap: the shader's uncapped form), the scene's min(1/(c1 + c2 d + c3 d^2), 1)
// on the right; a directional light has no attenuation, and stays as it is.
export const INVERSE_SQUARE = { attenuation: [0, 0, 1], defines: pitfallDefines("uncapped") };
const inverseSquare = (s) => variant(s, (v) => { for (const l of v.lights) l.attenuation = INVERSE_SQUARE.attenuation.slice(); });

// Two scenes: two whole copies side by side (ui.split "side"), or one object wiped across, each
// scene drawn on its side of the divider ("wipe"). Each side is labelled in the page's words. Only
// "pitfall | correct" draws the pitfall, on its left ("1/d² | min(...)" its left uncapped, as the
// physical law is); the other comparisons draw neither side with it; "without | with ambient"
// switches the ambient term off on the left.
export const SPLIT_LAYOUTS = ["side", "wipe"];
function splitPanels(s, ui, frozen, w, h, words) {
  let left = s, right = frozen || s, label = () => "";
  const pitfall = CONTRACT.pitfalls.find((p) => p.key === ui.pitfall);
  let leftDefines = ui.compare === "pitfall" ? pitfallDefines(ui.pitfall) : [];
  const setting = comparedSetting(ui.compare);
  if (setting) {
    const { key, values } = setting;
    left = variant(s, (v) => { v[key] = values[0]; });
    right = variant(s, (v) => { v[key] = values[1]; });
    label = (scene) => valueWords(ui.lang, key, scene[key], CONTRACT);
    // "n x 4": the Blinn half's n about 4 times the Phong half's gives about the same highlight
    if (ui.compare === "phong-blinn" && ui.blinnMatch) {
      const factor = CONTRACT.blinn_match.factor, n = Number((s.material.shininess * factor).toPrecision(6));
      right.material.shininess = n;
      label = (scene) => valueWords(ui.lang, key, scene[key], CONTRACT) + (scene === right ? `, n × ${factor} = ${n}` : `, n = ${s.material.shininess}`);
    }
  } else if (ui.compare === "ambient") {
    // the lecture's "senza | con": the ambient term off on the left, on on the right
    left = variant(s, (v) => { v.terms.ambient = false; });
    right = variant(s, (v) => { v.terms.ambient = true; });
    label = (scene) => (scene === left ? words("withoutAmbient") : words("withAmbient"));
  } else if (ui.compare === "inverse-square") {
    left = inverseSquare(s);
    right = s;
    leftDefines = INVERSE_SQUARE.defines;
    label = (scene) => (scene === left ? words("legendPhysical") : words("legendLecture"));
  } else if (ui.compare === "pitfall") {
    right = variant(s, () => {});                // the same scene, drawn without the pitfall
    label = (scene) => (scene === left ? `${words("pitfallSide")}: ${pitfall ? words(`pitfall.${pitfall.key}`) : words("pitfallNone")}` : words("correctSide"));
  } else {
    label = (scene) => (scene === left ? words("after") : words("before"));
  }
  const still = Boolean(frozen) && right === frozen;           // the frozen "before": no handles on it
  if (ui.split === "side") {
    const half = Math.floor(w / 2);
    const a = [0, 0, half, h], b = [half, 0, half, h];        // two halves of one size: pixel beside pixel
    const [l, r] = [left, right].map((scene) => wholeInHalf(scene, w, half));
    return [{ scene: l, rect: a, scissor: a, label: label(left), defines: leftDefines },
      { scene: r, rect: b, scissor: b, label: label(right), defines: [], still }];
  }
  const x = Math.round(w * ui.divider);
  return [{ scene: left, rect: [0, 0, w, h], scissor: [0, 0, x, h], label: label(left), defines: leftDefines },
    { scene: right, rect: [0, 0, w, h], scissor: [x, 0, w - x, h], label: label(right), defines: [], still }];
}

// The match exercise (exercises/match.js): the student's scene on the left, the target on the
// right, two halves of one size, each the whole view smaller, so pixel (x, y) of one is (x + w/2, y) of the other;
// the target is secret (no probe: its numbers would tell the answer) and still (no handles).
function matchPanels(s, target, w, h, words) {
  const half = Math.floor(w / 2);
  const a = [0, 0, half, h], b = [half, 0, half, h];
  return [{ scene: wholeInHalf(s, w, half), rect: a, scissor: a, label: words("match.yours"), defines: [] },
    { scene: wholeInHalf(target, w, half), rect: b, scissor: b, label: words("match.target"), defines: [], still: true, secret: true }];
}

// A half as wide as the view shows what the whole view shows, smaller (widened, the same height).
const wholeInHalf = (scene, fullW, halfW) => widened(scene, fullW / halfW);
// A panel narrower than the one it stands for (widen: that one's aspect / its own, > 1) shows what
// that one shows, smaller: its vertical field of view widened until its width spans the other's,
// tan(fov'/2) = tan(fov/2) * widen.
function widened(scene, widen) {
  if (!(widen > 1.0001)) return scene;
  const t = Math.tan((scene.camera.fov_y * Math.PI) / 360) * widen;
  return variant(scene, (v) => { v.camera.fov_y = (360 / Math.PI) * Math.atan(t); });
}

// The index of the panel whose scissor holds pixel (px, py), -1 for none.
export function panelAt(list, px, py) {
  return list.findIndex(({ scissor: [x, y, w, h] }) => px >= x && px < x + w && py >= y && py < y + h);
}

// The pixel [px, py] where panel `index` of `list` draws the world point P (P through the panel's
// camera, into its rect); null where P is behind the eye or falls outside that panel.
export function pixelOf(P, list, index) {
  const panel = list[index];
  if (!panel) return null;
  const [x, y, w, h] = panel.rect;
  const { ndc, w: depth } = projectPoint(viewProjection(panel.scene.camera, w, h), P);
  if (!(depth > 0)) return null;
  const pixel = [Math.floor(x + ((ndc[0] + 1) / 2) * w), Math.floor(y + ((1 - ndc[1]) / 2) * h)];
  return panelAt(list, ...pixel) === index ? pixel : null;
}

// The probed pixel's vectors as world segments from P: N and V, and L, R, H of light `light`
// (`names`: those drawn, null for all).
export function probeSegments(values, light, names = null) {
  const seg = (name, dir) => ({ from: values.P, to: values.P.map((x, i) => x + VECTOR_LENGTH * dir[i]), colour: VECTOR_COLOURS[name], name });
  const l = values.lights[Math.min(light, values.lights.length - 1)];
  const segments = [seg("N", values.N), seg("V", values.V)];
  if (l) segments.push(seg("L", l.L), seg("R", l.R), seg("H", l.H));
  return names ? segments.filter((s) => names.includes(s.name)) : segments;
}

// The vectors at a sphere's highlight, on its edge: the point where Phong's (R·V)^n falls to half
// its peak, cos α = (1/2)^(1/n), found from the peak (R = V, N along L + V) along the sphere
// toward the eye. {P, N, V, lights: [{L, R, H}]} as the probe gives them (light `light` alone),
// or null where the object is not a sphere of one radius, or the edge is out of sight or unlit.
export function highlightEdge(scene, light) {
  const l = scene.lights[Math.min(light, scene.lights.length - 1)];
  const { scale: sc } = scene.transform, n = scene.material.shininess;
  if (!l || scene.mesh.shape !== "sphere" || !(n > 0) || !sc.every((x) => Math.abs(Math.abs(x) - Math.abs(sc[0])) < 1e-9)) return null;
  const m = modelMatrix(scene.transform);
  const c = [0, 1, 2].map((r) => m[r][3]), rho = Math.abs(sc[0]);
  const toLight = (p) => (l.type === "directional" ? normalize(scale(l.direction, -1)) : normalize(sub(l.position, p)));
  const toEye = (p) => normalize(sub(scene.camera.eye, p));
  const at = (N) => add(c, scale(N, rho));
  let N = normalize(add(toLight(c), toEye(c)));                      // the peak: N halfway between L and V
  for (let i = 0; i < 20; i++) N = normalize(add(toLight(at(N)), toEye(at(N))));
  const V0 = toEye(at(N)), u0 = sub(V0, scale(N, dot(V0, N)));
  if (length(u0) < 1e-6) return null;
  const u = normalize(u0), edge = 0.5 ** (1 / n);                    // the edge's cos α
  const values = (b) => {
    const Nb = add(scale(N, Math.cos(b)), scale(u, Math.sin(b))), P = at(Nb), L = toLight(P), V = toEye(P);
    const R = sub(scale(Nb, 2 * dot(Nb, L)), L);
    return { P, N: Nb, V, lights: [{ L, R, H: normalize(add(L, V)) }], RdotV: dot(R, V), lit: dot(Nb, L) > 0 && dot(Nb, V) > 0 };
  };
  let lo = 0, hi = Math.PI / 2;                                      // R·V falls from 1 as the point leaves the peak
  if (values(hi).RdotV > edge) return null;
  for (let i = 0; i < 40; i++) { const mid = (lo + hi) / 2; if (values(mid).RdotV > edge) lo = mid; else hi = mid; }
  const v = values(lo);
  return v.lit ? v : null;
}
