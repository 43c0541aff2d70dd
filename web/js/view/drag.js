// view/drag.js: follow the pointer from a pointerdown until it is let go, anywhere in the window (the
// camera's orbit, a light's handle, the split view's divider).

// onMove(event) at each move; onEnd(event) once, when the button is released.
export function followPointer(onMove, onEnd) {
  const move = (e) => onMove(e);
  const up = (e) => {
    window.removeEventListener("pointermove", move);
    window.removeEventListener("pointerup", up);
    if (onEnd) onEnd(e);
  };
  window.addEventListener("pointermove", move);
  window.addEventListener("pointerup", up);
}

// The pointer's place in an element: [x, y] in [0, 1], from its top left.
export function placeIn(element, e) {
  const box = element.getBoundingClientRect();
  return [(e.clientX - box.left) / box.width, (e.clientY - box.top) / box.height];
}
