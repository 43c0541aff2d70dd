// threeside.js: the peer, three.js MeshPhongMaterial (Blinn-Phong per fragment), on the same
// scene: same canvas attributes, camera, material numbers, lights, image size, no antialiasing.
// The sphere is three.js's own IcosahedronGeometry with the same triangle count; any other shape
// is this project's own mesh handed over as an indexed BufferGeometry.
import * as THREE from "/three/three.module.js";

const rgb = (c) => new THREE.Color().setRGB(c[0], c[1], c[2], THREE.LinearSRGBColorSpace);

// IcosahedronGeometry(r, d) has 20 (d + 1)^2 triangles; our icosphere 20 * 4^detail.
export function icosahedronDetail(triangles) {
  return Math.max(0, Math.round(Math.sqrt(triangles / 20)) - 1);
}

function geometry(scene, mesh) {
  if (scene.mesh.shape === "sphere") return new THREE.IcosahedronGeometry(1, icosahedronDetail(mesh.faces.length / 3));
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(mesh.positions), 3));
  g.setAttribute("normal", new THREE.BufferAttribute(new Float32Array(mesh.normals), 3));
  g.setIndex(new THREE.BufferAttribute(new Uint32Array(mesh.faces), 1));
  return g;
}

// three.js lights are physical: diffuse = colour * intensity * k_d / pi, so intensity pi gives
// the page's I_d * k_d * N.L; decay 0 and distance 0: no attenuation (the bench scenes have none).
function light(l) {
  let out;
  if (l.type === "directional") {
    out = new THREE.DirectionalLight(rgb(l.diffuse), Math.PI);
    out.position.set(-l.direction[0], -l.direction[1], -l.direction[2]);
  } else if (l.type === "point") {
    out = new THREE.PointLight(rgb(l.diffuse), Math.PI, 0, 0);
    out.position.set(...l.position);
  } else {
    const angle = l.cutoff === 180 ? Math.PI / 2 : (l.cutoff * Math.PI) / 180;
    out = new THREE.SpotLight(rgb(l.diffuse), Math.PI, 0, angle, 0, 0);
    out.position.set(...l.position);
  }
  if (out.target) {
    out.target.position.set(l.position[0] + l.direction[0], l.position[1] + l.direction[1], l.position[2] + l.direction[2]);
  }
  return out;
}

export async function makeSide(canvas, scene, mesh) {
  // The page's canvas attributes (web/js/renderer.js).
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: true, premultipliedAlpha: false });
  renderer.setPixelRatio(1);
  renderer.setSize(scene.image.width, scene.image.height, false);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;   // the page writes linear values too
  renderer.setClearColor(rgb(scene.image.background), 0);
  const world = new THREE.Scene();
  const m = scene.material;
  const material = new THREE.MeshPhongMaterial({ color: rgb(m.diffuse), specular: rgb(m.specular), shininess: m.shininess, emissive: rgb(m.emission) });
  const object = new THREE.Mesh(geometry(scene, mesh), material);
  const t = scene.transform;
  object.position.set(...t.translate);
  object.rotation.set(...t.rotate.map((d) => (d * Math.PI) / 180), "ZYX");   // x first, as the page
  object.scale.set(...t.scale);
  world.add(object);
  // No per-material ambient coefficient in three.js: the global ambient times k_a / k_d, so that
  // three.js's ambient * k_d / pi * pi comes out as I_ga * k_a.
  const ga = scene.global_ambient.map((g, i) => (m.diffuse[i] > 0 ? (g * m.ambient[i]) / m.diffuse[i] : 0));
  world.add(new THREE.AmbientLight(rgb(ga.map((x) => Math.min(x, 1))), Math.PI));
  for (const l of scene.lights) {
    const x = light(l);
    world.add(x);
    if (x.target) world.add(x.target);
  }
  const c = scene.camera;
  const camera = new THREE.PerspectiveCamera(c.fov_y, scene.image.width / scene.image.height, c.near, c.far);
  camera.position.set(...c.eye);
  camera.up.set(...c.up);
  camera.lookAt(...c.target);
  const triangles = object.geometry.index ? object.geometry.index.count / 3 : object.geometry.attributes.position.count / 3;
  return { gl: renderer.getContext(), frame: () => renderer.render(world, camera), triangles, version: `three.js r${THREE.REVISION}` };
}
