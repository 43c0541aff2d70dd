// view/overlays.js: what sits over the canvas as page elements: the panels' labels, the split view's
// divider (dragged to move it), the lights' handles in each panel that shows the live lights (each
// stays under the pointer or the finger: a point or spot light's in the plane through it that faces
// the camera, a directional light's on a sphere about the target that fits in the panel, its
// direction from the handle to the target; one off the view waits at the view's edge; a press on
// one that does not move probes the pixel under it, and a switch hides them all) and the probe's vectors: arrows with heads in an SVG
// layer, thick enough for the back of a room, and their names (pushed apart where two would
// overlap); in the shininess row, the same vectors at each sphere's highlight; and, where the
// settings table's `guides` is on, the chosen light's geometry: its L over the plane (parallel for a
// directional light, converging on a point light) or a spot's cone. Placed anew whenever what they
// show changes; `marks` keeps what was placed, in the canvas's pixels, for an image that includes
// them (view/snapshot.js).
import { valueWords, wordsIn } from "../ui/i18n.js";
import { CONTRACT, PARAMS, fieldAt } from "../scene/contract.js";
import { SETTING, redrawnBy } from "../scene/settings.js";
import { highlightEdge, panels, probeSegments } from "./views.js";
import { invert4, modelMatrix, normalMatrix, projectPoint, viewProjection } from "../math/matrices.js";
import { add, cross, dot, length, normalize, rayPlane, scale, sub } from "../math/vectors.js";
import { followPointer, placeIn } from "./drag.js";
import { toStep } from "../core/values.js";
import { ARROW_SIZES, FIELD_SIZES, VECTOR_COLOURS, arrowGeometry, placeLabels } from "./arrows.js";

// A light's position and direction rounded as their sliders round them (the contract's `step`).
const POSITION_STEP = toStep(fieldAt(PARAMS.scene.fields, "lights.position").step);
const DIRECTION_STEP = toStep(fieldAt(PARAMS.scene.fields, "lights.direction").step);

// The store's topics the overlays show.
const SHOWN = ["scene", "frozen", "target", "aside", ...redrawnBy("overlays")];
const HANDLE_REACH = 0.85;     // a directional light's sphere fills this much of the panel's shorter half
const AIM_LENGTH = 0.8;        // a spot's aim handle: this far from the light, along its direction
const SVG_NS = "http://www.w3.org/2000/svg";
const FIELD = 7;               // the L field: FIELD x FIELD arrows over the plane
const FIELD_LENGTH = 0.3;      // each this long, world units, along L
const RIM_POINTS = 48;         // the spot cone's rim, a polygon of this many corners

const svgElement = (name, attributes) => {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  return e;
};

// The arrow as an SVG group: a shaft over a black outline, and a head outlined in black, to
// stand out on any shading.
function arrowShape(x0, y0, x1, y1, colour, sizes) {
  const { base, head } = arrowGeometry(x0, y0, x1, y1, sizes);
  const line = { x1: x0, y1: y0, x2: base[0], y2: base[1], "stroke-linecap": "round" };
  const g = svgElement("g", {});
  g.append(svgElement("line", { ...line, stroke: "#000", "stroke-width": sizes.shaft + 2 }),
    svgElement("line", { ...line, stroke: colour, "stroke-width": sizes.shaft }),
    svgElement("polygon", { points: head.map((p) => p.join(",")).join(" "), fill: colour, stroke: "#000", "stroke-width": 1.5 }));
  return g;
}

// The plane shape's surface in world space: {at(x, z) (a point of its [-1, 1]^2), up (its unit
// normal)}; null for another shape (the guides lie on the plane).
function planeOf(scene) {
  if (scene.mesh.shape !== "plane" || scene.mesh.file) return null;
  const m = modelMatrix(scene.transform), n = normalMatrix(m);
  const at = (x, z) => [0, 1, 2].map((i) => m[i][0] * x + m[i][2] * z + m[i][3]);
  return { at, up: normalize([n[0][1], n[1][1], n[2][1]]) };
}

