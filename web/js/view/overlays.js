// view/overlays.js: what sits over the canvas as page elements: the panels' labels, the split view's
// divider (dragged to move it), the lights' handles (dragged in the plane through them that faces
// the camera; only those inside the view are shown, a press on one that does not move probes the
// pixel under it, and a switch hides them all) and the probe's vectors: arrows with heads in an SVG
// layer, thick enough for the back of a room, and their names (pushed apart where two would
// overlap); in the shininess row, the same vectors at each sphere's highlight. Placed anew whenever
// what they show changes; `marks` keeps what was placed, in the canvas's pixels, for an image that
// includes them (view/snapshot.js).
import { valueWords, wordsIn } from "../ui/i18n.js";
import { CONTRACT } from "../scene/contract.js";
import { SETTING, redrawnBy } from "../scene/settings.js";
import { highlightEdge, panels, probeSegments } from "./views.js";
import { invert4, projectPoint, viewProjection } from "../math/matrices.js";
import { add, length, normalize, rayPlane, scale, sub } from "../math/vectors.js";
import { followPointer, placeIn } from "./drag.js";
import { ARROW_SIZES, arrowGeometry, spreadLabels } from "./arrows.js";

// The store's topics the overlays show.
const SHOWN = ["scene", "frozen", ...redrawnBy("overlays")];
const HANDLE_DISTANCE = 2.2;   // a directional light's handle: this far from the target, upstream
const AIM_LENGTH = 0.8;        // a spot's aim handle: this far from the light, along its direction
const SVG_NS = "http://www.w3.org/2000/svg";

// The arrow as an SVG group: a shaft over a black outline, and a head outlined in black, to
// stand out on any shading.
function arrowShape(x0, y0, x1, y1, colour, sizes) {
  const { base, head } = arrowGeometry(x0, y0, x1, y1, sizes);
  const svgElement = (name, attributes) => {
    const e = document.createElementNS(SVG_NS, name);
    for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
    return e;
  };
  const line = { x1: x0, y1: y0, x2: base[0], y2: base[1], "stroke-linecap": "round" };
  const g = svgElement("g", {});
  g.append(svgElement("line", { ...line, stroke: "#000", "stroke-width": sizes.shaft + 2 }),
    svgElement("line", { ...line, stroke: colour, "stroke-width": sizes.shaft }),
    svgElement("polygon", { points: head.map((p) => p.join(",")).join(" "), fill: colour, stroke: "#000", "stroke-width": 1.5 }));
  return g;
}

