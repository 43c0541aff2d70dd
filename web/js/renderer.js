// renderer.js: draws a scene with the shaders of web/shaders/ in WebGL2, one sample per pixel.
import { shaderSource } from "./shaders.js";
import { shaderDefines, uniforms } from "./transforms.js";

export class WebGLUnavailable extends Error {}

export class Renderer {
  constructor(canvas) {
    this.canvas = canvas;
    // antialias off: one sample per pixel, as the goldens; preserveDrawingBuffer: readable later.
    const gl = canvas.getContext("webgl2", { antialias: false, preserveDrawingBuffer: true, alpha: true, premultipliedAlpha: false });
    if (!gl) throw new WebGLUnavailable("This browser offers no WebGL2, which the Lighting Explorer needs.");
    this.gl = gl;
    this.programs = new Map();
    this.mesh = null;
  }

  async program(defines) {
    const key = defines.join(",");
    if (!this.programs.has(key)) {
      const gl = this.gl;
      const compile = (type, source, name) => {
        const s = gl.createShader(type);
        gl.shaderSource(s, source);
        gl.compileShader(s);
        if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(`${name} does not compile: ${gl.getShaderInfoLog(s)}`);
        return s;
      };
      const [vsText, fsText] = await Promise.all([shaderSource("shade.vert", defines), shaderSource("shade.frag", defines)]);
      const prog = gl.createProgram();
      gl.attachShader(prog, compile(gl.VERTEX_SHADER, vsText, "shade.vert"));
      gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, fsText, "shade.frag"));
      gl.bindAttribLocation(prog, 0, "a_position");
      gl.bindAttribLocation(prog, 1, "a_normal");
      gl.linkProgram(prog);
      if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(`shaders do not link: ${gl.getProgramInfoLog(prog)}`);
      this.programs.set(key, prog);
    }
    return this.programs.get(key);
  }

  // Upload a mesh (float64 arrays become float32, as the GPU takes them).
  setMesh(mesh) {
    const gl = this.gl;
    if (this.mesh) { gl.deleteVertexArray(this.mesh.vao); this.mesh.buffers.forEach((b) => gl.deleteBuffer(b)); }
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const buffers = [gl.createBuffer(), gl.createBuffer(), gl.createBuffer()];
    [mesh.positions, mesh.normals].forEach((data, loc) => {
      gl.bindBuffer(gl.ARRAY_BUFFER, buffers[loc]);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
    });
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffers[2]);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(mesh.faces), gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    this.mesh = { vao, buffers, count: mesh.faces.length };
  }

  // Set every active uniform from `values`; returns the names the program has but values lacks.
  setUniforms(prog, values) {
    const gl = this.gl;
    gl.useProgram(prog);
    const missing = [];
    const n = gl.getProgramParameter(prog, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < n; i++) {
      const info = gl.getActiveUniform(prog, i);
      const name = info.name.replace(/\[0\]$/, "");
      if (!(name in values)) { missing.push(name); continue; }
      const loc = gl.getUniformLocation(prog, info.name);
      const v = [values[name]].flat(2);
      switch (info.type) {
        case gl.FLOAT_MAT4: gl.uniformMatrix4fv(loc, false, v); break;
        case gl.FLOAT_MAT3: gl.uniformMatrix3fv(loc, false, v); break;
        case gl.FLOAT_VEC3: gl.uniform3fv(loc, v); break;
        case gl.FLOAT_VEC4: gl.uniform4fv(loc, v); break;
        case gl.FLOAT: gl.uniform1fv(loc, v); break;
        case gl.INT: gl.uniform1iv(loc, v); break;
        default: throw new Error(`uniform ${name}: type ${info.type} not handled`);
      }
    }
    return missing;
  }

  async render(scene) {
    const gl = this.gl;
    const { width, height, background } = scene.image;
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
    const prog = await this.program(shaderDefines(scene));
    const values = uniforms(scene);
    const missing = this.setUniforms(prog, values);
    if (missing.length) throw new Error(`uniforms the shaders declare but the page does not set: ${missing.join(", ")}`);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.BLEND);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.clearColor(background[0], background[1], background[2], 0.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.bindVertexArray(this.mesh.vao);
    gl.drawElements(gl.TRIANGLES, this.mesh.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
    this.lastUniforms = values;
  }

  // RGBA bytes, row 0 at the top (gl.readPixels gives the bottom row first).
  readPixels() {
    const gl = this.gl;
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const raw = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    const out = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) out.set(raw.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    return { width: w, height: h, data: out };
  }
}
