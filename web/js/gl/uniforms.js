// gl/uniforms.js: what the shaders receive for a scene: every uniform, and the #defines they are
// compiled with. reference/transforms.py computes the same ones; tests compare the two.

import { CONTRACT, glslName, indexOf } from "../scene/contract.js";
import { normalize } from "../math/vectors.js";
import { modelMatrix, multiply, normalMatrix, projectionMatrix, radians, viewMatrix } from "../math/matrices.js";

const LIGHT_TYPES = indexOf(CONTRACT.light_types);
const SPECULAR_MODELS = indexOf(CONTRACT.specular_models);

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
// Specialized: only the terms in use, the specular model fixed, and ADD_EACH_LIGHT, which expands
// to `colour += lightColour(i, LIGHT_<TYPE>, P, N, V);` once per light, its index and type as
// constants (the loop unrolled, no branch on the type, no uniform array indexed by a variable;
// the page shows the assembled source behind its "shader" button). With more lights than
// unrollUpTo (the peer benchmark's "loop" lever), the shader's own loop over the lights instead.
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
