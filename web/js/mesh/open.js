// mesh/open.js: mesh files into the page. The open-mesh button and a file dropped on the view
// read a mesh (mesh/file.js, in a worker, with progress); a scene that names a mesh file brings
// it along (chosen with it in the import dialog, or fetched beside a ?scene= file). A bad file
// gets one message in the page's language and the scene stays as it was.
import { CONTRACT } from "../scene/contract.js";
import { loadMeshFile, extensionOf } from "./file.js";
import { formatMeshError } from "../ui/mesh-wording.js";
import { notify, setStatus } from "../ui/messages.js";
import { say } from "../ui/i18n.js";

// FNV-1a, 32 bits, of the file's bytes: 8 hex digits (the exported scene's mesh.hash).
export function contentHash(bytes) {
  let h = 0x811c9dc5;
  for (let i = 0; i < bytes.length; i++) h = Math.imul(h ^ bytes[i], 0x01000193);
  return (h >>> 0).toString(16).padStart(8, "0");
}

export const isMeshName = (name) => CONTRACT.mesh_file.formats.includes(extensionOf(name));

// Read `buffer` (ArrayBuffer) named `name` into `meshes` (`url`: where it was fetched from, if it
// was); -> {hash} or {problem} (a message lang -> text, ui/messages.js). lang() words the progress.
async function load(meshes, buffer, name, lang, url = null) {
  const hash = contentHash(new Uint8Array(buffer));
  try {
    const mesh = await loadMeshFile(buffer, name, CONTRACT.mesh_file, (phase, f) =>
      setStatus(say(lang(), "meshLoading", { name, phase, percent: Math.round(100 * f) })));
    meshes.addFile(name, mesh, hash, url);
    setStatus(say(lang(), "meshLoaded", { name, triangles: mesh.faces.length / 3 }));
    return { hash };
  } catch (e) {
    const said = e && e.name === "MeshFileError" ? (l) => formatMeshError(e, l) : () => String(e && e.message);
    return { problem: (l) => `${name}: ${said(l)}` };
  }
}

// Read `buffer` named `name` into `meshes`; -> its hash, or null after saying why.
export async function readMesh(store, meshes, buffer, name) {
  const r = await load(meshes, buffer, name, () => store.ui.lang);
  if (r.problem) notify(r.problem, "error");
  return r.problem ? null : r.hash;
}

// A mesh file named by a scene that came from a URL: fetched from `url` (a URL object) and read
// into `meshes` under `name` (the scene's mesh.file). -> {hash} or {problem}; the page says it.
export async function fetchMesh(meshes, url, name, lang = () => "it") {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    return { problem: { key: "meshFetch", args: { name, status: e.message } } };
  }
  if (!response.ok) return { problem: { key: "meshFetch", args: { name, status: `HTTP ${response.status}` } } };
  return load(meshes, await response.arrayBuffer(), name, lang, linkUrl(url));
}

// `url` as a link carries it: relative to the page where it is on the page's own host.
function linkUrl(url) {
  const here = new URL(".", location.href);
  return url.href.startsWith(here.href) ? url.href.slice(here.href.length) : url.href;
}

// The open-mesh button and a drop on the view: the file becomes the scene's mesh.
export function setupMeshOpen({ store, meshes, input, dropTarget }) {
  async function open(file) {
    const hash = await readMesh(store, meshes, await file.arrayBuffer(), file.name);
    if (hash === null) return;
    store.editScene(["mesh"], { shape: null, detail: null, file: file.name, hash });
    store.set({ step: null });                       // the lesson left: no step's card over another object
    notify({ key: "meshLocal" });
  }
  input.addEventListener("change", () => { if (input.files[0]) open(input.files[0]); input.value = ""; });
  dropTarget.addEventListener("dragover", (e) => e.preventDefault());
  dropTarget.addEventListener("drop", (e) => {
    e.preventDefault();
    const file = [...(e.dataTransfer ? e.dataTransfer.files : [])][0];
    if (file) open(file);
  });
  return { open };
}
