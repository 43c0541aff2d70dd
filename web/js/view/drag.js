// view/drag.js: follow the pointer from a pointerdown until it is let go, anywhere in the window (the
// camera's orbit, a light's handle, the split view's divider).

// onMove(event) at each move; onEnd(event, cancelled) once, when the button is released or the
// browser cancels the pointer; `id`: follow that pointer alone (one finger of several).
export function followPointer(onMove, onEnd, id = null) {
  const mine = (e) => id === null || e.pointerId === id;
  const move = (e) => { if (mine(e)) onMove(e); };
  const up = (e) => {
    if (!mine(e)) return;
    window.removeEventListener("pointermove", move);
    window.removeEventListener("pointerup", up);
    window.removeEventListener("pointercancel", up);
    if (onEnd) onEnd(e, e.type === "pointercancel");
  };
  window.addEventListener("pointermove", move);
  window.addEventListener("pointerup", up);
  window.addEventListener("pointercancel", up);
}

// The pointer's place in an element: [x, y] in [0, 1], from its top left.
export function placeIn(element, e) {
  const box = element.getBoundingClientRect();
  return [(e.clientX - box.left) / box.width, (e.clientY - box.top) / box.height];
}
