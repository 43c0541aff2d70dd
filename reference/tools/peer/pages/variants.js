// variants.js: diagnosis only. Each variant changes, on this benchmark's copy, one lever of
// issue 9, so that levers.py can measure it against the page's renderer as it is:
//   nocull    the renderer's back-face culling switched off (renderer.features.cull)
//   loop      the shader's loop over the lights instead of one unrolled call per light
//   cull      back faces culled always, by patching the context (wrong for open meshes: the
//             benchmark's pixel comparison shows where)
//   prepass   a depth-only pre-pass (same vertex shader, empty fragment shader), then the
//             shading pass with depthFunc LEQUAL: every visible pixel shaded once
//   ulocs     uniform locations and active-uniform lists looked up once per program
//   none      nothing changed: a second canvas as the page draws, the control (A/A) of the method
// The benchmark compares every variant's picture with the unchanged one (same_pixels).
const KNOWN = ["nocull", "loop", "cull", "prepass", "ulocs", "none"];

// The renderer's own switches (renderer.js features; shaderDefines' unrollUpTo) for the variants.
export function rendererFeatures(variants) {
  const out = {};
  if (variants.includes("nocull")) out.cull = false;
  if (variants.includes("loop")) out.unrollUpTo = 0;
  return out;
}

function patchCull(gl) {
  const disable = gl.disable.bind(gl);
  gl.disable = (cap) => {
    if (cap === gl.CULL_FACE) { gl.enable(gl.CULL_FACE); gl.cullFace(gl.BACK); gl.frontFace(gl.CCW); return; }
    disable(cap);
  };
}

function patchUniformLookups(gl) {
  const locations = new Map(), actives = new Map(), counts = new Map();
  const getUniformLocation = gl.getUniformLocation.bind(gl);
  const getActiveUniform = gl.getActiveUniform.bind(gl);
  const getProgramParameter = gl.getProgramParameter.bind(gl);
  const per = (map, prog) => { if (!map.has(prog)) map.set(prog, new Map()); return map.get(prog); };
  gl.getUniformLocation = (prog, name) => {
    const m = per(locations, prog);
    if (!m.has(name)) m.set(name, getUniformLocation(prog, name));
    return m.get(name);
  };
  gl.getActiveUniform = (prog, i) => {
    const m = per(actives, prog);
    if (!m.has(i)) m.set(i, getActiveUniform(prog, i));
    return m.get(i);
  };
  gl.getProgramParameter = (prog, p) => {
    if (p !== gl.ACTIVE_UNIFORMS) return getProgramParameter(prog, p);
    if (!counts.has(prog)) counts.set(prog, getProgramParameter(prog, p));
    return counts.get(prog);
  };
}

// Depth pre-pass: before each triangle draw of a shading program, the same draw with the same
// vertex shader and an empty fragment shader into depth only.
function patchPrepass(gl) {
  const names = new WeakMap();            // location -> uniform name
  const values = new Map();               // name -> last matrix set
  const vertexSource = new WeakMap();     // program -> its vertex shader's source
  const sources = new WeakMap();
  const depthPrograms = new Map();
  let current = null;
  const shaderSource = gl.shaderSource.bind(gl), attachShader = gl.attachShader.bind(gl);
  gl.shaderSource = (s, src) => { sources.set(s, src); shaderSource(s, src); };
  gl.attachShader = (p, s) => {
    if (gl.getShaderParameter(s, gl.SHADER_TYPE) === gl.VERTEX_SHADER) vertexSource.set(p, sources.get(s));
    attachShader(p, s);
  };
  const getUniformLocation = gl.getUniformLocation.bind(gl);
  gl.getUniformLocation = (p, name) => { const loc = getUniformLocation(p, name); if (loc) names.set(loc, name); return loc; };
  const uniformMatrix4fv = gl.uniformMatrix4fv.bind(gl);
  gl.uniformMatrix4fv = (loc, t, v) => { if (loc && names.has(loc)) values.set(names.get(loc), Array.from(v)); uniformMatrix4fv(loc, t, v); };
  const useProgram = gl.useProgram.bind(gl);
  gl.useProgram = (p) => { current = p; useProgram(p); };
  const depthProgram = (vsrc) => {
    if (!depthPrograms.has(vsrc)) {
      const compile = (type, src) => { const s = gl.createShader(type); shaderSource(s, src); gl.compileShader(s); return s; };
      const p = gl.createProgram();
      attachShader(p, compile(gl.VERTEX_SHADER, vsrc));
      attachShader(p, compile(gl.FRAGMENT_SHADER, "#version 300 es\nprecision highp float;\nout vec4 o_colour;\nvoid main() { o_colour = vec4(0.0); }\n"));
      // (vsrc is the page's vertex shader: its layout(location = N) places the attributes)
      gl.linkProgram(p);
      if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(`prepass: ${gl.getProgramInfoLog(p)}`);
      depthPrograms.set(vsrc, { p, model: getUniformLocation(p, "u_model"), vp: getUniformLocation(p, "u_viewProjection"), nm: getUniformLocation(p, "u_normalMatrix") });
    }
    return depthPrograms.get(vsrc);
  };
  const drawElements = gl.drawElements.bind(gl);
  gl.drawElements = (mode, count, type, offset) => {
    const vsrc = current && vertexSource.get(current);
    if (mode !== gl.TRIANGLES || !vsrc || !vsrc.includes("u_model") || vsrc.includes("SHADING_VERTEX\n")) {
      drawElements(mode, count, type, offset);
      return;
    }
    const shading = current, d = depthProgram(vsrc);
    useProgram(d.p);
    uniformMatrix4fv(d.model, false, values.get("u_model"));
    uniformMatrix4fv(d.vp, false, values.get("u_viewProjection"));
    if (d.nm) gl.uniformMatrix3fv(d.nm, false, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    gl.colorMask(false, false, false, false);
    drawElements(mode, count, type, offset);
    gl.colorMask(true, true, true, true);
    gl.depthFunc(gl.LEQUAL);
    gl.depthMask(false);
    useProgram(shading);
    drawElements(mode, count, type, offset);
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
  };
}

// Patch the next webgl2 context the canvas hands out; returns the function that stops patching.
export function applyVariants(canvas, variants, scene) {
  for (const v of variants) if (!KNOWN.includes(v)) throw new Error(`unknown variant ${v}; allowed: ${KNOWN.join(", ")}`);
  if (!variants.some((v) => ["cull", "prepass", "ulocs"].includes(v))) return () => {};
  const getContext = canvas.getContext;
  canvas.getContext = function (type, attrs) {
    const gl = getContext.call(this, type, attrs);
    if (type !== "webgl2" || !gl) return gl;
    if (variants.includes("cull")) patchCull(gl);
    if (variants.includes("prepass")) patchPrepass(gl);
    if (variants.includes("ulocs")) patchUniformLookups(gl);
    return gl;
  };
  return () => { delete canvas.getContext; };
}
