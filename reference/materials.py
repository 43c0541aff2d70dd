"""The classic OpenGL material table (web/data/materials.tsv, copied from McReynolds & Blythe)."""
from functools import lru_cache

from .paths import MATERIALS_FILE


@lru_cache(maxsize=None)
def load_materials(path=MATERIALS_FILE):
    """Return {name: {"ambient": [r,g,b], "diffuse": [...], "specular": [...], "shininess": n,
    "alpha": a, "lecture": bool}} in the file's order."""
    rows = [line.rstrip("\n").split("\t") for line in open(path, encoding="utf-8")
            if line.strip() and not line.startswith("#")]
    header, body = rows[0], rows[1:]
    materials = {}
    for row in body:
        rec = dict(zip(header, row))
        f = lambda k: float(rec[k])
        materials[rec["name"]] = {
            "ambient": [f("ambient_r"), f("ambient_g"), f("ambient_b")],
            "diffuse": [f("diffuse_r"), f("diffuse_g"), f("diffuse_b")],
            "specular": [f("specular_r"), f("specular_g"), f("specular_b")],
            "shininess": f("shininess"),
            "alpha": f("alpha"),
            "lecture": rec["seed"] == "yes",
        }
    return materials
