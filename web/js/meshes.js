// meshes.js: the meshes in use, built once per shape and detail (geometry.js) and uploaded to
// the renderer where it does not hold them yet (a renderer made after a lost context holds none).
import { buildMesh } from "./geometry.js";

export function createMeshes(teapot) {
  const built = new Map();
  const keyOf = (scene) => `${scene.mesh.shape}:${scene.mesh.detail}`;
  return {
    keyOf,
    // The key the renderer knows `scene`'s mesh by.
    ensure(renderer, scene) {
      const key = keyOf(scene);
      if (!built.has(key)) built.set(key, buildMesh(scene.mesh, teapot));
      if (!renderer.hasMesh(key)) renderer.setMesh(key, built.get(key));
      return key;
    },
    get: (key) => built.get(key),
    all: () => built,
  };
}
