// gl/culling.js: when may the renderer skip back faces without changing a pixel? Only for a closed
// mesh (mesh/shapes.js CLOSED_SHAPES: every edge shared by two triangles, wound counter-clockwise
// seen from outside) seen from outside: then along every ray from the eye the first surface met
// is a front face, nearer than any back face behind it, and the depth test would have hidden the
// back face anyway. "Outside" here is strict: the mesh's whole bounding sphere lies beyond the
// near plane (so the eye is outside it and the near plane cuts nothing open). Never for the
// plane, the teapot (open at the spout and under the lid) or a mesh file.
import { modelMatrix } from "../math/matrices.js";

// The sphere grown by a millionth: it is found on the float64 positions, the GPU draws them
// rounded to float32 (a relative change below 1e-7), so it holds what is drawn.
const PAD = 1 + 1e-6;

// How to cull `scene`'s mesh (closed: its shape is closed; bounds: math/bounds.js boundingSphere
// of its object-space positions): null where back faces must be drawn, else "CCW" or "CW", the
// winding of a front face on screen (a model matrix with a negative determinant, a mirror, turns
// the winding over).
export function frontFaceWinding(scene, closed, bounds) {
  if (!closed) return null;
  const { scale } = scene.transform;
  const det = scale[0] * scale[1] * scale[2];
  if (!(det !== 0 && Number.isFinite(det))) return null;
  // The centre through the model matrix; T R S stretches a radius at most by max |scale|.
  const m = modelMatrix(scene.transform), c = bounds.centre;
  const centre = [0, 1, 2].map((i) => m[i][0] * c[0] + m[i][1] * c[1] + m[i][2] * c[2] + m[i][3]);
  const radius = bounds.radius * PAD * Math.max(...scale.map(Math.abs));
  const { eye, target, near } = scene.camera;
  const f = [0, 1, 2].map((k) => target[k] - eye[k]);
  const length = Math.hypot(...f);
  const depth = [0, 1, 2].reduce((s, k) => s + (centre[k] - eye[k]) * f[k], 0) / length;
  if (!(depth - radius > near)) return null;       // the near plane might cut the mesh open
  return det > 0 ? "CCW" : "CW";
}
