"""The built-in meshes, in object space, y up.

web/js/mesh/shapes.js builds the same meshes with the same arithmetic in the same order, so that the
page, the EGL harness and the reference draw identical triangles (tests/test_geometry.py holds
them to it). A mesh is a dict: positions (n, 3) float64, normals (n, 3) float64 (unit),
faces (m, 3) int64 (indices into positions).
"""
import math

import numpy as np

from . import meshfile
from .contract import CONTRACT
from .paths import TEAPOT_FILE
from .scene import SceneError


def _normalize_rows(v):
    """(n, 3) -> (n, 3) unit rows, written as x*x + y*y + z*z to match the JavaScript exactly."""
    length = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])
    return v / length[:, None]


def icosphere(detail):
    """Unit icosphere: the icosahedron, each triangle split in four `detail` times, every new
    vertex pushed out to the sphere. Normals equal positions."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0],
                  [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
                  [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=np.float64)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                  [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                  [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                  [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    v = _normalize_rows(v)
    for _ in range(detail):
        # Every edge once, as (low, high), sorted: its midpoint becomes vertex len(v) + rank.
        e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        e.sort(axis=1)
        edges, inverse = np.unique(e, axis=0, return_inverse=True)
        inverse = inverse.reshape(3, -1) + len(v)
        ab, bc, ca = inverse
        mid = _normalize_rows(v[edges[:, 0]] + v[edges[:, 1]])
        a, b, c = f.T
        f = np.stack([np.stack([a, ab, ca], 1), np.stack([b, bc, ab], 1),
                      np.stack([c, ca, bc], 1), np.stack([ab, bc, ca], 1)], 1).reshape(-1, 3)
        v = np.concatenate([v, mid])
    return {"positions": v, "normals": v.copy(), "faces": f}


def _grid_faces(cells):
    """Triangles of a (cells + 1)^2 vertex grid indexed i * (cells + 1) + j: per cell
    (v00, v10, v11) and (v00, v11, v01), all first triangles, then all second ones."""
    idx = np.arange((cells + 1) ** 2).reshape(cells + 1, cells + 1)
    v00, v10 = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel()
    v01, v11 = idx[:-1, 1:].ravel(), idx[1:, 1:].ravel()
    return np.concatenate([np.stack([v00, v10, v11], 1), np.stack([v00, v11, v01], 1)])


def _grid(normal, u, v, cells, offset):
    """A square [-1, 1]^2 of cells x cells quads spanned by u and v (u x v = normal), moved by
    offset * normal. Triangles (v00, v10, v11) and (v00, v11, v01) wind counter-clockwise
    seen from the normal's side."""
    n, u, v = (np.array(a, dtype=np.float64) for a in (normal, u, v))
    s = -1.0 + 2.0 * np.arange(cells + 1) / cells            # (cells + 1,)
    si, sj = np.meshgrid(s, s, indexing="ij")                 # i along u, j along v
    pos = offset * n + si.reshape(-1, 1) * u + sj.reshape(-1, 1) * v
    return {"positions": pos, "normals": np.tile(n, (len(pos), 1)), "faces": _grid_faces(cells)}


def _merge(parts):
    out = {"positions": [], "normals": [], "faces": []}
    base = 0
    for p in parts:
        out["positions"].append(p["positions"])
        out["normals"].append(p["normals"])
        out["faces"].append(p["faces"] + base)
        base += len(p["positions"])
    return {k: np.concatenate(v) for k, v in out.items()}


def plane(detail):
    """The square [-1, 1]^2 at y = 0, normal +y, 2^detail cells a side."""
    return _grid((0, 1, 0), (0, 0, 1), (1, 0, 0), 2 ** detail, 0.0)


CUBE_FACES = [  # (normal, u, v) with u x v = normal
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
]


def cube(detail):
    """The cube [-1, 1]^3 with flat faces (each face its own vertices), 2^detail cells a side."""
    return _merge([_grid(n, u, v, 2 ** detail, 1.0) for n, u, v in CUBE_FACES])


TORUS_MAJOR, TORUS_MINOR = 1.0, 0.4


