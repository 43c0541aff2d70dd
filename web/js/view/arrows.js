// view/arrows.js: the probe's vectors as drawn, over the view and in the diagram: their colours, the
// arrows' sizes and shape, and their labels kept apart.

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

// Labels [{x, y}] moved down, in place, until no two are closer than `gap` pixels.
export function spreadLabels(labels, gap) {
  const placed = [];
  for (const l of [...labels].sort((a, b) => a.y - b.y)) {
    for (let tries = 0; tries < 12 && placed.some((p) => Math.abs(p.x - l.x) < gap * 1.5 && Math.abs(p.y - l.y) < gap); tries++) l.y += gap / 2;
    placed.push(l);
  }
  return labels;
}

export const VECTOR_COLOURS = { N: [1, 1, 1], L: [1, 0.85, 0.2], V: [0.3, 0.8, 1], R: [1, 0.3, 0.3], H: [0.4, 1, 0.4] };