// Where a light's handles sit: {main, aim?} in world space.
function handlePoints(light, camera) {
  if (light.type === "directional") return { main: sub(camera.target, scale(light.direction, HANDLE_DISTANCE / length(light.direction))) };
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

// onClick(px, py): a click at that pixel of the canvas's drawing buffer (the probe).
export function createOverlays({ store, frame, canvas, overlay, divider, onClick = () => {} }) {
  // A world point in the canvas's w x h pixels, through a panel's [x, y, w, h]; null behind the eye.
  const onScreen = (vp, rect, p) => {
    const { ndc, w: depth } = projectPoint(vp, p);
    return depth <= 0 ? null : [rect[0] + ((ndc[0] + 1) / 2) * rect[2], rect[1] + ((1 - ndc[1]) / 2) * rect[3]];
  };

  let marks = { sx: 1, sy: 1, labels: [], arrows: [] };
  function place() {
    const { w, h } = frame.applyLayout();
    const box = canvas.getBoundingClientRect();
    const sx = box.width / w, sy = box.height / h;
    const words = wordsIn(store.ui.lang);
    const list = panels(store, w, h, words);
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
    const inView = (at) => at && at[0] >= 0 && at[1] >= 0 && at[0] <= w && at[1] <= h;
    if ((store.ui.view === "single" || wipe) && store.ui.handles) {
      const camera = store.scene.camera;
      const vp = viewProjection(camera, w, h);
      store.scene.lights.forEach((light, i) => {
        for (const [role, point] of Object.entries(handlePoints(light, camera))) {
          const at = onScreen(vp, [0, 0, w, h], point);
          if (!inView(at)) continue;
          const g = element(`gizmo ${light.type} ${role}`, role === "main" ? String(i + 1) : "→", at[0] * sx, at[1] * sy);
          g.dataset.light = String(i);
          g.dataset.role = role;
          g.title = `${words("light")} ${i + 1} (${valueWords(store.ui.lang, "type", light.type, CONTRACT)})`;
          g.addEventListener("pointerdown", (e) => dragHandle(e, i, role, point));
          overlay.append(g);
        }
      });
    }
    // the shininess row: N, L, R, V at each sphere's highlight, on its edge (view/views.js)
    if (store.ui.view === "shininess") {
      for (const p of list) {
        const edge = highlightEdge(p.scene, store.ui.light);
        if (edge) showVectors(p, edge, w, h, sx, sy, ["N", "L", "R", "V"]);
      }
    }
    const probe = store.probe;
    if (probe && probe.panel < list.length) showVectors(list[probe.panel], probe.values, w, h, sx, sy);
  }

  // The vectors of a point (the probe's values, or a highlight's) from that point: an arrow each,
  // in an SVG layer over the canvas (CSS pixels), and its name at its tip; `names`: those drawn.
  function showVectors(panel, values, w, h, sx, sy, names) {
    const vp = viewProjection(panel.scene.camera, panel.rect[2], panel.rect[3]);
    const from = onScreen(vp, panel.rect, values.P);
    if (!from) return;
    const sizes = ARROW_SIZES[store.ui.large ? "large" : "normal"];
    const svg = document.createElementNS(SVG_NS, "svg");
    svg.setAttribute("class", "vector-arrows");
    svg.setAttribute("width", String(w * sx));
    svg.setAttribute("height", String(h * sy));
    svg.setAttribute("aria-hidden", "true");
    const labels = [];
    for (const s of probeSegments(values, store.ui.light, names)) {
      const at = onScreen(vp, panel.rect, s.to);
      if (!at) continue;
      const colour = `rgb(${s.colour.map((c) => Math.round(255 * c)).join(",")})`;
      const g = arrowShape(from[0] * sx, from[1] * sy, at[0] * sx, at[1] * sy, colour, sizes);
      g.dataset.vector = s.name;
      svg.append(g);
      marks.arrows.push({ name: s.name, colour, x0: from[0], y0: from[1], x1: at[0], y1: at[1] });
      if (at[0] >= 0 && at[1] >= 0 && at[0] <= w && at[1] <= h) labels.push({ x: at[0] * sx, y: at[1] * sy, s, colour });
    }
    overlay.append(svg);
    const gap = 1.3 * parseFloat(getComputedStyle(overlay).fontSize) * (store.ui.large ? 1.25 : 1);
    for (const { x, y, s, colour } of spreadLabels(labels, gap)) {
      const d = element("vector-label", s.name, x, y);
      d.style.color = colour;
      overlay.append(d);
      marks.labels.push({ kind: "vector", text: s.name, x: x / sx, y: y / sy, colour });
    }
  }

  // Drag handle `role` of light i, which starts at world point `start`.
  function dragHandle(e, i, role, start) {
    e.preventDefault();
    e.stopPropagation();
    const camera = store.scene.camera;
    const inv = invert4(viewProjection(camera, canvas.width, canvas.height));
    const forward = normalize(sub(camera.target, camera.eye));
    let moved = false;
    followPointer((ev) => {
      if (!moved && Math.hypot(ev.clientX - e.clientX, ev.clientY - e.clientY) < CLICK_SLOP) return;
      moved = true;
      const [u, v] = placeIn(canvas, ev);
      const nx = u * 2 - 1, ny = 1 - v * 2;
      const near = projectPoint(inv, [nx, ny, -1]).ndc, far = projectPoint(inv, [nx, ny, 1]).ndc;
      const p = rayPlane(near, sub(far, near), start, forward);
      if (!p) return;
      const light = store.scene.lights[i];
      const aim = (d) => { if (length(d) > 1e-6) store.editScene(["lights", i, "direction"], d); };
      if (light.type === "directional") aim(sub(camera.target, p));
      else if (role === "main") store.editScene(["lights", i, "position"], p);
      else aim(sub(p, light.position));
    }, (ev) => {
      if (moved) return;
      const [u, v] = placeIn(canvas, ev);     // a click: the handle does not hide the surface
      if (u >= 0 && u < 1 && v >= 0 && v < 1) onClick(Math.floor(u * canvas.width), Math.floor(v * canvas.height));
    });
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
