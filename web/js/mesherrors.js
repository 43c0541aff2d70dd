// mesherrors.js: the one error a bad mesh file gets, as a code plus the data its message needs,
// and that message in Italian and English. reference/meshfile.py formats the same codes with the
// same words (tests/test_meshfiles.py compares them), so the page and build.py say the same thing.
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

const ALLOWED = {
  it: "ammessi: OBJ, STL (ASCII o binario), PLY (ASCII o binario little-endian) o OFF",
  en: "allowed: OBJ, STL (ASCII or binary), PLY (ASCII or binary little-endian) or OFF",
};

const MESSAGES = {
  it: {
    unknown_format: (d) => `il tipo di file "${d.ext}" non è un formato di mesh leggibile; ${ALLOWED.it}`,
    malformed: (d) => `il file ${d.format} non segue il suo formato; ${ALLOWED.it}`,
    truncated: (d) => `il file ${d.format} binario è troncato: finisce prima dei dati che la sua intestazione annuncia`,
    index_out_of_range: (d) => (d.kind === "normal"
      ? `una faccia nomina una normale che non è nel file (ne ha ${d.count})`
      : `una faccia nomina un vertice che non è nel file (ne ha ${d.count})`),
    non_finite: () => "una coordinata o una normale usata è NaN o infinita; ammessi: numeri finiti",
    degenerate: (d) => `tutti i ${d.triangles} triangoli hanno area nulla; ammessi: almeno un triangolo di area non nulla`,
    empty: () => "il file non contiene triangoli; ammessa: una mesh di triangoli o poligoni",
    too_large_bytes: (d) => `il file è di ${d.bytes} byte; ammessi: al più ${d.max_bytes} byte`,
    too_many_triangles: (d) => `la mesh ha ${d.triangles} triangoli; ammessi: al più ${d.max_triangles}`,
  },
  en: {
    unknown_format: (d) => `the file type "${d.ext}" is not a mesh format that can be read; ${ALLOWED.en}`,
    malformed: (d) => `the ${d.format} file does not follow its format; ${ALLOWED.en}`,
    truncated: (d) => `the binary ${d.format} file is truncated: it ends before the data its header announces`,
    index_out_of_range: (d) => (d.kind === "normal"
      ? `a face names a normal that is not in the file (it has ${d.count})`
      : `a face names a vertex that is not in the file (it has ${d.count})`),
    non_finite: () => "a coordinate or normal in use is NaN or infinite; allowed: finite numbers",
    degenerate: (d) => `all ${d.triangles} triangles have zero area; allowed: at least one triangle of non-zero area`,
    empty: () => "the file holds no triangles; allowed: a mesh of triangles or polygons",
    too_large_bytes: (d) => `the file is ${d.bytes} bytes; allowed: at most ${d.max_bytes} bytes`,
    too_many_triangles: (d) => `the mesh has ${d.triangles} triangles; allowed: at most ${d.max_triangles}`,
  },
};

// The one-line message of a MeshFileError (or of its {code, data} as a worker posts it).
export function formatMeshError(err, lang = "en") {
  const table = MESSAGES[lang] || MESSAGES.en;
  const make = table[err.code];
  return make ? make(err.data || {}) : String(err.message || err.code);
}