def torus(detail):
    """Torus around the y axis, major radius 1, minor radius 0.4;
    6 * 2^detail segments around y, 3 * 2^detail around the tube."""
    big, small = 6 * 2 ** detail, 3 * 2 ** detail
    u = 2.0 * math.pi * np.arange(big) / big                  # angle around y
    w = 2.0 * math.pi * np.arange(small) / small              # angle around the tube
    cu, su = np.cos(u)[:, None], np.sin(u)[:, None]           # (big, 1)
    cw, sw = np.cos(w)[None, :], np.sin(w)[None, :]           # (1, small)
    ring = TORUS_MAJOR + TORUS_MINOR * cw
    pos = np.stack([ring * cu, np.broadcast_to(TORUS_MINOR * sw, (big, small)),
                    -ring * su], -1)
    nrm = np.stack([cw * cu, np.broadcast_to(sw, (big, small)), -cw * su], -1)
    i, j = np.meshgrid(np.arange(big), np.arange(small), indexing="ij")
    a = i * small + j
    b = ((i + 1) % big) * small + j
    c = ((i + 1) % big) * small + (j + 1) % small
    d = i * small + (j + 1) % small
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                            np.stack([a, c, d], -1).reshape(-1, 3)])
    return {"positions": pos.reshape(-1, 3), "normals": nrm.reshape(-1, 3), "faces": faces}


def read_teapot(path=TEAPOT_FILE):
    """Newell's teapot: (patches (32, 16) int 0-based, points (306, 3) float64, z up)."""
    lines = [l.strip() for l in open(path, encoding="utf-8") if l.strip() and not l.startswith("#")]
    n_patches = int(lines[0])
    patches = np.array([[int(i) - 1 for i in l.split(",")] for l in lines[1:1 + n_patches]])
    n_points = int(lines[1 + n_patches])
    points = np.array([[float(x) for x in l.split(",")]
                       for l in lines[2 + n_patches:2 + n_patches + n_points]])
    return patches, points


def _bernstein(t):
    """Cubic Bernstein basis and its derivative at t: two (len(t), 4) arrays."""
    s = 1.0 - t
    b = np.stack([s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t], 1)
    db = np.stack([-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t], 1)
    return b, db


# Where dP/du x dP/dv vanishes (the lid knob's and the bottom's collapsed patch rows), the normal
# is taken this far (in u and v) towards the patch centre, where the derivatives are alive.
TEAPOT_NUDGE = 1e-3


def patch_eval(cp, u, v):
    """cp (4, 4, 3); u, v (k,) -> P, dP/du, dP/dv, each (k, 3). Row index i goes with u."""
    bu, dbu = _bernstein(u)
    bv, dbv = _bernstein(v)
    p = np.einsum("ki,kj,ijc->kc", bu, bv, cp)
    du = np.einsum("ki,kj,ijc->kc", dbu, bv, cp)
    dv = np.einsum("ki,kj,ijc->kc", bu, dbv, cp)
    return p, du, dv


def teapot_control_points():
    """(32, 4, 4, 3): the patches' control points turned to y up, (x, y, z) -> (x, z, -y), and
    fitted into the unit sphere around the bounding-box centre of all control points."""
    patches, points = read_teapot()
    points = points[:, [0, 2, 1]] * np.array([1.0, 1.0, -1.0])  # z up -> y up: (x, z, -y)
    centre = (points.min(0) + points.max(0)) / 2.0
    scale = 1.0 / np.sqrt(((points - centre) ** 2).sum(1)).max()
    return np.stack([(points[patch].reshape(4, 4, 3) - centre) * scale for patch in patches])


def patch_normals(cp, u, v):
    """Outward unit normals of a patch at (u, v), (k,) each: -(dP/du x dP/dv), taken a little
    towards the patch centre where the derivatives vanish."""
    _, du, dv = patch_eval(cp, u, v)
    n = np.cross(du, dv)
    dead = np.sqrt((n * n).sum(1)) < 1e-12
    if dead.any():
        un = u[dead] + (0.5 - u[dead]) * TEAPOT_NUDGE * 2
        vn = v[dead] + (0.5 - v[dead]) * TEAPOT_NUDGE * 2
        _, du2, dv2 = patch_eval(cp, un, vn)
        n[dead] = np.cross(du2, dv2)
    # The data's patches are wound so that du x dv points into the teapot: turn it outwards.
    return -_normalize_rows(n)


