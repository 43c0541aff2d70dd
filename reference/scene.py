"""Scene files: read, validate against web/data/params.json, fill in the defaults.

Validation is data, not text: `validate(raw)` walks the whole scene once, puts the default where a
value is wrong and returns every mistake as an error dict

    {"path": ["lights", 0, "cutoff"], "code": "out_of_range", "value": 120,
     "allowed": {"kind": "number", "min": 0, "max": 90, "also": [180]}}

which reference/wording.py words in English or Italian. web/js/scene/scene.js walks the same file the
same way and returns the same errors; a test compares the two. reference/scenetext.py checks a
text's size and nesting before anything else.
"""
import math
from pathlib import Path

from .contract import CONTRACT, load_params
from .materials import load_materials
from .scenetext import check_limits, parse_text
from .wording import SceneError, as_float, format_error  # noqa: F401  (the scene's errors, for its users)

GEOMETRY_LIMITS = CONTRACT["geometry_limits"]


# ---------------------------------------------------------------------------------------------
# Validation: one walk over params.json's fields

class _Invalid(Exception):
    def __init__(self, code, allowed, value=None):
        self.code, self.allowed, self.value = code, allowed, value


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _enum_values(spec):
    if spec.get("values_from") == "materials":
        return list(load_materials())
    if "values_from" in spec:
        return list(CONTRACT[spec["values_from"]])
    return list(spec["values"])


def _number_allowed(spec, integer):
    allowed = {"kind": "integer" if integer else "number"}
    for k in ("min", "max", "also"):
        if k in spec:
            allowed[k] = spec[k]
    return allowed


def _check_number(value, spec, integer=False):
    allowed = _number_allowed(spec, integer)
    if not _is_number(value):
        raise _Invalid("not_number", allowed)
    if not math.isfinite(as_float(value)):
        raise _Invalid("not_finite", allowed)
    if integer and not float(value).is_integer():
        raise _Invalid("not_integer", allowed)
    if value in spec.get("also", []):
        return int(value) if integer else float(value)
    if ("min" in spec and value < spec["min"]) or ("max" in spec and value > spec["max"]):
        raise _Invalid("out_of_range", allowed)
    return int(value) if integer else float(value)


def _check_vec3(value, spec, rgb=False):
    allowed = {"kind": "rgb"} if rgb else {"kind": "vector", **{k: spec[k] for k in ("min", "max", "min_abs") if k in spec}}
    if not (isinstance(value, list) and len(value) == 3 and all(_is_number(v) for v in value)):
        raise _Invalid("not_vector", allowed)
    if not all(math.isfinite(as_float(v)) for v in value):
        raise _Invalid("not_finite", allowed)
    lo, hi = (0.0, 1.0) if rgb else (spec.get("min"), spec.get("max"))
    if any((lo is not None and v < lo) or (hi is not None and v > hi) for v in value):
        raise _Invalid("out_of_range", allowed)
    if spec.get("nonzero") and math.sqrt(sum(v * v for v in value)) < GEOMETRY_LIMITS["min_length"]:
        raise _Invalid("zero_length", {"kind": "vector", "min_length": GEOMETRY_LIMITS["min_length"]})
    if "min_abs" in spec and any(abs(v) < spec["min_abs"] for v in value):
        raise _Invalid("too_small", allowed)
    return [float(v) for v in value]


def _check_value(value, spec, path, errors):
    t = spec["type"]
    if t == "object":
        return _check_object(value, spec, path, errors)
    if t == "list":
        return _check_list(value, spec, path, errors)
    if t in ("number", "int"):
        return _check_number(value, spec, integer=(t == "int"))
    if t in ("vec3", "rgb"):
        return _check_vec3(value, spec, rgb=(t == "rgb"))
    if t == "bool":
        if not isinstance(value, bool):
            raise _Invalid("not_boolean", {"kind": "boolean"})
        return value
    if t == "string":
        limit = CONTRACT["input_limits"]["max_string_length"]
        if not isinstance(value, str) or not value or len(value) > limit:
            raise _Invalid("not_string", {"kind": "string", "max_length": limit})
        return value
    if t == "enum":
        values = _enum_values(spec)
        if not isinstance(value, str) or value not in values:
            raise _Invalid("not_allowed", {"kind": "one_of", "values": values})
        return value
    raise AssertionError(f"params.json: unknown type {t!r}")


def _check_list(value, spec, path, errors):
    max_items = CONTRACT[spec["max_items_from"]]
    if not isinstance(value, list):
        raise _Invalid("not_list", {"kind": "list", "max_items": max_items})
    if len(value) > max_items:
        errors.append({"path": path, "code": "too_many_items", "value": len(value),
                       "allowed": {"kind": "list", "max_items": max_items}})
        value = value[:max_items]
    out = []
    for i, item in enumerate(value):
        try:
            out.append(_check_value(item, spec["item"], path + [i], errors))
        except _Invalid as e:      # an item that is not an object is left out
            errors.append({"path": path + [i], "code": e.code, "value": item, "allowed": e.allowed})
    return out


def _default(spec):
    if spec["type"] == "object":
        return _check_object({}, spec, [], [])
    if spec["type"] == "list":
        return [_check_value(item, spec["item"], [], []) for item in spec.get("default_items", [])]
    d = spec.get("default")
    return list(d) if isinstance(d, list) else d


def _check_object(value, spec, path, errors):
    if not isinstance(value, dict):
        raise _Invalid("not_object", {"kind": "object"})
    fields = {f["key"]: f for f in spec["fields"]}
    for key in value:
        if key not in fields:
            errors.append({"path": path + [key], "code": "unknown_key", "value": key,
                           "allowed": {"kind": "keys", "values": list(fields)}})
    out = {}
    for key, field in fields.items():
        out[key] = _default(field)
        if key in value and not (value[key] is None and field.get("default", 0) is None):
            try:
                out[key] = _check_value(value[key], field, path + [key], errors)
            except _Invalid as e:
                errors.append({"path": path + [key], "code": e.code, "value": value[key], "allowed": e.allowed})
    return out


