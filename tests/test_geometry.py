"""The built-in meshes."""
import numpy as np
import pytest

from reference import geometry
from reference.scene import SceneError


def check_mesh(m):
    p, n, f = m["positions"], m["normals"], m["faces"]
    assert p.dtype == np.float64 and n.shape == p.shape and f.shape[1] == 3
    assert np.isfinite(p).all() and np.isfinite(n).all()
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    assert f.min() == 0 and f.max() == len(p) - 1


@pytest.mark.parametrize("detail", [0, 1, 3])
def test_icosphere(detail):
    m = geometry.icosphere(detail)
    check_mesh(m)
    assert len(m["positions"]) == 10 * 4 ** detail + 2 and len(m["faces"]) == 20 * 4 ** detail
    np.testing.assert_allclose(np.linalg.norm(m["positions"], axis=1), 1.0, atol=1e-15)
    np.testing.assert_array_equal(m["normals"], m["positions"])


def test_plane_and_cube():
    p = geometry.plane(2)
    check_mesh(p)
    assert len(p["faces"]) == 2 * 16 and (p["positions"][:, 1] == 0).all()
    assert (p["normals"] == [0, 1, 0]).all() and np.abs(p["positions"]).max() == 1
    c = geometry.cube(1)
    check_mesh(c)
    assert len(c["faces"]) == 6 * 2 * 4
    # flat faces: every vertex lies on the face its normal names
    np.testing.assert_array_equal((c["positions"] * c["normals"]).sum(1), 1.0)
    # counter-clockwise seen from outside: the geometric normal agrees with the vertex normal
    a, b, cc = (c["positions"][c["faces"][:, i]] for i in range(3))
    assert (np.einsum("ij,ij->i", np.cross(b - a, cc - a), c["normals"][c["faces"][:, 0]]) > 0).all()


def test_torus():
    m = geometry.torus(2)
    check_mesh(m)
    p = m["positions"]
    ring = np.stack([p[:, 0], np.zeros(len(p)), p[:, 2]], 1)
    ring /= np.linalg.norm(ring, axis=1)[:, None]
    np.testing.assert_allclose(np.linalg.norm(p - ring, axis=1), 0.4, atol=1e-12)
    np.testing.assert_allclose(m["normals"], (p - ring) / 0.4, atol=1e-12)


@pytest.mark.parametrize("detail", [1, 4, 16])
def test_teapot_degenerate_patches_give_unit_normals(detail):
    m = geometry.teapot(detail)
    check_mesh(m)
    assert np.linalg.norm(m["positions"], axis=1).max() <= 1.0
    top = m["positions"][:, 1].argmax()        # the lid knob's collapsed apex
    assert m["normals"][top] @ [0, 1, 0] > 0.99
    bottom = m["positions"][:, 1].argmin()
    assert m["normals"][bottom] @ [0, -1, 0] > 0.99


def test_teapot_normals_point_outwards():
    """The body (patches 4-11), the lid's base (24-27) and the bottom (28-31) are surfaces of
    revolution about the data's z axis (y here): their normals leave that axis. (The rim, 0-3,
    rolls over into the pot, so its inner side rightly faces the axis.)"""
    detail = 8
    m = geometry.teapot(detail)
    per_patch = (detail + 1) ** 2
    patch = np.arange(len(m["positions"])) // per_patch
    _, points = geometry.read_teapot()
    p = points[:, [0, 2, 1]] * [1.0, 1.0, -1.0]
    centre = (p.min(0) + p.max(0)) / 2
    axis_x = -centre[0] / np.sqrt(((p - centre) ** 2).sum(1)).max()   # where data x = 0 lands
    x, z = m["positions"][:, 0] - axis_x, m["positions"][:, 2]
    radius = np.hypot(x, z)
    revolved = (((4 <= patch) & (patch <= 11)) | (patch >= 24)) & (radius > 0.05)
    radial = (m["normals"][:, 0] * x + m["normals"][:, 2] * z)[revolved] / radius[revolved]
    assert revolved.sum() == 16 * per_patch - (radius <= 0.05)[(patch >= 24)].sum()
    assert (radial > 0).all(), radial.min()
    lid = m["positions"][:, 1] > 0.45
    assert (m["normals"][lid, 1] > 0).all()        # the lid and its knob face up


def _boundary_and_winding(mesh):
    """(directed edges without their reverse, whether no directed edge comes twice, fraction of triangles wound counter-clockwise about
    their vertex normals), positions merged exactly so that patch and face seams join."""
    f = mesh["faces"].reshape(-1, 3)
    _, merged = np.unique(mesh["positions"], axis=0, return_inverse=True)
    F = merged.ravel()[f]
    edges = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    edges = edges[edges[:, 0] != edges[:, 1]]                       # collapsed patch rows
    directed = set(map(tuple, edges))
    open_edges = sum((b, a) not in directed for a, b in directed)
    p, n = mesh["positions"], mesh["normals"]
    g = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    return open_edges, len(directed) == len(edges), float((np.einsum("ij,ij->i", g, n[f].sum(1)) > 0).mean())


@pytest.mark.parametrize("shape", list(geometry.BUILDERS))
def test_closed_shapes_are_closed_and_wound_outwards(shape):
    """The page culls back faces only for CLOSED_SHAPES seen from outside: each must be closed
    (every edge in both directions, none twice) and wound counter-clockwise about its normals at
    every detail it is drawn at; the others must really be open (else they could be culled too)."""
    details = (0, 1, 2, 3)
    for detail in details:
        open_edges, once, ccw = _boundary_and_winding(geometry.BUILDERS[shape](detail))
        if shape in geometry.CLOSED_SHAPES:
            assert open_edges == 0 and once and ccw == 1.0, (shape, detail, open_edges, once, ccw)
        else:
            assert open_edges > 0, (shape, detail)


def test_unreadable_mesh_file(tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\x00\x01 not a mesh at all")
    with pytest.raises(SceneError, match="cannot read the mesh file|holds no triangles"):
        geometry.load_mesh_file(str(bad))
    with pytest.raises(SceneError, match="does not exist"):
        geometry.build_mesh({"file": str(tmp_path / "missing.obj")})


def test_mesh_file_normals(tmp_path):
    (tmp_path / "quad.obj").write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n")
    m = geometry.build_mesh({"file": str(tmp_path / "quad.obj")})
    check_mesh(m)
    np.testing.assert_allclose(m["normals"], [[0, 0, 1]] * 4, atol=1e-12)
