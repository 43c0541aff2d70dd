// gl/renderer.js: draws scenes with the shaders of web/shaders/ in WebGL2, one sample per pixel.
// One canvas may hold several views (split screen, one panel per term): each draw names its
// rectangle, and the camera's aspect follows that rectangle.
import { buildProgram, setUniforms } from "./program.js";
import { attributeLocations } from "./shaders.js";
import { shaderDefines, uniforms } from "./uniforms.js";
import { CONTRACT, indexOf } from "../scene/contract.js";
import { frontFaceWinding } from "./culling.js";
import { boundingSphere } from "../math/bounds.js";
import { WebGLUnavailable } from "../core/errors.js";

// What a probe pass can write (u_probeOutput in shade.frag): name -> number.
const PROBE_OUTPUTS = indexOf(CONTRACT.probe_outputs);
// The wireframe's edges: RGB and how much of it covers the shading (the rest shows through).
export const WIRE_COLOUR = [1, 0.35, 1, 0.55];
// Each vertex attribute of shade.vert and the mesh's array that feeds it (its location: shade.vert's layout).
const MESH_ATTRIBUTES = { a_position: "positions", a_normal: "normals", a_centroid: "centroids" };

export class Renderer {
  constructor(canvas, shaderFiles) {
    this.canvas = canvas;
    this.files = shaderFiles;
    // antialias off: one sample per pixel, as the goldens; preserveDrawingBuffer: readable later.
    const gl = canvas.getContext("webgl2", { antialias: false, preserveDrawingBuffer: true, alpha: true, premultipliedAlpha: false });
    if (!gl) throw new WebGLUnavailable("This browser offers no WebGL2, which the Lighting Explorer needs.");
    this.gl = gl;
    this.programs = new Map();
    this.meshes = new Map();
    this.drawn = 0;     // one more at each change of the canvas's pixels: a picture read back is the canvas's while it holds
    // Nothing is asked of the GPU process here: its first answer waits until the context is made,
    // which the page spends building its panels instead (the getters below ask when first needed).
    // What the renderer does to shade each visible pixel once; switchable for the peer
    // benchmark's levers (reference/tools/peer/levers.py), which measure each against the others.
    //   cull: skip back faces where no pixel can change (gl/culling.js)
    this.features = { cull: true };
  }

  // Float colour targets, which the probe reads its values from.
  get floatTargets() {
    if (this._floatTargets === undefined) this._floatTargets = !!this.gl.getExtension("EXT_color_buffer_float");
    return this._floatTargets;
  }

  // Whether fragment shaders have a full float (the probe's values and the goldens assume one).
  get fragmentHighp() {
    const hp = this.gl.getShaderPrecisionFormat(this.gl.FRAGMENT_SHADER, this.gl.HIGH_FLOAT);
    return !!hp && hp.precision >= 23;
  }

  // The program of vert + frag with `defines`, built once (gl/program.js).
  program(vert, frag, defines) {
    const key = `${vert}|${frag}|${defines.join(",")}`;
    if (!this.programs.has(key)) this.programs.set(key, buildProgram(this.gl, this.files, vert, frag, defines));
    return this.programs.get(key);
  }

  hasMesh(key) { return this.meshes.has(key); }

