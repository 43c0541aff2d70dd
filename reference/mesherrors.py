"""The one error a bad mesh file gets: a code, the data its message needs, and that message in
Italian and English, word for word as web/js/mesherrors.js says it (codes listed there).
The limits are the contract's ("mesh_file")."""
from .contract import CONTRACT
from .scene import SceneError

# The formats and limits (web/data/params.json "mesh_file", where their reasons are written).
LIMITS = CONTRACT["mesh_file"]

_ALLOWED = {"it": "ammessi: OBJ, STL (ASCII o binario), PLY (ASCII o binario little-endian) o OFF",
            "en": "allowed: OBJ, STL (ASCII or binary), PLY (ASCII or binary little-endian) or OFF"}
MESSAGES = {
    "it": {
        "unknown_format": lambda d: f'il tipo di file "{d["ext"]}" non è un formato di mesh leggibile; {_ALLOWED["it"]}',
        "malformed": lambda d: f'il file {d["format"]} non segue il suo formato; {_ALLOWED["it"]}',
        "truncated": lambda d: f'il file {d["format"]} binario è troncato: finisce prima dei dati che la sua intestazione annuncia',
        "index_out_of_range": lambda d: (f'una faccia nomina una normale che non è nel file (ne ha {d["count"]})'
                                         if d["kind"] == "normal" else
                                         f'una faccia nomina un vertice che non è nel file (ne ha {d["count"]})'),
        "non_finite": lambda d: "una coordinata o una normale usata è NaN o infinita; ammessi: numeri finiti",
        "degenerate": lambda d: f'tutti i {d["triangles"]} triangoli hanno area nulla; ammessi: almeno un triangolo di area non nulla',
        "empty": lambda d: "il file non contiene triangoli; ammessa: una mesh di triangoli o poligoni",
        "too_large_bytes": lambda d: f'il file è di {d["bytes"]} byte; ammessi: al più {d["max_bytes"]} byte',
        "too_many_triangles": lambda d: f'la mesh ha {d["triangles"]} triangoli; ammessi: al più {d["max_triangles"]}',
    },
    "en": {
        "unknown_format": lambda d: f'the file type "{d["ext"]}" is not a mesh format that can be read; {_ALLOWED["en"]}',
        "malformed": lambda d: f'the {d["format"]} file does not follow its format; {_ALLOWED["en"]}',
        "truncated": lambda d: f'the binary {d["format"]} file is truncated: it ends before the data its header announces',
        "index_out_of_range": lambda d: (f'a face names a normal that is not in the file (it has {d["count"]})'
                                         if d["kind"] == "normal" else
                                         f'a face names a vertex that is not in the file (it has {d["count"]})'),
        "non_finite": lambda d: "a coordinate or normal in use is NaN or infinite; allowed: finite numbers",
        "degenerate": lambda d: f'all {d["triangles"]} triangles have zero area; allowed: at least one triangle of non-zero area',
        "empty": lambda d: "the file holds no triangles; allowed: a mesh of triangles or polygons",
        "too_large_bytes": lambda d: f'the file is {d["bytes"]} bytes; allowed: at most {d["max_bytes"]} bytes',
        "too_many_triangles": lambda d: f'the mesh has {d["triangles"]} triangles; allowed: at most {d["max_triangles"]}',
    },
}


def format_mesh_error(code, data, lang="en"):
    """The one-line message of a mesh file error, as web/js/mesherrors.js formatMeshError says it."""
    return MESSAGES.get(lang, MESSAGES["en"])[code](data)


class MeshFileError(SceneError):
    """A bad mesh file: .code and .data as the page has them; str() is the build.py line."""

    def __init__(self, code, data=None, path=None):
        self.code, self.data = code, dict(data or {})
        where = f"mesh.file: {path}: " if path else ""
        super().__init__(f"{where}cannot read the mesh file: {format_mesh_error(code, self.data)}")
