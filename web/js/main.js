// main.js: the page. Renders the scene file named by ?scene=... with the project's shaders.
import { loadContext, parseScene, SceneError } from "./scene.js";
import { buildMesh, parseTeapot } from "./geometry.js";
import { Renderer, WebGLUnavailable } from "./renderer.js";

const status = document.getElementById("status");
const canvas = document.getElementById("view");

function say(text, isError = false) {
  status.textContent = text;           // text only: nothing from a URL or a file becomes HTML
  status.classList.toggle("error", isError);
}

// What the tests (and a curious student in the console) can reach.
const api = (window.lightingExplorer = { ready: false, error: null, scene: null });

async function main() {
  const params = new URLSearchParams(window.location.search);
  const sceneUrl = params.get("scene");
  const ctx = await loadContext();
  let raw = {};
  let name = "default scene";
  if (sceneUrl) {
    name = sceneUrl;
    const response = await fetch(sceneUrl);
    if (!response.ok) throw new SceneError(`${sceneUrl}: cannot load the scene file (HTTP ${response.status})`);
    try { raw = JSON.parse(await response.text()); } catch (e) { throw new SceneError(`${sceneUrl}: not valid JSON (${e.message})`); }
  }
  const scene = parseScene(raw, ctx, name);
  let teapotData = null;
  if (scene.mesh.shape === "teapot") teapotData = parseTeapot(await (await fetch("data/utah-teapot.txt")).text());
  const mesh = buildMesh(scene.mesh, teapotData);
  const renderer = new Renderer(canvas);
  canvas.style.background = `rgb(${scene.image.background.map((c) => Math.round(255 * c)).join(",")})`;
  renderer.setMesh(mesh);
  await renderer.render(scene);
  Object.assign(api, {
    scene, mesh, renderer,
    uniforms: renderer.lastUniforms,
    readPixels: () => { const p = renderer.readPixels(); return { width: p.width, height: p.height, data: Array.from(p.data) }; },
    ready: true,
  });
  say(`${name}: ${mesh.faces.length / 3} triangles, ${scene.shading} shading, ${scene.specular_model}`);
}

main().catch((e) => {
  api.error = e.message;
  api.ready = true;
  say(e instanceof SceneError || e instanceof WebGLUnavailable ? e.message : `Error: ${e.message}`, true);
  if (!(e instanceof SceneError) && !(e instanceof WebGLUnavailable)) console.error(e);
});
