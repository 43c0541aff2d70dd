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

// The same triangles wound counter-clockwise about their normals, as three.js's default
// FrontSide (back-face culling) expects: where most triangles' winding disagrees with their
// vertex normals (this project's teapot: the page draws both sides, so its winding never
// mattered), every triangle's winding is reversed; vertices and normals stay as they are.
export function frontFaces(mesh) {
  const p = mesh.positions, n = mesh.normals, f = mesh.faces;
  let agree = 0;
  for (let t = 0; t < f.length; t += 3) {
    const a = 3 * f[t], b = 3 * f[t + 1], c = 3 * f[t + 2];
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]], v = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const g = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let d = 0;
    for (const k of [a, b, c]) d += g[0] * n[k] + g[1] * n[k + 1] + g[2] * n[k + 2];
    agree += d >= 0 ? 1 : -1;
  }
  const out = Uint32Array.from(f);
  if (agree < 0) for (let t = 0; t < out.length; t += 3) [out[t + 1], out[t + 2]] = [out[t + 2], out[t + 1]];
  return { faces: out, reversed: agree < 0 };
}

let note = null;

function geometry(scene, mesh) {
  note = "three.js IcosahedronGeometry, non-indexed";
  if (scene.mesh.shape === "sphere") return new THREE.IcosahedronGeometry(1, icosahedronDetail(mesh.faces.length / 3));
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(mesh.positions), 3));
  g.setAttribute("normal", new THREE.BufferAttribute(new Float32Array(mesh.normals), 3));
  const wound = frontFaces(mesh);
  note = wound.reversed ? "this project's mesh, every triangle's winding reversed to face its normals" : "this project's mesh";
  g.setIndex(new THREE.BufferAttribute(wound.faces, 1));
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

// variants: ["double"]: both sides drawn (THREE.DoubleSide) with the mesh's normals as they are on
// either side, as this page draws the open teapot (three.js would flip them on a back face), so
// that both renderers draw the same picture; else three.js's default FrontSide, which culls.
export async function makeSide(canvas, scene, mesh, variants = []) {
  const double = variants.includes("double");
  // The page's canvas attributes (web/js/gl/renderer.js).
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, alpha: true, premultipliedAlpha: false });
  renderer.setPixelRatio(1);
  renderer.setSize(scene.image.width, scene.image.height, false);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;   // the page writes linear values too
  renderer.setClearColor(rgb(scene.image.background), 0);
  const world = new THREE.Scene();
  const m = scene.material;
  const material = new THREE.MeshPhongMaterial({ color: rgb(m.diffuse), specular: rgb(m.specular), shininess: m.shininess, emissive: rgb(m.emission) });
  if (double) {
    material.side = THREE.DoubleSide;
    const begin = THREE.ShaderChunk.normal_fragment_begin.replace("gl_FrontFacing ? 1.0 : - 1.0", "1.0");
    if (begin === THREE.ShaderChunk.normal_fragment_begin) throw new Error("three.js's normal_fragment_begin has no faceDirection to unflip");
    material.onBeforeCompile = (shader) => { shader.fragmentShader = shader.fragmentShader.replace("#include <normal_fragment_begin>", begin); };
  }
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
  const mesh_ = double ? `${note}; both sides drawn (DoubleSide), normals not flipped on back faces` : note;
  return { gl: renderer.getContext(), frame: () => renderer.render(world, camera), triangles, version: `three.js r${THREE.REVISION}`, mesh: mesh_ };
}