def teapot(detail):
    """The Utah teapot: 32 bicubic patches, each a (detail + 1)^2 grid, normals from the patch
    derivatives; y up, in the unit sphere. Also `patch_uv` (n, 3): each vertex's patch, u, v."""
    steps = max(detail, 1)
    t = np.arange(steps + 1) / steps
    uu, vv = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    quad = _grid_faces(steps)
    parts = []
    for cp in teapot_control_points():
        p, _, _ = patch_eval(cp, uu, vv)
        parts.append({"positions": p, "normals": patch_normals(cp, uu, vv), "faces": quad.copy()})
    mesh = _merge(parts)
    patch = np.repeat(np.arange(32), len(uu)).astype(np.float64)
    mesh["patch_uv"] = np.stack([patch, np.tile(uu, 32), np.tile(vv, 32)], 1)
    return mesh


BUILDERS = {"sphere": icosphere, "plane": plane, "cube": cube, "torus": torus, "teapot": teapot}

# Shapes whose mesh is closed and wound counter-clockwise seen from outside, which the renderer
# may cull (web/js/gl/culling.js): the contract's closed_shapes, as web/js/mesh/shapes.js reads
# them (tests/test_geometry.py checks each shape's topology against it).
CLOSED_SHAPES = tuple(CONTRACT["closed_shapes"]["shapes"])


def face_normals(mesh):
    """(m, 3) unit geometric normals of the triangles, in object space: the cross product
    (b - a) x (c - a) of each triangle's edges divided by its length, and turned round where it
    points against the sum of its three vertex normals (a winding that disagrees with the
    normals: the teapot's patches), so that it faces outwards as they do. A zero-area triangle
    gets its vertex normals' direction (it covers no pixel)."""
    p, f, n = mesh["positions"], mesh["faces"], mesh["normals"]
    a, b, c = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    e1, e2 = b - a, c - a
    cross = np.stack([e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1],
                      e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2],
                      e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]], 1)
    around = n[f[:, 0]] + n[f[:, 1]] + n[f[:, 2]]
    agree = cross[:, 0] * around[:, 0] + cross[:, 1] * around[:, 1] + cross[:, 2] * around[:, 2]
    cross = np.where((agree < 0)[:, None], -cross, cross)
    zero = (cross == 0).all(1)
    cross[zero] = around[zero]
    return _normalize_rows(cross)


def flat_mesh(mesh):
    """The mesh as flat shading draws it (web/js/mesh/shapes.js flatMesh agrees): every triangle its
    own three vertices (no vertex shared), each carrying the triangle's geometric normal
    (face_normals) as its normal and the triangle's centroid (a + b + c) / 3 as `centroids`
    (3m, 3): the shader evaluates the equation there, the same at all three corners."""
    p, f = mesh["positions"], mesh["faces"]
    a, b, c = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    corner = np.arange(3 * len(f), dtype=np.int64)
    return {"positions": p[f.ravel()], "normals": np.repeat(face_normals(mesh), 3, axis=0),
            "centroids": np.repeat((a + b + c) / 3.0, 3, axis=0), "faces": corner.reshape(-1, 3)}


def load_mesh_file(path):
    """A mesh file (OBJ, STL, PLY, OFF), by the rules the page applies too (reference/meshfile.py)."""
    return meshfile.load_mesh_file(path)


def build_mesh(mesh_spec):
    """The mesh of a validated scene's `mesh` section."""
    if mesh_spec.get("file"):
        import os
        if not os.path.isfile(mesh_spec["file"]):
            raise SceneError(f"mesh.file: {mesh_spec['file']} does not exist; "
                             "allowed: a path relative to the scene file's folder")
        return load_mesh_file(mesh_spec["file"])
    return BUILDERS[mesh_spec["shape"]](mesh_spec["detail"])
