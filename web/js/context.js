// context.js: the canvas's WebGL2 context, asked for as soon as the page loads. Creating a context
// takes the browser's GPU process a few hundred milliseconds (most of the time to the first frame
// in software WebGL); index.html loads this module on its own, ahead of the rest, so that the
// context gets ready while the other modules and the data are still downloading. The renderer
// (renderer.js) asks for the same canvas's context with the same attributes and gets this one.

// antialias off: one sample per pixel, as the goldens; preserveDrawingBuffer: readable later.
export const CONTEXT_ATTRIBUTES = { antialias: false, preserveDrawingBuffer: true, alpha: true, premultipliedAlpha: false };

// The canvas's context (null where the browser offers no WebGL2).
export const getContext = (canvas) => canvas.getContext("webgl2", CONTEXT_ATTRIBUTES);

const view = document.querySelector("#view");
// The first call that needs an answer from the GPU process waits for the context to be made;
// asking for an extension here would wait now, so nothing else is asked yet.
if (view) getContext(view);
