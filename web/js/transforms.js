// transforms.js: model, view and projection matrices (float64, row-major 4x4 arrays of rows,
// OpenGL conventions) and the uniforms the page sets from a scene. reference/transforms.py
// computes the same ones; tests compare the two.

import { CONTRACT, glslName, indexOf } from "./contract.js";
import { cross, dot, normalize, sub } from "./vecmath.js";

const LIGHT_TYPES = indexOf(CONTRACT.light_types);
const SPECULAR_MODELS = indexOf(CONTRACT.specular_models);

const identity = () => [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
const radians = (d) => d * Math.PI / 180.0;

export function multiply(a, b) {
  const out = [];
  for (let i = 0; i < a.length; i++) {
    out.push([]);
    for (let j = 0; j < b[0].length; j++) {
      let s = 0;
      for (let k = 0; k < b.length; k++) s += a[i][k] * b[k][j];
      out[i].push(s);
    }
  }
  return out;
}

function rotation(axis, degrees) {
  const c = Math.cos(radians(degrees)), s = Math.sin(radians(degrees));
  const [i, j] = [[1, 2], [2, 0], [0, 1]][axis];
  const r = identity();
  r[i][i] = c; r[i][j] = -s; r[j][i] = s; r[j][j] = c;
  return r;
}

// object -> world: translate * Rz * Ry * Rx * scale (rotation about x first).
export function modelMatrix(transform) {
  const t = identity();
  for (let c = 0; c < 3; c++) t[c][3] = transform.translate[c];
  const s = identity();
  for (let c = 0; c < 3; c++) s[c][c] = transform.scale[c];
  const [rx, ry, rz] = [0, 1, 2].map((a) => rotation(a, transform.rotate[a]));
  return multiply(multiply(multiply(multiply(t, rz), ry), rx), s);
}

// The inverse transpose of the model matrix's 3x3: normals object -> world.
export function normalMatrix(model) {
  const m = [0, 1, 2].map((i) => [0, 1, 2].map((j) => model[i][j]));
  const cof = (r, c) => {
    const rows = [0, 1, 2].filter((x) => x !== r), cols = [0, 1, 2].filter((x) => x !== c);
    const d = m[rows[0]][cols[0]] * m[rows[1]][cols[1]] - m[rows[0]][cols[1]] * m[rows[1]][cols[0]];
    return (r + c) % 2 ? -d : d;
  };
  const det = m[0][0] * cof(0, 0) + m[0][1] * cof(0, 1) + m[0][2] * cof(0, 2);
  // inverse = adjugate / det = cofactor^T / det, so its transpose is cofactor / det
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => cof(i, j) / det));
}

// world -> eye space (the camera looks down -z).
export function viewMatrix(camera) {
  const f = normalize(sub(camera.target, camera.eye));
  const s = normalize(cross(f, camera.up));
  const u = cross(s, f);
  const rows = [s, u, f.map((x) => -x)];
  const v = identity();
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) v[i][j] = rows[i][j];
    v[i][3] = -dot(rows[i], camera.eye);
  }
  return v;
}

// eye -> clip space: the OpenGL perspective frustum.
export function projectionMatrix(camera, width, height) {
  const f = 1.0 / Math.tan(radians(camera.fov_y) / 2.0);
  const n = camera.near, far = camera.far;
  const p = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
  p[0][0] = f * height / width;
  p[1][1] = f;
  p[2][2] = (far + n) / (n - far);
  p[2][3] = 2.0 * far * n / (n - far);
  p[3][2] = -1.0;
  return p;
}

const columnMajor = (m) => m[0].map((_, j) => m.map((row) => row[j])).flat();

// cos(cutoff) as the shader receives it; exactly -1 for 180 (no cone).
export function cosCutoff(light) {
  if (light.type !== "spot" || light.cutoff === 180) return -1.0;
  return Math.cos(radians(light.cutoff));
}

