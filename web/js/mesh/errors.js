// mesh/errors.js: the one error a bad mesh file gets, as a code plus the data its message needs,
// as the worker raises it (this module imports nothing: mesh/worker.js loads it). Its message, in
// Italian or English, is ui/mesh-wording.js's.
//
// Codes and their data:
//   unknown_format      {ext}                   not OBJ, STL, PLY (ASCII, binary little-endian), OFF
//   malformed           {format}                the text does not follow the format
//   truncated           {format}                a binary file ends before what its header announces
//   index_out_of_range  {kind, count}           a face names a vertex (or an OBJ normal) not in the file
//   non_finite          {}                      a used coordinate or normal is NaN or infinite
//   degenerate          {triangles}             every triangle has zero area
//   empty               {}                      no triangles at all
//   too_large_bytes     {bytes, max_bytes}      the file is over the byte limit
//   too_many_triangles  {triangles, max_triangles}  the mesh is over the triangle limit

export class MeshFileError extends Error {
  constructor(code, data = {}) {
    super(`${code} ${JSON.stringify(data)}`);
    this.name = "MeshFileError";
    this.code = code;
    this.data = data;
  }
}