// A spot's cone: {rim, axis}: the world points where rays at the cutoff half-angle theta_c from
// the axis D meet the plane (or, where one misses it, as far along as the object's centre), and
// where the axis itself does.
function cone(light, scene, plane) {
  const axis = normalize(light.direction), pos = light.position;
  const u = normalize(cross(axis, Math.abs(axis[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0])), v = cross(axis, u);
  const c = (light.cutoff * Math.PI) / 180;
  const far = Math.max(length(sub(scene.transform.translate, pos)), 0.5);
  const reach = (dir) => {
    const t = plane ? dot(sub(plane.at(0, 0), pos), plane.up) / dot(dir, plane.up) : -1;
    return add(pos, scale(dir, t > 0 && t < 4 * far ? t : far));
  };
  const rim = Array.from({ length: RIM_POINTS }, (_, k) => {
    const phi = (2 * Math.PI * k) / RIM_POINTS;
    return reach(add(scale(axis, Math.cos(c)), scale(add(scale(u, Math.cos(phi)), scale(v, Math.sin(phi))), Math.sin(c))));
  });
  return { rim, axis: reach(axis) };
}

// The two rim points (screen [x, y]) the cone's sides touch as seen from its apex: the rays from
// the apex at the least and the greatest angle from the one to the axis' end; [] where the apex
// looks down the cone (it lies inside the rim on screen).
function coneSides(apex, rim, end) {
  const ref = Math.atan2(end[1] - apex[1], end[0] - apex[0]);
  const turn = rim.map(([x, y]) => { let a = Math.atan2(y - apex[1], x - apex[0]) - ref; while (a > Math.PI) a -= 2 * Math.PI; while (a < -Math.PI) a += 2 * Math.PI; return a; });
  const lo = Math.min(...turn), hi = Math.max(...turn);
  return hi - lo < Math.PI ? [rim[turn.indexOf(lo)], rim[turn.indexOf(hi)]] : [];
}

// The radius of a directional light's handle sphere about the camera's target: seen from the eye,
// the sphere's outline (angular radius asin(R / d)) fills HANDLE_REACH of the panel's shorter half.
function handleRadius(camera, rect) {
  const d = length(sub(camera.eye, camera.target));
  return d * Math.sin(Math.atan(HANDLE_REACH * Math.tan((camera.fov_y * Math.PI) / 360) * Math.min(1, rect[2] / rect[3])));
}

// Where a light's handles sit in a panel of `rect`: {main, aim?} in world space; a directional
// light's upstream of the target, on its handle sphere: target - R D / |D|.
function handlePoints(light, camera, rect) {
  if (light.type === "directional") return { main: sub(camera.target, scale(light.direction, handleRadius(camera, rect) / length(light.direction))) };
  const out = { main: light.position };
  if (light.type === "spot") out.aim = add(light.position, scale(light.direction, AIM_LENGTH / length(light.direction)));
  return out;
}

function element(className, text, x, y) {
  const d = document.createElement("div");
  d.className = className;
  d.textContent = text;
  d.style.left = `${x}px`;
  d.style.top = `${y}px`;
  return d;
}

const CLICK_SLOP = 4;   // pixels a press on a handle may move and still be a click (a probe)

// Where the ray o + t d (d unit) meets the sphere |X - c| = R first; where it passes by, its point
// nearest c (beyond the outline, the handle keeps to the plane through c that the ray crosses).
function onSphere(o, d, c, R) {
  const b = dot(d, sub(o, c)), disc = b * b - (dot(sub(o, c), sub(o, c)) - R * R);
  const t = disc >= 0 ? (-b - Math.sqrt(disc) > 0 ? -b - Math.sqrt(disc) : -b + Math.sqrt(disc)) : -b;
  return add(o, scale(d, t));
}

// onClick(px, py): a click at that pixel of the canvas's drawing buffer (the probe).
export function createOverlays({ store, frame, canvas, overlay, divider, onClick = () => {} }) {
  // A world point in the canvas's w x h pixels, through a panel's [x, y, w, h]; null behind the eye.
  const onScreen = (vp, rect, p) => {
    const { ndc, w: depth } = projectPoint(vp, p);
    return depth <= 0 ? null : [rect[0] + ((ndc[0] + 1) / 2) * rect[2], rect[1] + ((1 - ndc[1]) / 2) * rect[3]];
  };

  let marks = { sx: 1, sy: 1, labels: [], arrows: [] };
  let held = null;   // the handle being dragged: {panel, light, role, point}, its world point under the pointer
  function place() {
    const { w, h } = frame.applyLayout();
    const box = canvas.getBoundingClientRect();
    const sx = box.width / w, sy = box.height / h;
    const words = wordsIn(store.ui.lang);
    const list = panels(store, w, h, words, store.aside);
    overlay.replaceChildren();
    marks = { sx, sy, labels: [], arrows: [] };
    for (const p of list) {
      if (!p.label) continue;
      overlay.append(element("panel-label", p.label, (p.scissor[0] + 4) * sx, (p.scissor[1] + 4) * sy));
      marks.labels.push({ kind: "panel", text: p.label, x: p.scissor[0] + 4, y: p.scissor[1] + 4 });
    }
    const wipe = store.ui.view === "split" && store.ui.split === "wipe";
    divider.hidden = !wipe;
    divider.style.left = `${store.ui.divider * 100}%`;
    if (store.ui.handles) {
      const rects = [];
      list.forEach((p, k) => {
        // not on a frozen "before", and once where two panels share a rectangle (the wipe)
        if (p.still || rects.some((r) => r.every((v, j) => v === p.rect[j]))) return;
        rects.push(p.rect);
        showHandles(p, k, sx, sy, words);
      });
    }
    // The match's target shows its picture alone: no guides, vectors or handles of its hidden light
    // (they would give the answer away); the guides go over the student's half, clipped to it.
    // (the view's one panel: beside a box's aside, smaller, and clipped to it)
    const guided = store.target ? list.find((p) => !p.secret)
      : (store.ui.view === "single" || wipe) && { scene: { ...store.scene, camera: list[0].scene.camera }, rect: list[0].rect };
    if (guided && store.ui.guides) showGuides(guided, sx, sy, Boolean(store.target || store.aside));
    // the names placed so far (the panels' labels, then each set's vectors'): a set's names avoid them
    const view = overlay.getBoundingClientRect();
    const taken = [...overlay.querySelectorAll(".panel-label")].map((e) => e.getBoundingClientRect())
      .map((r) => [r.left - view.left, r.top - view.top, r.right - view.left, r.bottom - view.top]);
    const probe = store.probe, probed = probe && probe.panel < list.length && !list[probe.panel].secret ? probe.panel : -1;
    // the shininess row: N, L, R, V at each sphere's highlight, on its edge (view/views.js); the
    // probed panel shows the probe's vectors instead (one set a panel, in the panels' order)
    const row = store.ui.view === "shininess" && !store.target;
    list.forEach((p, k) => {
      const edge = row && k !== probed && highlightEdge(p.scene, store.ui.light);
      if (edge) showVectors(p, edge, w, h, sx, sy, taken, ["N", "L", "R", "V"]);
      else if (k === probed) showVectors(p, probe.values, w, h, sx, sy, taken);
    });
  }

  // The live lights' handles over panel k, each clamped into its scissor (class "outside" where it was off it).
  function showHandles(panel, k, sx, sy, words) {
    const camera = panel.scene.camera, rect = panel.rect, [x0, y0, cw, ch] = panel.scissor;
    const vp = viewProjection(camera, rect[2], rect[3]);
    store.scene.lights.forEach((light, i) => {
      for (const [role, point] of Object.entries(handlePoints(light, camera, rect))) {
        const here = held && held.panel === k && held.light === i && held.role === role ? held.point : point;
        const at = onScreen(vp, rect, here);
        if (!at) continue;                                     // behind the eye
        const x = Math.min(x0 + cw, Math.max(x0, at[0])), y = Math.min(y0 + ch, Math.max(y0, at[1]));
        const outside = x !== at[0] || y !== at[1] ? " outside" : "";
        const g = element(`gizmo ${light.type} ${role}${outside}`, role === "main" ? String(i + 1) : "→", x * sx, y * sy);
        g.dataset.light = String(i);
        g.dataset.role = role;
        g.dataset.panel = String(k);
        g.title = `${words("light")} ${i + 1} (${valueWords(store.ui.lang, "type", light.type, CONTRACT)})`;
        g.addEventListener("pointerdown", (e) => dragHandle(e, panel, k, i, role, point));
        overlay.append(g);
      }
    });
  }

  // The chosen light's geometry, in an SVG layer under the probe's: a spot's cone (its rim on the
  // plane, lines from the light to it, the axis dashed); for the other types a field of L (unit,
  // towards the light) over the plane, the same everywhere for a directional light, converging on
  // a point light.
  // panel: {scene, rect} the guides are drawn over (the whole view, or the match's own half: clip).
  function showGuides(panel, sx, sy, clip) {
    const scene = panel.scene, lights = scene.lights, [x0, y0, w, h] = panel.rect;
    const light = lights[Math.min(store.ui.light, lights.length - 1)];
    if (!light) return;
    const vp = viewProjection(scene.camera, w, h);
    const css = (p) => { const at = onScreen(vp, [0, 0, w, h], p); return at && [at[0] * sx, at[1] * sy]; };
    const svg = svgElement("svg", { class: "light-guides", width: w * sx, height: h * sy, "aria-hidden": "true" });
    svg.style.left = `${x0 * sx}px`;
    svg.style.top = `${y0 * sy}px`;
    if (clip) svg.style.overflow = "hidden";
    const plane = planeOf(scene);
    if (light.type === "spot" && light.cutoff < 180) {
      const apex = css(light.position), shape = cone(light, scene, plane);
      const rim = shape.rim.map(css), end = css(shape.axis);
      if (rim.every(Boolean)) {
        svg.append(svgElement("polygon", { class: "spot-rim", points: rim.map((p) => p.map((x) => x.toFixed(1)).join(",")).join(" ") }));
        if (apex && end) {
          for (const [x, y] of coneSides(apex, rim, end)) svg.append(svgElement("line", { class: "spot-edge", x1: apex[0], y1: apex[1], x2: x, y2: y }));
          svg.append(svgElement("line", { class: "spot-axis", x1: apex[0], y1: apex[1], x2: end[0], y2: end[1] }));
        }
      }
    } else if (plane) {
      const colour = `rgb(${VECTOR_COLOURS.L.map((c) => Math.round(255 * c)).join(",")})`;
      // a directional light is at infinity: one screen arrow, L's at the plane's centre, at every point
      // (an orthographic cue: in perspective the parallel arrows would fan out from their vanishing point)
      const middle = plane.at(0, 0), c0 = css(middle);
      const c1 = light.type === "directional" && c0 && length(light.direction) > 1e-6
        ? css(add(middle, scale(normalize(light.direction), -FIELD_LENGTH))) : null;
      const sun = c1 && [c1[0] - c0[0], c1[1] - c0[1]];
      for (let i = 0; i < FIELD; i++) {
        for (let j = 0; j < FIELD; j++) {
          const p = plane.at(-1 + (2 * (i + 0.5)) / FIELD, -1 + (2 * (j + 0.5)) / FIELD);
          const towards = light.type === "directional" ? scale(light.direction, -1) : sub(light.position, p);
          if (!(length(towards) > 1e-6)) continue;
          const a = css(p), b = sun ? a && [a[0] + sun[0], a[1] + sun[1]] : css(add(p, scale(normalize(towards), FIELD_LENGTH)));
          if (!a || !b) continue;
          const g = arrowShape(a[0], a[1], b[0], b[1], colour, FIELD_SIZES);
          g.dataset.field = "L";
          svg.append(g);
        }
      }
    }
    overlay.append(svg);
  }

  // The probe's vectors from the probed point: an arrow each, in an SVG layer over the canvas
  // (CSS pixels), and its name at its tip.
  // The vectors of a point (the probe's values, or a highlight's) from that point: an arrow each,
  // in an SVG layer over the canvas (CSS pixels), and its name at its tip; `names`: those drawn.
  // taken: the boxes of the names placed before ([x0, y0, x1, y1], CSS px): avoided, and this set's added.
  function showVectors(panel, values, w, h, sx, sy, taken, names) {
    const vp = viewProjection(panel.scene.camera, panel.rect[2], panel.rect[3]);
    const from = onScreen(vp, panel.rect, values.P);
    if (!from) return;
    const sizes = ARROW_SIZES[store.ui.large ? "large" : "normal"];
    const svg = svgElement("svg", { class: "vector-arrows", width: w * sx, height: h * sy, "aria-hidden": "true" });
    const labels = [], segments = [];
    for (const s of probeSegments(values, store.ui.light, names)) {
      const at = onScreen(vp, panel.rect, s.to);
      if (!at) continue;
      const colour = `rgb(${s.colour.map((c) => Math.round(255 * c)).join(",")})`;
      const g = arrowShape(from[0] * sx, from[1] * sy, at[0] * sx, at[1] * sy, colour, sizes);
      g.dataset.vector = s.name;
      svg.append(g);
      marks.arrows.push({ name: s.name, colour, x0: from[0], y0: from[1], x1: at[0], y1: at[1] });
      segments.push([[from[0] * sx, from[1] * sy], [at[0] * sx, at[1] * sy]]);
      if (at[0] >= 0 && at[1] >= 0 && at[0] <= w && at[1] <= h) labels.push({ tip: [at[0] * sx, at[1] * sy], from: [from[0] * sx, from[1] * sy], s, colour });
    }
    overlay.append(svg);
    // Each name beyond its arrow's tip, moved off every arrow and the other names (at grazing
    // angles the arrows crowd the point). The class's transform sets a label's box 1.2 of its
    // height above its anchor: its centre is 0.7 of a height above.
    for (const l of labels) {
      l.d = element("vector-label", l.s.name, 0, 0);
      l.d.style.color = l.colour;
      overlay.append(l.d);
      const box = l.d.getBoundingClientRect();
      [l.w, l.h] = [box.width, box.height];
      const dx = l.tip[0] - l.from[0], dy = l.tip[1] - l.from[1], len = Math.hypot(dx, dy) || 1;
      const reach = len > 1 ? Math.max(l.w, l.h) / 2 + 4 : 0;
      [l.x, l.y] = [l.tip[0] + (dx / len) * reach, l.tip[1] + (dy / len) * reach];
    }
    // the handles' badges ("1", "→") are there already: a name goes beside them, not under them
    const badges = [...overlay.querySelectorAll(".gizmo")].map((g) => {
      const x = parseFloat(g.style.left), y = parseFloat(g.style.top), half = 0.8 * parseFloat(getComputedStyle(g).fontSize) + 2;
      return [x - half, y - half, x + half, y + half];
    });
    placeLabels(labels, segments, { bounds: [0, 0, w * sx, h * sy], avoid: badges.concat(taken) });
    for (const l of labels) taken.push([l.x - l.w / 2, l.y - l.h / 2, l.x + l.w / 2, l.y + l.h / 2]);
    for (const l of labels) {
      const x = l.x, y = l.y + 0.7 * l.h;   // the anchor of the box centred at (l.x, l.y)
      l.d.style.left = `${x}px`;
      l.d.style.top = `${y}px`;
      marks.labels.push({ kind: "vector", text: l.s.name, x: x / sx, y: y / sy, colour: l.colour });
    }
  }

  // Drag handle `role` of light i in panel k, which starts at world point `start`: each move puts
  // the handle's world point on the ray through the pointer (kept inside the panel).
  function dragHandle(e, panel, k, i, role, start) {
    if (e.button !== 0) return;
    e.preventDefault();
    e.stopPropagation();
    const camera = panel.scene.camera, rect = panel.rect, [x0, y0, cw, ch] = panel.scissor;
    const inv = invert4(viewProjection(camera, rect[2], rect[3]));
    const forward = normalize(sub(camera.target, camera.eye));
    let moved = false;
    followPointer((ev) => {
      if (!moved && Math.hypot(ev.clientX - e.clientX, ev.clientY - e.clientY) < CLICK_SLOP) return;
      moved = true;
      const [u, v] = placeIn(canvas, ev);
      const [w, h] = frame.size;   // the view's pixels, whatever the buffer drawn while it moves
      const px = Math.min(x0 + cw, Math.max(x0, u * w)), py = Math.min(y0 + ch, Math.max(y0, v * h));
      const nx = ((px - rect[0]) / rect[2]) * 2 - 1, ny = 1 - ((py - rect[1]) / rect[3]) * 2;
      const near = projectPoint(inv, [nx, ny, -1]).ndc, far = projectPoint(inv, [nx, ny, 1]).ndc;
      const light = store.scene.lights[i];
      const p = light.type === "directional" ? onSphere(near, normalize(sub(far, near)), camera.target, handleRadius(camera, rect))
        : rayPlane(near, sub(far, near), start, forward);
      if (!p) return;
      held = { panel: k, light: i, role, point: p };
      // the light's numbers at their controls' steps, as a slider gives them (a handle's exact point is
      // no more the lesson's than -1.05992246 is); a directional light's D of length 1
      const aim = (d) => { const D = d.map(DIRECTION_STEP); if (length(D) > 1e-6) store.editScene(["lights", i, "direction"], D); };
      if (light.type === "directional") aim(normalize(sub(camera.target, p)));
      else if (role === "main") store.editScene(["lights", i, "position"], p.map(POSITION_STEP));
      else aim(sub(p, light.position));
    }, (ev, cancelled) => {
      held = null;
      if (moved || cancelled) { place(); return; }
      const [u, v] = placeIn(canvas, ev);     // a click: the handle does not hide the surface
      if (u >= 0 && u < 1 && v >= 0 && v < 1) onClick(Math.floor(u * frame.size[0]), Math.floor(v * frame.size[1]));
    }, e.pointerId);
  }

  divider.addEventListener("pointerdown", (e) => {
    e.preventDefault();
    const [lo, hi] = SETTING.divider.range;
    followPointer((ev) => store.set({ divider: Math.min(hi, Math.max(lo, placeIn(canvas, ev)[0])) }));
  });
  store.subscribe(SHOWN, place);
  window.addEventListener("resize", place);
  place();
  return { place, get marks() { return marks; } };
}
