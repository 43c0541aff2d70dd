// scene/shape-view.js: a shape picked in the object control opens with a camera and a light that show
// it (data/params.json, contract.shapes[shape].view): the plane from above, the cube and the torus
// from a corner with the light off-axis, so that their faces differ. A scene file keeps its own.
import { CONTRACT } from "./contract.js";

// A light whose type now uses a direction (directional, spot) aimed at the object's centre from
// where it was, so that it still arrives as it did (a direction along the plane left it black).
export function aimLight(light, scene) {
  const d = [0, 1, 2].map((k) => scene.transform.translate[k] - light.position[k]);
  const length = Math.hypot(...d);
  if (!(length > CONTRACT.geometry_limits.min_length)) return;
  light.direction = d.map((c) => Math.round((c / length) * 1e4) / 1e4 || 0);
}

// The scene's camera and first light placed for its shape (changed in place).
export function showShape(scene) {
  const view = (CONTRACT.shapes[scene.mesh.shape] || {}).view;
  if (!view) return;
  scene.camera.eye = view.eye.slice();
  scene.camera.target = view.target.slice();
  const light = scene.lights[0];
  if (!light) return;
  light.direction = view.light_direction.slice();
  if (light.type !== "directional") light.position = view.light_position.slice();
}
