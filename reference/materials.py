"""The classic OpenGL material table (web/data/materials.tsv, copied from McReynolds & Blythe)."""
from functools import lru_cache

from .contract import CONTRACT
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
        # each of the contract's preset keys: a colour in columns key_r, key_g, key_b, or a number in key
        value = lambda k: [f(f"{k}_r"), f(f"{k}_g"), f(f"{k}_b")] if f"{k}_r" in header else f(k)
        materials[rec["name"]] = {**{k: value(k) for k in CONTRACT["material_table"]["preset_keys"]},
                                  "alpha": f("alpha"), "lecture": rec["seed"] == "yes"}
    return materials
