// core/errors.js: the page's own error classes that more than one room tells apart (ui/messages.js says
// them without a stack; main.js shows the no-WebGL2 page).

export class WebGLUnavailable extends Error {}
