"""Mesh files: the page's parser (web/js/mesh/file.js, in its worker, in Chromium) and the
reference (reference/meshfile.py, trimesh) make the same mesh of each file, and give each bad
file the same error, in the same words, without a traceback.

The test files are made here: the built-in shapes exported by trimesh in every format (with and
without normals, ASCII and binary), plus small hand-written cases."""
import base64
import json
import math
import shutil
import struct
import subprocess
import sys

import numpy as np
import pytest
import trimesh

from reference import geometry, meshfile
from reference.mesherrors import LIMITS, MESSAGES, MeshFileError, format_mesh_error
from reference.paths import OUTPUT, ROOT
from reference.tolerance import TOL

MESHES = OUTPUT / "meshes"
SHAPES = [("sphere", 2), ("cube", 1), ("torus", 1), ("teapot", 4), ("plane", 1)]


def exports(shape, detail):
    """{file name: bytes} of one built-in shape in every format trimesh writes."""
    g = geometry.BUILDERS[shape](detail)
    m = trimesh.Trimesh(g["positions"], g["faces"], vertex_normals=g["normals"], process=False)
    ply = trimesh.exchange.ply.export_ply
    files = {
        "stl": trimesh.exchange.stl.export_stl(m),
        "ascii.stl": trimesh.exchange.stl.export_stl_ascii(m),
        "obj": trimesh.exchange.obj.export_obj(m, include_normals=False),
        "normals.obj": trimesh.exchange.obj.export_obj(m, include_normals=True),
        "ply": ply(m, encoding="binary", vertex_normal=False),
        "normals.ply": ply(m, encoding="binary", vertex_normal=True),
        "ascii.ply": ply(m, encoding="ascii", vertex_normal=False),
        "ascii-normals.ply": ply(m, encoding="ascii", vertex_normal=True),
        "off": trimesh.exchange.off.export_off(m),
    }
    return {f"{shape}-{detail}.{k}": v if isinstance(v, bytes) else v.encode() for k, v in files.items()}


GOOD = {}
for _shape, _detail in SHAPES:
    GOOD.update(exports(_shape, _detail))

# Hand-written odd cases: (file text, the mesh expected: positions and faces in canonical order).
S = 1 / math.sqrt(0.5)    # the unit square [0, 1]^2 centred and scaled: corners at +-0.5 * S
SQUARE = ([[-0.5 * S, -0.5 * S, 0], [-0.5 * S, 0.5 * S, 0], [0.5 * S, -0.5 * S, 0], [0.5 * S, 0.5 * S, 0]],
          [[0, 2, 3], [0, 3, 1]])
ODD = {
    "quad-negative.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n", SQUARE),
    "quad-slashes.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 2\n"
                         "f 1/1/1 2/1/1 3/1/1 4/1/1\n", SQUARE),
    "quad.off": ("OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", SQUARE),
    "quad.ply": ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                 "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", SQUARE),
    # a zero-area triangle beside a good one: dropped, its lone vertex with it
    "sliver.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 3 4\nf 1 2 5\n", SQUARE),
    # a pentagon (a fan) and a triangle
    "pentagon.obj": ("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\nf 1 2 3\n", None),
    "pentagon.off": ("OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n", None),
    # faces with and without v//vn corners: not every corner has a normal, so none is used
    "mixed-normals.obj": ("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nvn 1 0 0\n"
                          "f 1//1 2//1 3//1\nf 1 3 4 5\n", None),
}


def _stl_with_nan():
    data = bytearray(trimesh.exchange.stl.export_stl(trimesh.creation.box()))
    data[84 + 12:84 + 16] = struct.pack("<f", float("nan"))
    return bytes(data)


