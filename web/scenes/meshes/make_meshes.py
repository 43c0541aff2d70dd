"""The golden scenes' mesh files, made by trimesh (nothing downloaded): run once, commit the files.

    .venv/bin/python tests/scenes/meshes/make_meshes.py

torus.obj      a torus as OBJ without normals (both sides compute them: area-weighted face normals
               averaged at vertices sharing a position)
sphere.stl     an icosphere (subdivision 3) as binary STL (no shared vertices, no normals per vertex)
capsule.ply    a capsule as binary little-endian PLY with its vertex normals
"""
from pathlib import Path

import trimesh

HERE = Path(__file__).resolve().parent


def main():
    torus = trimesh.creation.torus(major_radius=1.0, minor_radius=0.4, major_sections=48, minor_sections=24)
    (HERE / "torus.obj").write_text(trimesh.exchange.obj.export_obj(torus, include_normals=False, digits=6))
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    (HERE / "sphere.stl").write_bytes(trimesh.exchange.stl.export_stl(sphere))
    capsule = trimesh.creation.capsule(height=1.2, radius=0.5, count=[32, 16])
    (HERE / "capsule.ply").write_bytes(trimesh.exchange.ply.export_ply(capsule, encoding="binary",
                                                                        vertex_normal=True))


if __name__ == "__main__":
    main()
