// gl/program.js: GLSL programs for the renderer. Each is assembled from web/shaders/ (gl/shaders.js
// `assemble`: the includes, the contract's #defines, the scene's), compiled and linked once; its
// active uniforms are looked up once, at link time, and set by name at each draw.
import { assemble } from "./shaders.js";

// The source with line numbers, as the GLSL compiler's messages count them.
export function numbered(source) {
  const lines = source.split("\n");
  const width = String(lines.length).length;
  return lines.map((line, i) => `${String(i + 1).padStart(width)}: ${line}`).join("\n");
}

function compile(gl, type, name, source) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return shader;
  const log = gl.getShaderInfoLog(shader) || "";
  console.error(`${name} does not compile:\n${log}\n${numbered(source)}`);
  const first = log.split("\n").find((line) => line.trim()) || "no message from the compiler";
  throw new Error(`${name} does not compile: ${first.trim()} (the numbered source is in the console)`);
}

// A linked program of `vert` + `frag` with `defines`: {program, uniforms: [{name, type, location}]}.
export function buildProgram(gl, files, vert, frag, defines) {
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vert, assemble(files, vert, defines)));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, frag, assemble(files, frag, defines)));
  // The attributes' locations are the vertex shader's own layout(location = N).
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`${vert} + ${frag} do not link: ${gl.getProgramInfoLog(program)}`);
  const uniforms = [];
  const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; i++) {
    const info = gl.getActiveUniform(program, i);
    uniforms.push({ name: info.name.replace(/\[0\]$/, ""), type: info.type, location: gl.getUniformLocation(program, info.name) });
  }
  return { program, uniforms };
}

// Use `prog` and set each of its uniforms from `values` (by name); returns the names the
// program has but `values` lacks.
export function setUniforms(gl, prog, values) {
  gl.useProgram(prog.program);
  const missing = [];
  for (const { name, type, location } of prog.uniforms) {
    if (!(name in values)) { missing.push(name); continue; }
    const v = [values[name]].flat(2);
    switch (type) {
      case gl.FLOAT_MAT4: gl.uniformMatrix4fv(location, false, v); break;
      case gl.FLOAT_MAT3: gl.uniformMatrix3fv(location, false, v); break;
      case gl.FLOAT_VEC3: gl.uniform3fv(location, v); break;
      case gl.FLOAT_VEC4: gl.uniform4fv(location, v); break;
      case gl.FLOAT: gl.uniform1fv(location, v); break;
      case gl.INT: gl.uniform1iv(location, v); break;
      default: throw new Error(`uniform ${name}: type ${type} not handled`);
    }
  }
  return missing;
}
