// mesh/meshes.js: the meshes in use, built once per shape and detail (mesh/shapes.js) and uploaded to
// the renderer where it does not hold them yet (a renderer made after a lost context holds none).
// Flat shading draws its own form of the mesh (flatMesh: no vertex shared, centroids), kept beside.
import { buildMesh, flatMesh, triangleCount } from "./shapes.js";

const LARGE = 50000;   // triangles: a mesh this large takes long enough to build that the page says so first

export function createMeshes(teapot) {
  const built = new Map();
  const files = new Map();    // mesh.file name -> {mesh, hash, url} (mesh/open.js puts them here; url: where
                              // it was fetched from, null for a local file)
  const keyOf = (scene) => (scene.mesh.file ? `file:${scene.mesh.file}:${(files.get(scene.mesh.file) || {}).hash}`
    : `${scene.mesh.shape}:${scene.mesh.detail}`) + (scene.shading === "flat" ? ":flat" : "");
  return {
    keyOf,
    // The key the renderer knows `scene`'s mesh by.
    ensure(renderer, scene) {
      const key = keyOf(scene);
      if (!built.has(key)) {
        const smooth = keyOf({ ...scene, shading: "fragment" });
        if (!built.has(smooth)) {
          if (scene.mesh.file && !files.has(scene.mesh.file)) throw new Error(`the mesh file ${scene.mesh.file} is not loaded`);
          built.set(smooth, scene.mesh.file ? files.get(scene.mesh.file).mesh : buildMesh(scene.mesh, teapot));
        }
        if (key !== smooth) built.set(key, flatMesh(built.get(smooth)));
      }
      if (!renderer.hasMesh(key)) renderer.setMesh(key, built.get(key));
      return key;
    },
    // Whether ensure() would first build a large mesh for `scene` (view/frame.js says so before it blocks).
    large(scene) {
      if (scene.mesh.file || built.has(keyOf({ ...scene, shading: "fragment" }))) return false;
      return triangleCount(scene.mesh, teapot) >= LARGE;
    },
    get: (key) => built.get(key),
    addFile(name, mesh, hash, url = null) { files.set(name, { mesh, hash, url }); },
    file: (name) => files.get(name),
    all: () => built,
  };
}
