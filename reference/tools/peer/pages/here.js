// here.js: this page's side of the peer benchmark, drawn by the page's own modules
// (web/js/gl/renderer.js, shaders.js, uniforms.js): the code a user runs, no copy.
import { Renderer } from "/js/gl/renderer.js";
import { loadShaderFiles } from "/js/gl/shaders.js";
import { shaderDefines } from "/js/gl/uniforms.js";
import { applyVariants, rendererFeatures } from "./variants.js";

// The one place that knows the renderer's API: update it here when renderer.js changes.
// Returns frame(), which draws the scene's mesh over the whole canvas as the page's redraw does.
// features: the renderer's switches (renderer.js `features`) to change for a lever.
function adapter(canvas, files, scene, mesh, features = {}) {
  const renderer = new Renderer(canvas, files);
  Object.assign(renderer.features, features);
  renderer.setMesh("peer", mesh);
  const rect = [0, 0, canvas.width, canvas.height];
  const defines = shaderDefines(scene, true, features.unrollUpTo);
  return { gl: renderer.gl, renderer, frame: () => renderer.draw(scene, "peer", rect, { defines }) };
}

export async function makeSide(canvas, scene, mesh, variants) {
  const files = await loadShaderFiles("/shaders/");
  // Diagnosis only (python -m reference.tools.peer --variant ...): patch the renderer's GL calls
  // on this copy before it is built; with no variants nothing is touched.
  const restore = applyVariants(canvas, variants, scene);
  const side = adapter(canvas, files, scene, mesh, rendererFeatures(variants));
  restore();
  return { gl: side.gl, frame: side.frame, triangles: mesh.faces.length / 3, version: "this page", mesh: "this project's mesh, indexed" };
}