def _cross_checks(scene, raw, errors):
    """The rules that span several keys (the rest are in params.json); each puts defaults back."""
    defaults = _default(load_params()["scene"])
    mesh, raw_mesh = scene["mesh"], raw.get("mesh") if isinstance(raw.get("mesh"), dict) else {}
    if "file" in raw_mesh and "shape" in raw_mesh:
        errors.append({"path": ["mesh"], "code": "shape_and_file", "value": None, "allowed": {"kind": "shape_or_file"}})
        mesh["file"] = None
    if mesh["file"] is not None:
        mesh["shape"] = None
    else:
        shape = CONTRACT["shapes"][mesh["shape"]]
        if mesh["detail"] is not None and mesh["detail"] > shape["max_detail"]:
            errors.append({"path": ["mesh", "detail"], "code": "detail_out_of_range", "value": mesh["detail"],
                           "allowed": {"kind": "integer", "min": 0, "max": shape["max_detail"], "shape": mesh["shape"]}})
            mesh["detail"] = None
        if mesh["detail"] is None:
            mesh["detail"] = shape["default_detail"]
    cam = scene["camera"]
    view = [t - e for t, e in zip(cam["target"], cam["eye"])]
    if math.sqrt(sum(v * v for v in view)) < GEOMETRY_LIMITS["min_length"]:
        errors.append({"path": ["camera"], "code": "eye_is_target", "value": None,
                       "allowed": {"kind": "distinct_points", "min_length": GEOMETRY_LIMITS["min_length"]}})
        cam["eye"], cam["target"] = defaults["camera"]["eye"], defaults["camera"]["target"]
        view = [t - e for t, e in zip(cam["target"], cam["eye"])]
    if _sine(view, cam["up"]) < GEOMETRY_LIMITS["min_sine"]:
        errors.append({"path": ["camera", "up"], "code": "up_parallel", "value": cam["up"], "allowed": {"kind": "not_parallel"}})
        cam["up"] = defaults["camera"]["up"]
        if _sine(view, cam["up"]) < GEOMETRY_LIMITS["min_sine"]:
            scene["camera"] = cam = defaults["camera"]
    if not cam["near"] < cam["far"]:
        errors.append({"path": ["camera"], "code": "near_not_less_than_far", "value": None,
                       "allowed": {"kind": "near_far", "near": cam["near"], "far": cam["far"]}})
        cam["near"], cam["far"] = defaults["camera"]["near"], defaults["camera"]["far"]
    # Material: the preset first, then the explicit keys override it.
    raw_mat = raw.get("material") if isinstance(raw.get("material"), dict) else {}
    mat = scene["material"]
    if mat["preset"] is not None:
        preset = load_materials()[mat["preset"]]
        for key in CONTRACT["material_table"]["preset_keys"]:
            if key not in raw_mat or any(e["path"] == ["material", key] for e in errors):
                mat[key] = list(preset[key]) if isinstance(preset[key], list) else preset[key]


def _sine(a, b):
    """|a x b| / (|a| |b|): 0 for parallel vectors."""
    cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    la, lb = math.sqrt(sum(v * v for v in a)), math.sqrt(sum(v * v for v in b))
    return math.sqrt(sum(c * c for c in cross)) / (la * lb) if la > 0 and lb > 0 else 0.0


def validate(raw):
    """(scene, errors): the scene always complete and valid (the default wherever raw was wrong),
    errors the structured list of what was wrong, in the order of params.json."""
    errors, found = [], check_limits(raw)
    while found:                       # leave out each top-level key that is too large
        errors += found
        raw = _without(raw, found[0]["path"])
        found = check_limits(raw)
    try:
        scene = _check_object(raw, load_params()["scene"], [], errors)
    except _Invalid as e:
        errors.append({"path": [], "code": e.code, "value": raw, "allowed": e.allowed})
        scene, raw = _default(load_params()["scene"]), {}
    _cross_checks(scene, raw, errors)
    return scene, errors


def _without(raw, path):
    """raw with the top-level key that holds `path` left out ({} when the path is the root or
    raw is no object)."""
    if not path or not isinstance(raw, dict):
        return {}
    return {k: v for k, v in raw.items() if k != path[0]}


def parse_scene(raw, name="scene"):
    """Validate a decoded scene and return it complete; any mistake raises SceneError."""
    scene, errors = validate(raw)
    if errors:
        raise SceneError(errors, name)
    return scene


def load_scene(path):
    """Read and validate a scene file; mesh.file becomes an absolute path beside the scene."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")   # a byte-order mark is no mistake (the page ignores it too)
    except (OSError, UnicodeDecodeError) as e:
        raise SceneError([{"path": [], "code": "cannot_read", "raw": True,
                           "value": f"{e.__class__.__name__}: {e}", "allowed": {"kind": "file"}}], str(path)) from None
    raw, errors = parse_text(text)
    if errors:
        raise SceneError(errors, str(path))
    scene = parse_scene(raw, str(path))
    if scene["mesh"]["file"] is not None:
        mesh_file = (path.parent / scene["mesh"]["file"]).resolve()
        if not mesh_file.is_file():
            raise SceneError([{"path": ["mesh", "file"], "code": "no_mesh_file", "raw": True,
                               "value": str(mesh_file), "allowed": {"kind": "mesh_file"}}], str(path))
        scene["mesh"]["file"] = str(mesh_file)
    scene["name"] = path.stem
    return scene
