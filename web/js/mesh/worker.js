// mesh/worker.js: parses a mesh file off the main thread (a module worker:
// new Worker(new URL("./worker.js", import.meta.url), {type: "module"})).
// In:  {bytes: ArrayBuffer (transferred), name, limits: {max_bytes, max_triangles}}.
// Out: {type: "progress", phase: "parse" | "build", fraction} now and then, then either
//      {type: "mesh", mesh: {positions, normals, faces, info}} (its buffers transferred) or
//      {type: "error", error: {code, data}} (mesh/errors.js formats it in the user's language).
import { parseMeshFile } from "./file.js";

self.onmessage = (event) => {
  const { bytes, name, limits } = event.data;
  const last = {};
  const progress = (phase, fraction) => {
    const step = Math.floor(fraction * 20);        // at most about 20 messages a phase
    if (step === last[phase]) return;
    last[phase] = step;
    self.postMessage({ type: "progress", phase, fraction });
  };
  try {
    const mesh = parseMeshFile(new Uint8Array(bytes), name, limits, progress);
    self.postMessage({ type: "mesh", mesh }, [mesh.positions.buffer, mesh.normals.buffer, mesh.faces.buffer]);
  } catch (e) {
    if (!(e && e.name === "MeshFileError")) console.error(e);   // a bug, not the file: keep its trace
    const error = e && e.name === "MeshFileError" ? { code: e.code, data: e.data }
      : { code: "malformed", data: { format: name.split(".").pop().toUpperCase() } };
    self.postMessage({ type: "error", error });
  }
};
