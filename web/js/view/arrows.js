// view/arrows.js: the probe's vectors as drawn, over the view and in the diagram: their colours, the
// arrows' sizes and shape, and their labels kept apart and off the arrows.

// The probe's arrows in CSS pixels: the shaft's width, the head's length and width (large text: thicker).
export const ARROW_SIZES = { normal: { shaft: 4, head: 16, width: 14 }, large: { shaft: 6, head: 24, width: 20 } };
// The L field's arrows (view/overlays.js guides): thinner, many at once.
export const FIELD_SIZES = { shaft: 2, head: 9, width: 8 };

// An arrow from (x0, y0) to (x1, y1): its shaft's end (the head's base) and its head's three
// corners. The head shrinks on an arrow shorter than it.
export function arrowGeometry(x0, y0, x1, y1, sizes) {
  const len = Math.hypot(x1 - x0, y1 - y0) || 1;
  const ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  const head = Math.min(sizes.head, len * 0.6), half = (sizes.width / 2) * (head / sizes.head);
  const bx = x1 - ux * head, by = y1 - uy * head;
  return { base: [bx, by], head: [[x1, y1], [bx - uy * half, by + ux * half], [bx + uy * half, by - ux * half]] };
}

// Whether boxes [x0, y0, x1, y1] a and b overlap.
const overlap = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];

// Whether segment [[x0, y0], [x1, y1]] crosses box b (Liang-Barsky clipping).
function crosses([p, q], b) {
  let t0 = 0, t1 = 1;
  const dx = q[0] - p[0], dy = q[1] - p[1];
  for (const [e, f] of [[-dx, p[0] - b[0]], [dx, b[2] - p[0]], [-dy, p[1] - b[1]], [dy, b[3] - p[1]]]) {
    if (e === 0) { if (f < 0) return false; continue; }
    const t = f / e;
    if (e < 0) t0 = Math.max(t0, t); else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// Labels [{x, y, w, h}] (x, y: the centre each would have) moved, in place, to the nearest centre
// on rings about it where its box, `pad` wider, overlaps no label placed before it and crosses no
// segment (the arrows: [[x0, y0], [x1, y1]]), inside `bounds` [x0, y0, x1, y1] where given, and
// off every box of `avoid` ([x0, y0, x1, y1]: the light handles' badges, other panels' names).
// Where no such centre is near, the nearest off the other names alone (over an arrow, never over a name).
export function placeLabels(labels, segments, { pad = 2, bounds = null, avoid = [] } = {}) {
  const placed = avoid.slice();
  const boxAt = (l, x, y) => [x - l.w / 2 - pad, y - l.h / 2 - pad, x + l.w / 2 + pad, y + l.h / 2 + pad];
  const inside = (b) => !bounds || (b[0] >= bounds[0] && b[1] >= bounds[1] && b[2] <= bounds[2] && b[3] <= bounds[3]);
  const apart = (b) => inside(b) && !placed.some((p) => overlap(p, b));
  const free = (b) => apart(b) && !segments.some((s) => crosses(s, b));
  for (const l of labels) {
    const step = Math.max(l.h, 6) / 2;
    let at = null;
    for (const ok of [free, apart]) {
      for (let ring = 0; ring <= (ok === free ? 16 : 40) && !at; ring++) {
        const around = ring ? 8 + 4 * ring : 1;
        for (let k = 0; k < around && !at; k++) {
          const a = (2 * Math.PI * k) / around, x = l.x + ring * step * Math.cos(a), y = l.y + ring * step * Math.sin(a);
          if (ok(boxAt(l, x, y))) at = [x, y];
        }
      }
    }
    if (at) [l.x, l.y] = at;
    placed.push(boxAt(l, l.x, l.y));
  }
  return labels;
}

export const VECTOR_COLOURS = { N: [1, 1, 1], L: [1, 0.85, 0.2], V: [0.3, 0.8, 1], R: [1, 0.3, 0.3], H: [0.4, 1, 0.4] };
