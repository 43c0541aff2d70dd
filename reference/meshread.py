"""Each mesh format read by trimesh's loader, with the checks trimesh does not make done first
(so that a bad file gets the page's error code, web/js/mesh/parse.js, and never a traceback).

READERS[ext](data: bytes, limits) -> vertices (n, 3) float64, faces (m, 3) int64 in range,
per-vertex normals (n, 3) or None.
"""
import io
import re

import numpy as np

from .mesherrors import MeshFileError


def _load(loader, data, fmt, bad="malformed"):
    try:
        return loader(io.BytesIO(data))
    except MeshFileError:
        raise
    except Exception:  # trimesh raises many kinds for a bad file
        raise MeshFileError(bad, {"format": fmt}) from None


def _fan(polygons):
    """(m, k) polygons, or a list of them of any sizes -> (t, 3) fans (v0, vi, vi+1)."""
    if len(polygons) == 0:
        return np.zeros((0, 3), np.int64)
    if isinstance(polygons, np.ndarray) and polygons.dtype != object:
        p = polygons.reshape(len(polygons), -1).astype(np.int64)
        if p.shape[1] < 3:
            return np.zeros((0, 3), np.int64)
        return np.stack([np.stack([p[:, 0], p[:, i], p[:, i + 1]], 1) for i in range(1, p.shape[1] - 1)],
                        1).reshape(-1, 3)
    fans = [_fan(np.asarray(p, np.int64).reshape(1, -1)) for p in polygons]
    return np.concatenate(fans) if fans else np.zeros((0, 3), np.int64)


def _faces(kw, count):
    """The loader's polygons as fans, checked against the vertex count."""
    faces = _fan(kw.get("faces", np.zeros((0, 3), np.int64)))
    if len(faces) and (faces.min() < 0 or faces.max() >= count):
        raise MeshFileError("index_out_of_range", {"kind": "vertex", "count": count})
    return faces


_INTEGER = re.compile(r"^[+-]?\d+$")


def _check_obj(text):
    """Face indices as the page reads them: 1-based, negative counted back from the vertices
    (normals) read so far; 0 or beyond is an error."""
    nv = nvn = 0

    def check(tok, count, kind):
        if not _INTEGER.match(tok):
            raise MeshFileError("malformed", {"format": "OBJ"})
        i = int(tok)
        r = i - 1 if i > 0 else count + i
        if i == 0 or not 0 <= r < count:
            raise MeshFileError("index_out_of_range", {"kind": kind, "count": count})

    for line in text.splitlines():
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            nv += 1
        elif t[0] == "vn":
            nvn += 1
        elif t[0] == "f" and len(t) >= 4:
            for tok in t[1:]:
                parts = tok.split("/")
                check(parts[0], nv, "vertex")
                if len(parts) > 2 and parts[2]:
                    check(parts[2], nvn, "normal")


def read_obj(data, limits):
    from trimesh.exchange.obj import load_obj
    _check_obj(data.decode("utf-8", errors="replace"))
    geometries = [g for g in _load(load_obj, data, "OBJ").get("geometry", {}).values() if len(g.get("faces", ()))]
    if not geometries:
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64), None
    with_normals = all(g.get("vertex_normals") is not None for g in geometries)
    vertices, faces, normals, base = [], [], [], 0
    for g in geometries:
        v = np.asarray(g["vertices"], np.float64)
        faces.append(_faces(g, len(v)) + base)
        vertices.append(v)
        normals.append(np.asarray(g["vertex_normals"], np.float64) if with_normals else None)
        base += len(v)
    return np.concatenate(vertices), np.concatenate(faces), np.concatenate(normals) if with_normals else None


def read_stl(data, limits):
    from trimesh.exchange.stl import load_stl
    n = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
    binary = n >= 0 and len(data) == 84 + 50 * n
    if binary and n > limits["max_triangles"]:
        raise MeshFileError("too_many_triangles", {"triangles": n, "max_triangles": limits["max_triangles"]})
    ascii = not binary and data[:5].lower() == b"solid" and (b"facet" in data or b"endsolid" in data)
    if not binary and not ascii:   # (binary headers often begin with "solid" too)
        raise MeshFileError("truncated" if n < 0 or len(data) < 84 + 50 * n else "malformed", {"format": "STL"})
    if ascii and data.count(b"vertex") % 3:
        raise MeshFileError("malformed", {"format": "STL"})
    if (binary and n == 0) or (ascii and b"vertex" not in data):
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64), None
    kw = _load(load_stl, data, "STL")
    v = np.asarray(kw["vertices"], np.float64)
    return v, _faces(kw, len(v)), None


_PLY_TYPES = {"char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16", "int", "int32",
              "uint", "uint32", "float", "float32", "double", "float64"}


def _check_ply_header(data):
    """-> the encoding; the header's faults as the page names them."""
    bad = MeshFileError("malformed", {"format": "PLY"})
    m = re.search(rb"end_header[ \t]*\r?\n", data[:1 << 16])
    if not data.startswith(b"ply") or not m:
        raise bad
    encoding, vertex_props, element = None, None, None
    for line in data[:m.start()].decode("latin1").splitlines()[1:]:
        t = line.split()
        if not t:
            continue
        if t[0] == "format":
            encoding = t[1]
        elif t[0] == "element":
            element = t[1]
            if element == "vertex":
                vertex_props = []
        elif t[0] == "property":
            if element is None or not set(t[1:4 if t[1] == "list" else 2]) - {"list"} <= _PLY_TYPES:
                raise bad
            if element == "vertex":
                vertex_props.append(t[-1])
        elif t[0] not in ("comment", "obj_info"):
            raise bad
    if encoding not in ("ascii", "binary_little_endian"):
        if encoding:
            raise MeshFileError("unknown_format", {"ext": f"PLY {encoding}"})
        raise bad
    if vertex_props is None or not {"x", "y", "z"} <= set(vertex_props):
        raise bad
    return encoding


def read_ply(data, limits):
    from trimesh.exchange.ply import load_ply
    encoding = _check_ply_header(data)
    kw = _load(load_ply, data, "PLY", "truncated" if encoding != "ascii" else "malformed")
    v = np.asarray(kw["vertices"], np.float64).reshape(-1, 3)
    n = kw.get("vertex_normals")
    return v, _faces(kw, len(v)), None if n is None else np.asarray(n, np.float64)


def read_off(data, limits):
    from trimesh.exchange.off import load_off
    words = " ".join(l.split("#")[0] for l in data[:4096].decode("latin1").splitlines()).split()
    if not words or words[0] != "OFF" or len(words) < 3:
        raise MeshFileError("malformed", {"format": "OFF"})
    try:
        kw = load_off(io.BytesIO(data))
    except ValueError as e:
        if "outside the range" in str(e):  # trimesh's own check of the face indices
            raise MeshFileError("index_out_of_range", {"kind": "vertex", "count": int(words[1])}) from None
        raise MeshFileError("malformed", {"format": "OFF"}) from None
    except Exception:
        raise MeshFileError("malformed", {"format": "OFF"}) from None
    v = np.asarray(kw["vertices"], np.float64).reshape(-1, 3)
    return v, _faces(kw, len(v)), None


READERS = {"obj": read_obj, "stl": read_stl, "ply": read_ply, "off": read_off}
