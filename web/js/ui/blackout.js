// ui/blackout.js: the black screen of presentation software (what a clicker's "b" or "." asks for):
// a black layer over the whole page. The next key (any: the key table's first row, ui/keys.js), or
// a click, takes it away, and does nothing else: no shortcut, no lesson step. The scene and the
// page under it stay as they were.
export function setupBlackout() {
  const layer = document.createElement("div");
  layer.id = "blackout";
  layer.hidden = true;
  layer.setAttribute("aria-hidden", "true");
  document.body.append(layer);
  const watchers = [];      // told when it shows or goes (the presenter's window, lesson/presenter.js)
  const set = (on) => { if (layer.hidden === on) { layer.hidden = !on; for (const f of watchers) f(); } };
  const hide = () => set(false);
  // A click on the layer: the page under it never sees the press (no probe, no orbit).
  for (const type of ["pointerdown", "pointerup", "mousedown"]) layer.addEventListener(type, (e) => e.stopPropagation());
  layer.addEventListener("click", (e) => { e.stopPropagation(); hide(); });
  return { show: () => set(true), hide, get shown() { return !layer.hidden; }, onChange: (f) => watchers.push(f) };
}
