// view/snapshot.js: the picture as an image to save (scene/io.js saveImage): opaque, the scene's background
// where no surface is (the canvas holds alpha 0 there); for slides, with what lies over the view
// too: the probe's arrows and names and the panels' labels (view/overlays.js marks), and above the
// picture the lesson step's title and caption.
import { ARROW_SIZES, arrowGeometry } from "./arrows.js";

const css = (rgb) => `rgb(${rgb.map((c) => Math.round(255 * Math.min(1, Math.max(0, c)))).join(",")})`;

// `text` cut into lines no wider than `width` on ctx's font.
function wrap(ctx, text, width) {
  const lines = [];
  let line = "";
  for (const word of text.split(/\s+/).filter(Boolean)) {
    const tried = line ? `${line} ${word}` : word;
    if (line && ctx.measureText(tried).width > width) { lines.push(line); line = word; } else line = tried;
  }
  if (line) lines.push(line);
  return lines;
}

// A 16:9 slide (SLIDE px): the view drawn at `area`'s size on its left, filling the slide's height;
// with `lesson` ({title, caption}) the step's title and caption in a column on its right, large
// enough for the back of a room. slideArea(lesson): [w, h], the room the view is drawn in.
export const SLIDE = [1920, 1080];
const COLUMN = 0.34;                                   // the text column's share of the slide's width
export const slideArea = (lesson) => [lesson ? Math.round(SLIDE[0] * (1 - COLUMN)) : SLIDE[0], SLIDE[1]];
export function slide({ canvas, background, lesson = null }) {
  const [W, H] = SLIDE, [aw] = slideArea(lesson);
  const out = document.createElement("canvas");
  out.width = W;
  out.height = H;
  const ctx = out.getContext("2d");
  ctx.fillStyle = css(background);
  ctx.fillRect(0, 0, W, H);
  ctx.drawImage(canvas, 0, 0, aw, H);
  if (!lesson) return out;
  ctx.fillStyle = "#1b1d22";                            // the page's own backing: 7:1 and more for its text
  ctx.fillRect(aw, 0, W - aw, H);
  const pad = 40, width = W - aw - 2 * pad;
  let y = pad;
  ctx.textBaseline = "top";
  ctx.fillStyle = "#e9e9ec";
  for (const [text, size, bold] of [[lesson.title, 48, true], [lesson.caption, 34, false]]) {
    ctx.font = `${bold ? "700 " : ""}${size}px system-ui, sans-serif`;
    for (const line of wrap(ctx, text, width)) { ctx.fillText(line, aw + pad, y); y += 1.3 * size; }
    y += 0.6 * size;
  }
  return out;
}

// A 2D canvas of `canvas` (the WebGL view) on `background` ([r, g, b] in 0..1). With `marks`
// ({sx, sy, arrows, labels}, view/overlays.js) the overlays are drawn too, their sizes as on the page
// (fontPx: the overlay's font size in CSS pixels; large: large text); with `lesson` ({title,
// caption}) a band above the picture holds them.
export function snapshot({ canvas, background, marks = null, fontPx = 15, large = false, lesson = null }) {
  const w = canvas.width, h = canvas.height;
  const k = marks ? 1 / marks.sx : 1;                  // CSS pixels -> the canvas's pixels
  const font = fontPx * k;
  const out = document.createElement("canvas");
  const ctx = out.getContext("2d");
  // The lesson's band: its title on one line, its caption wrapped, measured before the size is set.
  let band = [];
  if (lesson) {
    ctx.font = `${font}px system-ui, sans-serif`;
    band = [{ text: lesson.title, bold: true }, ...wrap(ctx, lesson.caption, w - 2 * font).map((text) => ({ text }))];
  }
  const bandH = band.length ? Math.ceil((band.length * 1.35 + 1) * font) : 0;
  out.width = w;
  out.height = h + bandH;
  ctx.fillStyle = css(background);
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(canvas, 0, bandH);
  ctx.textBaseline = "top";
  band.forEach((line, i) => {
    ctx.font = `${line.bold ? "700 " : ""}${font}px system-ui, sans-serif`;
    ctx.fillStyle = "#e9e9ec";
    ctx.fillText(line.text, font, (0.5 + 1.35 * i) * font);
  });
  if (!marks) return out;
  ctx.translate(0, bandH);
  // The probe's arrows: a shaft over a black outline, a head outlined in black (as view/overlays.js).
  const sizes = Object.fromEntries(Object.entries(ARROW_SIZES[large ? "large" : "normal"]).map(([n, v]) => [n, v * k]));
  ctx.lineCap = "round";
  for (const a of marks.arrows) {
    const { base, head } = arrowGeometry(a.x0, a.y0, a.x1, a.y1, sizes);
    for (const [colour, width] of [["#000", sizes.shaft + 2 * k], [a.colour, sizes.shaft]]) {
      ctx.beginPath();
      ctx.moveTo(a.x0, a.y0);
      ctx.lineTo(base[0], base[1]);
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.stroke();
    }
    ctx.beginPath();
    head.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.closePath();
    ctx.fillStyle = a.colour;
    ctx.fill();
    ctx.lineWidth = 1.5 * k;
    ctx.strokeStyle = "#000";
    ctx.stroke();
  }
  // The labels: a panel's on a dark box at its corner, a vector's name above its tip.
  for (const l of marks.labels) {
    if (l.kind === "panel") {
      const size = 0.85 * font;
      ctx.font = `${size}px system-ui, sans-serif`;
      ctx.fillStyle = "rgba(0, 0, 0, 0.6)";
      ctx.fillRect(l.x, l.y, ctx.measureText(l.text).width + 0.6 * size, 1.25 * size);
      ctx.fillStyle = "#e9e9ec";
      ctx.textAlign = "left";
      ctx.textBaseline = "top";
      ctx.fillText(l.text, l.x + 0.3 * size, l.y + 0.1 * size);
    } else {
      const size = font * (large ? 1.25 : 1);
      ctx.font = `700 ${size}px system-ui, sans-serif`;
      ctx.textAlign = "center";
      ctx.textBaseline = "bottom";
      ctx.lineWidth = 3 * k;
      ctx.strokeStyle = "#000";
      ctx.strokeText(l.text, l.x, l.y - 0.2 * size);
      ctx.fillStyle = l.colour;
      ctx.fillText(l.text, l.x, l.y - 0.2 * size);
    }
  }
  return out;
}
