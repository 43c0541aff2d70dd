"""Mesh files (OBJ, STL, PLY, OFF): read by trimesh, then made into a mesh by the rules of
web/js/mesh/file.js, so that the reference and the page draw the same mesh (same positions, faces
and normals to float32 precision; tests/test_meshfiles.py holds them to it).

The rules (the JavaScript file's header says the same):
1. Polygons are fans (v0, vi, vi+1). A triangle whose (b - a) x (c - a) is exactly zero in float64
   is dropped; none left is an error.
2. Positions are matched by exact float64 equality of the parsed values (-0 equals 0).
3. Normals: the file's (OBJ vn when every corner names one, PLY nx ny nz), divided by their
   length; else, and for a zero-length one, at each position the sum of (b - a) x (c - a) over
   the triangles that use it, divided by its length (a zero sum: its first triangle's normal).
   STL facet normals are not used.
4. Canonical order: vertices sorted by (x, y, z, nx, ny, nz); each triangle rotated, winding kept,
   to start at its lowest index; triangles sorted by their three indices.
5. (p - c) / max |p - c| with c the bounding box centre: the farthest vertex on the unit sphere.

trimesh reads the files through its format loaders (trimesh.exchange.*.load_*), which return the
file's arrays and do no processing (no merging, no reordering beyond its own triangulation). What
trimesh does not check (OBJ face indices, a binary STL's length, a PLY's encoding, NaN) is checked
here, in NumPy, with the page's error codes and words (web/js/mesh/errors.js).
"""
import os

import numpy as np

from .mesherrors import LIMITS, MeshFileError
from .meshread import READERS


def load_mesh_file(path, limits=LIMITS):
    """The mesh of a mesh file by the rules above: positions (n, 3) float64 in the unit sphere,
    normals (n, 3) float64 unit, faces (m, 3) int64. Raises MeshFileError."""
    try:
        vertices, faces, normals = read_file(path, limits)
        return build_mesh(vertices, faces, normals, limits)
    except MeshFileError as e:
        raise MeshFileError(e.code, e.data, path) from None


def read_file(path, limits=LIMITS):
    """-> vertices (n, 3) float64, faces (m, 3) int64 in range, normals (n, 3) or None."""
    name = os.path.basename(str(path))
    ext = name.rsplit(".", 1)[1].lower() if "." in name else ""
    if ext not in limits["formats"]:
        raise MeshFileError("unknown_format", {"ext": f".{ext}" if ext else name})
    size = os.path.getsize(path)
    if size > limits["max_bytes"]:
        raise MeshFileError("too_large_bytes", {"bytes": size, "max_bytes": limits["max_bytes"]})
    with open(path, "rb") as f:
        data = f.read()
    return READERS[ext](data, limits)


def _cross(p, faces):
    """(k, 3) positions, (t, 3) faces -> (t, 3) (b - a) x (c - a), written as the JavaScript."""
    a, b, c = p[faces[:, 0]], p[faces[:, 1]], p[faces[:, 2]]
    e1, e2 = b - a, c - a
    return np.stack([e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1],
                     e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2],
                     e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]], 1)


def _canonical_rows(rows):
    """(r, w) float64 -> rank of each row among the distinct rows sorted lexicographically (r,),
    and those distinct rows (k, w)."""
    order = np.lexsort(rows.T[::-1])
    s = rows[order]
    new = np.ones(len(s), bool)
    new[1:] = (s[1:] != s[:-1]).any(1)
    rank = np.empty(len(rows), np.int64)
    rank[order] = np.cumsum(new) - 1
    return rank, s[new]


def _canonical_faces(faces):
    """(t, 3) distinct indices -> each rotated to start at its lowest index, sorted stably by
    (first, second, third); also the order (t,) and each sorted face's rotation (t,)."""
    a, b, c = faces.T
    r = np.where(a < b, np.where(a < c, 0, 2), np.where(b < c, 1, 2))
    rotated = np.take_along_axis(faces, (r[:, None] + np.arange(3)) % 3, 1)
    order = np.lexsort((rotated[:, 2], rotated[:, 1], rotated[:, 0]))
    return rotated[order], order, r[order]


def _unit(v):
    length = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])
    return v / length[:, None] + 0.0, length


def build_mesh(vertices, faces, normals=None, limits=LIMITS):
    """The rules, on a file's arrays: vertices (n, 3), faces (m, 3) int in range, per-vertex
    file normals (n, 3) or None -> the mesh dict of reference/geometry.py."""
    m = len(faces)
    if m == 0:
        raise MeshFileError("empty")
    if m > limits["max_triangles"]:
        raise MeshFileError("too_many_triangles", {"triangles": m, "max_triangles": limits["max_triangles"]})
    corners = np.asarray(vertices, np.float64)[faces.ravel()] + 0.0          # (3m, 3), -0 -> 0
    corner_normals = None if normals is None else np.asarray(normals, np.float64)[faces.ravel()]
    if not np.isfinite(corners).all() or (corner_normals is not None and not np.isfinite(corner_normals).all()):
        raise MeshFileError("non_finite")
    corner_pos, upos = _canonical_rows(corners)
    tri = corner_pos.reshape(-1, 3)
    keep = np.nonzero((_cross(upos, tri) != 0).any(1))[0]
    if len(keep) == 0:
        raise MeshFileError("degenerate", {"triangles": m})
    tri, order, rotation = _canonical_faces(tri[keep])
    face_n = _cross(upos, tri)
    acc = np.zeros_like(upos)
    np.add.at(acc, tri.ravel(), np.repeat(face_n, 3, 0))        # in canonical order, as the page
    used, first_corner = np.unique(tri.ravel(), return_index=True)
    summed = acc[used]
    zero = (summed == 0).all(1)
    summed[zero] = face_n[first_corner[zero] // 3]
    computed = np.zeros_like(upos)
    computed[used] = _unit(summed)[0]
    if corner_normals is None:
        index = np.full(len(upos), -1)
        index[used] = np.arange(len(used))
        positions, vertex_normals, out_faces = upos[used], computed[used], index[tri]
    else:
        t = len(tri)
        original = 3 * keep[order][:, None] + (rotation[:, None] + np.arange(3)) % 3    # (t, 3)
        n, length = _unit(corner_normals[original.ravel()])
        pos = tri.ravel()
        n[length == 0] = computed[pos[length == 0]]
        rank, rows = _canonical_rows(np.column_stack([pos.astype(np.float64), n]))
        positions, vertex_normals = upos[rows[:, 0].astype(np.int64)], rows[:, 1:]
        out_faces = _canonical_faces(rank.reshape(t, 3))[0]
    return {"positions": centre_and_scale(positions), "normals": vertex_normals,
            "faces": out_faces.astype(np.int64)}


def centre_and_scale(p):
    """(n, 3) -> (p - c) * s: c the bounding box centre, s = 1 / max |p - c|."""
    centre = (p.min(0) + p.max(0)) / 2.0
    d = p - centre
    scale = 1.0 / np.sqrt((d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]).max())
    return d * scale