_sphere_stl = GOOD["sphere-2.stl"]
_sphere_ply = GOOD["sphere-2.normals.ply"]
TRI = "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
PLY_HEAD = ("ply\nformat {} 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n")
BAD = {   # file name: (bytes, code, data)
    "sphere.xyz": (b"v 0 0 0\n", "unknown_format", {"ext": ".xyz"}),
    "truncated.stl": (_sphere_stl[:-70], "truncated", {"format": "STL"}),
    "truncated-header.stl": (b"\x00" * 60, "truncated", {"format": "STL"}),
    "truncated-solid.stl": (b"solid" + _sphere_stl[5:-70], "truncated", {"format": "STL"}),
    "no-triangles-ascii.stl": (b"solid nothing\nendsolid nothing\n", "empty", {}),
    "truncated.ply": (_sphere_ply[:-20], "truncated", {"format": "PLY"}),
    "big-endian.ply": (PLY_HEAD.format("binary_big_endian").encode() + b"\x00" * 40, "unknown_format",
                       {"ext": "PLY binary_big_endian"}),
    "no-xyz.ply": (b"ply\nformat binary_little_endian 1.0\nelement vertex 99\nend_header\n\x01", "malformed",
                   {"format": "PLY"}),
    "index-out-of-range.obj": ((TRI + "f 1 2 4\n").encode(), "index_out_of_range", {"kind": "vertex", "count": 3}),
    "index-zero.obj": ((TRI + "f 0 1 2\n").encode(), "index_out_of_range", {"kind": "vertex", "count": 3}),
    "negative-too-far.obj": ((TRI + "f -1 -2 -4\n").encode(), "index_out_of_range", {"kind": "vertex", "count": 3}),
    "normal-out-of-range.obj": ((TRI + "vn 0 0 1\nf 1//1 2//1 3//2\n").encode(), "index_out_of_range",
                                {"kind": "normal", "count": 1}),
    "index-out-of-range.off": (b"OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 3\n", "index_out_of_range",
                               {"kind": "vertex", "count": 3}),
    "index-out-of-range.ply": (PLY_HEAD.format("ascii").encode() + b"0 0 0\n1 0 0\n1 1 0\n3 0 1 7\n",
                               "index_out_of_range", {"kind": "vertex", "count": 3}),
    "nan.obj": (b"v 0 0 nan\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "non_finite", {}),
    "infinite.obj": (b"v 0 0 inf\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "non_finite", {}),
    "nan-normal.obj": ((TRI + "vn 0 nan 1\nf 1//1 2//1 3//1\n").encode(), "non_finite", {}),
    "nan.stl": (_stl_with_nan(), "non_finite", {}),
    "nan.ply": (PLY_HEAD.format("ascii").encode() + b"0 0 0\n1 nan 0\n1 1 0\n3 0 1 2\n", "non_finite", {}),
    "zero-area.obj": (b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n", "degenerate", {"triangles": 2}),
    "no-faces.obj": (TRI.encode(), "empty", {}),
    "empty.obj": (b"", "empty", {}),
    "no-triangles.stl": (b"\x00" * 80 + struct.pack("<I", 0), "empty", {}),
    "no-faces.off": (b"OFF\n3 0 0\n0 0 0\n1 0 0\n1 1 0\n", "empty", {}),
    "not-off.off": (b"COFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n", "malformed", {"format": "OFF"}),
    "bad-index.obj": ((TRI + "f 1 2 x\n").encode(), "malformed", {"format": "OBJ"}),
}
# The limits, made small so that small files cross them.
OVER = {
    "over-bytes.stl": (_sphere_stl, {**LIMITS, "max_bytes": 1000}, "too_large_bytes",
                       {"bytes": len(_sphere_stl), "max_bytes": 1000}),
    "over-triangles.stl": (_sphere_stl, {**LIMITS, "max_triangles": 100}, "too_many_triangles",
                           {"triangles": 320, "max_triangles": 100}),
    "over-triangles.obj": (GOOD["sphere-2.obj"], {**LIMITS, "max_triangles": 100}, "too_many_triangles",
                           {"triangles": 320, "max_triangles": 100}),
}


@pytest.fixture(scope="module")
def meshes():
    if MESHES.exists():
        shutil.rmtree(MESHES)
    MESHES.mkdir(parents=True)
    for name, data in GOOD.items():
        (MESHES / name).write_bytes(data)
    for name, (text, _) in ODD.items():
        (MESHES / name).write_text(text)
    for name, (data, *_) in {**BAD, **OVER}.items():
        (MESHES / name).write_bytes(data)
    return MESHES


@pytest.fixture(scope="module")
def page(meshes, browser):
    browser.open()
    return browser


def page_load(page, name, limits=LIMITS):
    """The page's worker on the file's bytes: {mesh: {p, n, f}} or {error: {code, data, it, en}}."""
    data = base64.b64encode((MESHES / name).read_bytes()).decode()
    errors_before = len(page.console_errors)
    out = page.page.evaluate("""async ([name, limits, data]) => {
        const { loadMeshFile } = await import('./js/mesh/file.js');
        const { formatMeshError } = await import('./js/ui/mesh-wording.js');
        const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0)).buffer;
        const phases = new Set();
        try {
            const m = await loadMeshFile(bytes, name, limits, (phase) => phases.add(phase));
            return {mesh: {p: Array.from(m.positions), n: Array.from(m.normals), f: Array.from(m.faces)},
                    phases: Array.from(phases)};
        } catch (e) {
            return {error: {code: e.code, data: e.data, it: formatMeshError(e, 'it'), en: formatMeshError(e, 'en')}};
        }
    }""", [name, limits, data])
    assert page.console_errors[errors_before:] == []
    return out


def assert_same_mesh(js, py):
    np.testing.assert_array_equal(np.array(js["f"]).reshape(-1, 3), py["faces"])
    for key, k in (("p", "positions"), ("n", "normals")):
        theirs = np.array(js[key]).reshape(-1, 3).astype(np.float32)
        np.testing.assert_allclose(theirs, py[k].astype(np.float32), rtol=0, atol=TOL.geometry_atol)


def check_rules(mesh):
    """What the rules promise, whatever the file: unit normals, the bounding box centred, the
    farthest vertex at 1, triangles rotated to their lowest index and sorted, vertices sorted."""
    p, n, f = mesh["positions"], mesh["normals"], mesh["faces"]
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=TOL.closed_form)
    np.testing.assert_allclose(p.min(0) + p.max(0), 0.0, atol=TOL.closed_form)
    assert abs(np.linalg.norm(p, axis=1).max() - 1.0) <= TOL.closed_form
    assert (f[:, 0] < f[:, 1]).all() and (f[:, 0] < f[:, 2]).all()
    assert (np.diff(f[:, 0]) >= 0).all()
    assert set(np.unique(f)) == set(range(len(p)))
    assert (np.diff(p[:, 0]) >= 0).all()   # sorted by the parsed x (centring and scale keep that order)


@pytest.mark.parametrize("name", sorted(GOOD) + sorted(ODD))
def test_page_and_python_make_the_same_mesh(page, name):
    py = meshfile.load_mesh_file(MESHES / name)
    check_rules(py)
    js = page_load(page, name)
    assert "mesh" in js, js
    assert_same_mesh(js["mesh"], py)
    assert set(js["phases"]) == {"parse", "build"}
    if name in ODD and ODD[name][1] is not None:
        positions, faces = ODD[name][1]
        np.testing.assert_allclose(py["positions"], positions, atol=TOL.closed_form)
        np.testing.assert_array_equal(py["faces"], faces)
        np.testing.assert_allclose(py["normals"], [[0, 0, 1]] * 4, atol=TOL.closed_form)


def test_the_normal_rules(meshes):
    """STL corners merge by position and get smooth area-weighted normals (the icosphere's lie
    within a few degrees of the radial direction); an OBJ's own normals are kept, so the cube's
    flat faces keep their axis normals and each corner position is three vertices."""
    sphere = meshfile.load_mesh_file(MESHES / "sphere-2.stl")
    assert len(sphere["positions"]) == 162
    radial = sphere["positions"] / np.linalg.norm(sphere["positions"], axis=1)[:, None]
    assert (np.einsum("ij,ij->i", radial, sphere["normals"]) > math.cos(math.radians(3))).all()
    cube = meshfile.load_mesh_file(MESHES / "cube-1.normals.obj")
    assert len(cube["positions"]) == 6 * 9
    assert (np.abs(cube["normals"]).max(1) == 1).all() and (np.abs(cube["normals"]).sum(1) == 1).all()
    smooth = meshfile.load_mesh_file(MESHES / "cube-1.obj")   # no normals: one vertex per position
    assert len(smooth["positions"]) == 26
    mixed = meshfile.load_mesh_file(MESHES / "mixed-normals.obj")
    np.testing.assert_allclose(mixed["normals"], [[0, 0, 1]] * 5, atol=TOL.closed_form)


@pytest.mark.parametrize("name", sorted(BAD) + sorted(OVER))
def test_bad_file_same_error_on_both_sides(page, name):
    if name in OVER:
        _, limits, code, data = OVER[name]
    else:
        (_, code, data), limits = BAD[name], LIMITS
    with pytest.raises(MeshFileError) as info:
        meshfile.load_mesh_file(MESHES / name, limits)
    assert (info.value.code, info.value.data) == (code, data)
    assert str(info.value).startswith(f"mesh.file: {MESHES / name}: cannot read the mesh file: ")
    js = page_load(page, name, limits)
    assert "error" in js, js
    err = js["error"]
    assert (err["code"], err["data"]) == (code, data)
    assert err["en"] == format_mesh_error(code, data, "en") and err["it"] == format_mesh_error(code, data, "it")
    assert err["it"] != err["en"]


def test_every_code_has_words_in_both_languages():
    assert set(MESSAGES["it"]) == set(MESSAGES["en"])
    used = {code for _, code, _ in BAD.values()} | {code for *_, code, _ in OVER.values()}
    assert used == set(MESSAGES["en"])


def test_page_formats_and_limits_are_the_contracts(page):
    page_limits = page.page.evaluate("import('./js/scene/contract.js').then((m) => m.CONTRACT.mesh_file)")
    assert page_limits == LIMITS and set(LIMITS) >= {"formats", "max_bytes", "max_triangles"}


def test_bad_mesh_in_a_scene_is_one_line(tmp_path):
    (tmp_path / "nan.obj").write_bytes(BAD["nan.obj"][0])
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"mesh": {"file": "nan.obj"}}))
    r = subprocess.run([sys.executable, str(ROOT / "build.py"), "render", str(scene), "--engine", "reference",
                        "--out", str(tmp_path / "o.png")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "nan.obj: cannot read the mesh file: a coordinate or normal in use is NaN" in lines[0]
    assert not (tmp_path / "o.png").exists()
