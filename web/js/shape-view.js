// shape-view.js: a shape picked in the object control opens with a camera and a light that show
// it (data/params.json, contract.shapes[shape].view): the plane from above, the cube and the torus
// from a corner with the light off-axis, so that their faces differ. A scene file keeps its own.
import { CONTRACT } from "./contract.js";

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