  // Upload a mesh under a key (float64 arrays become float32, as the GPU takes them).
  setMesh(key, mesh) {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    // Each attribute at shade.vert's location for it; a_centroid for a flat mesh only (mesh/shapes.js flatMesh).
    const locations = attributeLocations(this.files["shade.vert"]);
    const buffers = {};
    for (const [name, key] of Object.entries(MESH_ATTRIBUTES)) {
      if (!mesh[key]) continue;
      buffers[name] = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffers[name]);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(mesh[key]), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(locations[name]);
      gl.vertexAttribPointer(locations[name], 3, gl.FLOAT, false, 0, 0);
    }
    buffers.faces = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffers.faces);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(mesh.faces), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    this.meshes.set(key, { vao, buffers, faces: mesh.faces, count: mesh.faces.length, closed: !!mesh.closed, bounds: boundingSphere(mesh.positions) });
  }

  // Use `prog` and set its uniforms from `values`; returns the names the program has but values lacks.
  setUniforms(prog, values) { return setUniforms(this.gl, prog, values); }

  // The size drawn into: the canvas's drawing buffer (smaller while something moves: view/frame.js).
  get targetWidth() { return this.canvas.width; }
  get targetHeight() { return this.canvas.height; }

  resize(width, height) {
    if (this.canvas.width !== width || this.canvas.height !== height) this.drawn += 1;   // (a new size clears it)
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
  }

  // Clear the whole canvas to a background colour (alpha 0: "no surface here").
  clear(background) {
    const gl = this.gl;
    this.drawn += 1;
    gl.disable(gl.SCISSOR_TEST);
    gl.viewport(0, 0, this.targetWidth, this.targetHeight);
    gl.clearColor(background[0], background[1], background[2], 0.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  }

  // The uniforms of `scene` drawn into a w x h rectangle (the camera's aspect is the rectangle's).
  uniformsFor(scene, w, h) {
    return uniforms({ ...scene, image: { ...scene.image, width: w, height: h } });
  }

  // Draw a scene's mesh into rect = [x, y, w, h] (pixels, y from the top), clearing it first.
  // With `scissor` = [x, y, w, h], only that part of the rectangle is cleared and drawn (split view).
  // Back faces are culled where gl/culling.js shows that no pixel can change.
  draw(scene, meshKey, rect, { defines = shaderDefines(scene, true), extra = {}, background = scene.image.background, scissor = rect } = {}) {
    this.drawn += 1;
    const gl = this.gl;
    const [x, y, w, h] = rect;
    const glY = this.targetHeight - y - h;
    const [cx, cy, cw, ch] = scissor;
    const prog = this.program("shade.vert", "shade.frag", defines);
    const values = { ...this.uniformsFor(scene, w, h), ...extra };
    const missing = this.setUniforms(prog, values);
    if (missing.length) throw new Error(`uniforms the shaders declare but the page does not set: ${missing.join(", ")}`);
    gl.viewport(x, glY, w, h);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(cx, this.targetHeight - cy - ch, cw, ch);
    const mesh = this.meshes.get(meshKey);
    const winding = this.features.cull ? frontFaceWinding(scene, mesh.closed, mesh.bounds) : null;
    if (winding) {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      gl.frontFace(winding === "CCW" ? gl.CCW : gl.CW);
    } else {
      gl.disable(gl.CULL_FACE);
    }
    gl.disable(gl.BLEND);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.clearColor(background[0], background[1], background[2], 0.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.bindVertexArray(mesh.vao);
    gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
    gl.disable(gl.SCISSOR_TEST);
    gl.disable(gl.CULL_FACE);
    return values;
  }

  // The mesh's triangle edges (each once) over what draw() drew into rect, in one colour, where
  // the surface does not hide them (the wireframe overlay). Built once per mesh, on first use.
  drawWire(scene, meshKey, rect, { scissor = rect, colour = WIRE_COLOUR } = {}) {
    this.drawn += 1;
    const gl = this.gl;
    const [x, y, w, h] = rect;
    const [cx, cy, cw, ch] = scissor;
    const mesh = this.meshes.get(meshKey);
    if (!mesh.wire) mesh.wire = this.edgeArray(mesh);
    const prog = this.program("lines.vert", "lines.frag", []);
    const u = this.uniformsFor(scene, w, h);
    this.setUniforms(prog, { u_model: u.u_model, u_viewProjection: u.u_viewProjection, u_lineColour: colour.slice(0, 3) });
    gl.viewport(x, this.targetHeight - y - h, w, h);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(cx, this.targetHeight - cy - ch, cw, ch);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    gl.depthMask(false);
    // Colour blended by the colour's alpha; the canvas's alpha only grows (a surface stays opaque).
    gl.enable(gl.BLEND);
    gl.blendColor(0, 0, 0, colour[3]);
    gl.blendFuncSeparate(gl.CONSTANT_ALPHA, gl.ONE_MINUS_CONSTANT_ALPHA, gl.CONSTANT_ALPHA, gl.ONE);
    gl.bindVertexArray(mesh.wire.vao);
    gl.drawElements(gl.LINES, mesh.wire.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
    gl.disable(gl.BLEND);
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.SCISSOR_TEST);
  }

  // The edges of a mesh's triangles, each pair of corners once, as a vertex array for gl.LINES.
  edgeArray(mesh) {
    const gl = this.gl;
    const seen = new Set(), pairs = [];
    const n = mesh.faces.length;
    for (let t = 0; t < n; t += 3) {
      for (const [a, b] of [[mesh.faces[t], mesh.faces[t + 1]], [mesh.faces[t + 1], mesh.faces[t + 2]], [mesh.faces[t + 2], mesh.faces[t]]]) {
        const key = Math.min(a, b) * 4294967296 + Math.max(a, b);
        if (!seen.has(key)) { seen.add(key); pairs.push(a, b); }
      }
    }
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const at = attributeLocations(this.files["lines.vert"]).a_position;   // the mesh's own positions
    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.buffers.a_position);
    gl.enableVertexAttribArray(at);
    gl.vertexAttribPointer(at, 3, gl.FLOAT, false, 0, 0);
    const edges = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, edges);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(pairs), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    mesh.buffers.edges = edges;
    return { vao, count: pairs.length };
  }

  // Ask the shader itself what it computed at pixel (px, py) of a w x h view (y from the top):
  // one pass per quantity into a 1x1 float target. Returns null where no surface is.
  // `defines`: the pitfall's (contract.pitfalls) where the probed panel draws it, so the numbers
  // are those of the shader that drew the pixel. The probe is not specialized: it reads every term,
  // a switched-off one too (the specialized shader computes the same numbers for the terms it keeps).
  probe(scene, meshKey, w, h, px, py, defines = []) {
    if (!this.floatTargets) throw new Error("the probe needs float framebuffers (EXT_color_buffer_float)");
    const gl = this.gl;
    const target = this.floatTarget(w, h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
    // Per pixel, except flat: there the values the triangle's one colour was computed from.
    const shading = scene.shading === "flat" ? ["SHADING_FLAT"] : [];
    const prog = this.program("shade.vert", "shade.frag", [...shading, ...defines, "PROBE"]);
    const base = this.uniformsFor(scene, w, h);
    const mesh = this.meshes.get(meshKey);
    const glY = h - 1 - py;
    const read = (output, light = 0) => {
      this.setUniforms(prog, { ...base, u_probeOutput: output, u_probeLight: light });
      gl.viewport(0, 0, w, h);
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(px, glY, 1, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      gl.clearColor(0, 0, 0, 0);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.bindVertexArray(mesh.vao);
      gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_INT, 0);
      const out = new Float32Array(4);
      gl.readPixels(px, glY, 1, 1, gl.RGBA, gl.FLOAT, out);
      return Array.from(out);
    };
    let result = null;
    const P = read(PROBE_OUTPUTS.P);
    if (P[3] === 1) {
      result = { pixel: [px, py], P: P.slice(0, 3), N: read(PROBE_OUTPUTS.N).slice(0, 3), V: read(PROBE_OUTPUTS.V).slice(0, 3),
        emission: read(PROBE_OUTPUTS.emission).slice(0, 3), globalAmbient: read(PROBE_OUTPUTS.global_ambient).slice(0, 3),
        colour: read(PROBE_OUTPUTS.colour).slice(0, 3), lights: [] };
      for (let i = 0; i < scene.lights.length; i++) {
        const L = read(PROBE_OUTPUTS.L, i), R = read(PROBE_OUTPUTS.R, i), H = read(PROBE_OUTPUTS.H, i);
        const f = read(PROBE_OUTPUTS.factors, i);
        result.lights.push({ L: L.slice(0, 3), NdotL: L[3], R: R.slice(0, 3), RdotV: R[3], H: H.slice(0, 3), NdotH: H[3],
          att: f[0], spot: f[1], diffuse: f[2], specular: f[3],
          I_ambient: read(PROBE_OUTPUTS.I_ambient, i).slice(0, 3), I_diffuse: read(PROBE_OUTPUTS.I_diffuse, i).slice(0, 3),
          I_specular: read(PROBE_OUTPUTS.I_specular, i).slice(0, 3) });
      }
    }
    gl.disable(gl.SCISSOR_TEST);
    gl.bindVertexArray(null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    target.free();
    return result;
  }

  // A w x h float framebuffer with a depth buffer, to read what a shader computed without 8-bit
  // rounding (the probe; the shader exercise's check): {fbo, free()}. Needs this.floatTargets.
  floatTarget(w, h) {
    const gl = this.gl;
    const fbo = gl.createFramebuffer(), colour = gl.createRenderbuffer(), depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, w, h);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return { fbo, free: () => { gl.deleteFramebuffer(fbo); gl.deleteRenderbuffer(colour); gl.deleteRenderbuffer(depth); } };
  }

  // RGBA bytes of the canvas as gl.readPixels gives them, the bottom row first (no copy turned over).
  readCanvas() {
    const gl = this.gl;
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const data = new Uint8Array(w * h * 4);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
    return { width: w, height: h, data };
  }

  // RGBA bytes of the canvas, row 0 at the top (gl.readPixels gives the bottom row first).
  readPixels() {
    const { width: w, height: h, data: raw } = this.readCanvas();
    const out = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) out.set(raw.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    return { width: w, height: h, data: out };
  }
}