// Every uniform the page sets, by name (the contract of reference/transforms.py: uniforms).
export function uniforms(scene) {
  const { width, height } = scene.image;
  const model = modelMatrix(scene.transform);
  const viewProjection = multiply(projectionMatrix(scene.camera, width, height), viewMatrix(scene.camera));
  const lights = scene.lights, mat = scene.material, terms = scene.terms;
  const perLight = (fn, pad) => lights.map(fn).concat(Array(CONTRACT.max_lights - lights.length).fill(pad));
  // A term's switch times a light's intensity times the material's coefficient, per channel: the
  // same for every pixel, so multiplied here once rather than in the shader for each.
  const on = (term) => (terms[term] ? 1.0 : 0.0);
  const product = (term, I, k) => I.map((x, c) => on(term) * x * k[c]);
  return {
    u_model: columnMajor(model),
    u_normalMatrix: columnMajor(normalMatrix(model)),
    u_viewProjection: columnMajor(viewProjection),
    u_eyeWorldPosition: scene.camera.eye.slice(),
    u_shininess: mat.shininess,
    u_emission: mat.emission.map((x) => on("emission") * x),
    u_globalAmbientProduct: product("ambient", scene.global_ambient, mat.ambient),
    u_specularModel: SPECULAR_MODELS[scene.specular_model],
    u_lightCount: lights.length,
    u_lightType: perLight((l) => LIGHT_TYPES[l.type], 0),
    u_lightWorldPosition: perLight((l) => l.position.slice(), [0, 0, 0]),
    u_lightWorldDirection: perLight((l) => normalize(l.direction), [0, 0, -1]),
    u_ambientProduct: perLight((l) => product("ambient", l.ambient, mat.ambient), [0, 0, 0]),
    u_diffuseProduct: perLight((l) => product("diffuse", l.diffuse, mat.diffuse), [0, 0, 0]),
    u_specularProduct: perLight((l) => product("specular", l.specular, mat.specular), [0, 0, 0]),
    u_attenuation: perLight((l) => l.attenuation.slice(), [1, 0, 0]),
    u_spotCosCutoff: perLight(cosCutoff, -1.0),
    u_spotExponent: perLight((l) => l.exponent, 0),
  };
}

// The #defines the shaders are compiled with for this scene (reference/transforms.py agrees).
// Specialized: only the terms in use, the specular model fixed, and ADD_EACH_LIGHT, one call of
// shadeLight per light with its index and type as constants (the loop unrolled, no branch on the
// type, no uniform array indexed by a variable). With more lights than unrollUpTo (the peer
// benchmark's "loop" lever), the shader's own loop over the lights instead.
export function shaderDefines(scene, specialized = false, unrollUpTo = Infinity) {
  const defines = scene.shading === "fragment" ? [] : [glslName("SHADING", scene.shading)];   // SHADING_VERTEX, SHADING_FLAT
  if (!specialized) return defines;
  defines.push("SPECIALIZED");
  for (const t of CONTRACT.terms) if (scene.terms[t]) defines.push(glslName("TERM", t));
  defines.push(`SPECULAR_MODEL ${glslName("SPECULAR", scene.specular_model)}`);
  const calls = scene.lights.map((l, i) => ` colour += lightColour(${i}, ${glslName("LIGHT", l.type)}, P, N, V);`).join("");
  if (scene.lights.length <= unrollUpTo) defines.push(`ADD_EACH_LIGHT(colour, P, N, V)${calls}`);
  return defines;
}

// The inverse of a 4x4 matrix (rows), by Gauss-Jordan elimination with partial pivoting.
export function invert4(m) {
  const a = m.map((row, i) => [...row, ...[0, 1, 2, 3].map((j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < 4; c++) {
    let p = c;
    for (let r = c + 1; r < 4; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]];
    const d = a[c][c];
    for (let j = 0; j < 8; j++) a[c][j] /= d;
    for (let r = 0; r < 4; r++) {
      if (r === c) continue;
      const f = a[r][c];
      for (let j = 0; j < 8; j++) a[r][j] -= f * a[c][j];
    }
  }
  return a.map((row) => row.slice(4));
}

// A world point through a 4x4 matrix with the perspective divide: [x, y, z] (NDC for a
// view-projection), w.
export function projectPoint(m, p) {
  const v = [0, 1, 2, 3].map((i) => m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3]);
  return { ndc: [v[0] / v[3], v[1] / v[3], v[2] / v[3]], w: v[3] };
}

export function viewProjection(camera, width, height) {
  return multiply(projectionMatrix(camera, width, height), viewMatrix(camera));
}
