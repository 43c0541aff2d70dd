// panels/probe-readout.js: the probe's readout, one place for every room that shows the probed
// pixel's numbers (the probe's panel, the plots' markers): per light the specular dot product with
// n and the factor (R·V)^n or (N·H)^n it makes; for a positional light d, from P to the light, and
// att = min(1 / (c1 + c2 d + c3 d²), 1); for a spot the angle γ from its axis and spot = (cos γ)^e.
// The factors are the shader's own (Renderer.probe); d and γ come from its P and L.
import { dot, length, normalize, scale, sub } from "../math/vectors.js";

const deg = (rad) => (rad * 180) / Math.PI;

// values: Renderer.probe's; scene: the scene of the probed panel. Returns {n, model, lights: [{type,
// dotName, dot, factor, d, att, angle, cutoff, exponent, spot}]}: d null for a directional light,
// angle, cutoff and exponent null but for a spot.
export function probeReadout(values, scene) {
  const phong = scene.specular_model === "phong";
  return {
    n: scene.material.shininess,
    model: scene.specular_model,
    lights: values.lights.map((l, i) => {
      const light = scene.lights[i];
      const out = { type: light.type, dotName: phong ? "R·V" : "N·H", dot: phong ? l.RdotV : l.NdotH, factor: l.specular,
        d: null, att: l.att, angle: null, cutoff: null, exponent: null, spot: l.spot };
      if (light.type !== "directional") out.d = length(sub(light.position, values.P));   // d = |position − P|
      if (light.type === "spot") {                                                        // cos γ = −L · D
        const cos = dot(scale(l.L, -1), normalize(light.direction));
        Object.assign(out, { angle: deg(Math.acos(Math.max(-1, Math.min(1, cos)))), cutoff: light.cutoff, exponent: light.exponent });
      }
      return out;
    }),
  };
}
