"""Scene files: read, validate against web/data/params.json, fill in the defaults.

The page (web/js/scene.js) applies the same rules to the same parameter file, so a scene that
one accepts the other accepts, with the same defaults.
"""
import decimal
import json
import math
from functools import lru_cache
from pathlib import Path

from .contract import CONTRACT, load_params
from .materials import load_materials


class SceneError(Exception):
    """A user's mistake in a scene file: the message names the file, the key and what is allowed."""


def _fmt(value):
    """A value as the messages show it, written exactly as web/js/scene.js writes it (JavaScript's
    number format, ", " between items), so that the page and build.py say the same words."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return "null"
        if value.is_integer() and abs(value) < 1e21:
            return str(int(value))
        text = repr(value)
        if "e" in text:
            mantissa, exp = text.split("e")
            exp = int(exp)
            if -7 < exp < 21:
                return format(decimal.Decimal(text), "f")
            return f"{mantissa}e{'+' if exp > 0 else '-'}{abs(exp)}"
        return text
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(k, ensure_ascii=False)}: {_fmt(v)}" for k, v in value.items()) + "}"
    return json.dumps(value)


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _range_text(spec):
    lo, hi = spec.get("min"), spec.get("max")
    if lo is not None and hi is not None:
        text = f"in [{_fmt(lo)}, {_fmt(hi)}]"
    elif lo is not None:
        text = f">= {_fmt(lo)}"
    elif hi is not None:
        text = f"<= {_fmt(hi)}"
    else:
        text = ""
    for extra in spec.get("also", []):
        text += f", or exactly {_fmt(extra)}"
    return text


def _check_number(value, spec, where, integer=False):
    kind = "an integer" if integer else "a number"
    ok = _is_number(value) and (not integer or float(value).is_integer())
    allowed = f"{kind} {_range_text(spec)}".strip()
    if not ok:
        raise SceneError(f"{where}: {_fmt(value)} is not {kind}; allowed: {allowed}")
    if value in spec.get("also", []):
        return int(value) if integer else float(value)
    lo, hi = spec.get("min"), spec.get("max")
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise SceneError(f"{where}: {_fmt(value)} is out of range; allowed: {allowed}")
    return int(value) if integer else float(value)


def _check_vec3(value, spec, where, rgb=False):
    what = "an RGB triple [r, g, b] of numbers in [0, 1]" if rgb else "a list of 3 numbers [x, y, z]"
    if spec.get("min") is not None and not rgb:
        what = f"a list of 3 numbers, each >= {_fmt(spec['min'])}"
    if not (isinstance(value, list) and len(value) == 3 and all(_is_number(v) for v in value)):
        raise SceneError(f"{where}: {_fmt(value)} is not {what}")
    lo, hi = (0.0, 1.0) if rgb else (spec.get("min"), spec.get("max"))
    for v in value:
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise SceneError(f"{where}: {_fmt(value)} is out of range; allowed: {what}")
    if spec.get("nonzero") and all(v == 0 for v in value):
        raise SceneError(f"{where}: {_fmt(value)} has zero length; allowed: any non-zero vector")
    if spec.get("nonzero_components") and any(v == 0 for v in value):
        raise SceneError(f"{where}: {_fmt(value)} has a zero component; allowed: non-zero numbers")
    return [float(v) for v in value]


def _enum_values(spec):
    if spec.get("values_from") == "materials":
        return list(load_materials())
    return list(CONTRACT[spec["values_from"]]) if "values_from" in spec else spec["values"]


def _check_value(value, spec, where):
    t = spec["type"]
    if t == "object":
        return _check_object(value, spec, where)
    if t == "list":
        if not isinstance(value, list):
            raise SceneError(f"{where}: {_fmt(value)} is not a list; allowed: a list of up to "
                             f"{CONTRACT[spec['max_items_from']]} objects")
        if len(value) > CONTRACT[spec["max_items_from"]]:
            raise SceneError(f"{where}: {len(value)} items; allowed: at most {CONTRACT[spec['max_items_from']]}")
        return [_check_value(item, spec["item"], f"{where}[{i}]") for i, item in enumerate(value)]
    if t == "number":
        return _check_number(value, spec, where)
    if t == "int":
        return _check_number(value, spec, where, integer=True)
    if t in ("vec3", "rgb"):
        return _check_vec3(value, spec, where, rgb=(t == "rgb"))
    if t == "bool":
        if not isinstance(value, bool):
            raise SceneError(f"{where}: {_fmt(value)} is not a boolean; allowed: true or false")
        return value
    if t == "string":
        if not isinstance(value, str) or not value:
            raise SceneError(f"{where}: {_fmt(value)} is not a non-empty string")
        return value
    if t == "enum":
        values = _enum_values(spec)
        if value not in values:
            raise SceneError(f"{where}: {_fmt(value)} is not allowed; allowed: "
                             + ", ".join(_fmt(v) for v in values))
        return value
    raise AssertionError(f"params.json: unknown type {t!r}")


def _default(spec):
    if spec["type"] == "object":
        return _check_object({}, spec, "")
    if spec["type"] == "list":
        return [_check_value(item, spec["item"], "") for item in spec.get("default_items", [])]
    return spec.get("default")


def _check_object(value, spec, where):
    if not isinstance(value, dict):
        raise SceneError(f"{where or 'scene'}: {_fmt(value)} is not an object")
    fields = {f["key"]: f for f in spec["fields"]}
    for key in value:
        if key not in fields:
            raise SceneError(f"{_join(where, key)}: unknown key; allowed: " + ", ".join(fields))
    out = {}
    for key, field in fields.items():
        if key in value and not (value[key] is None and field.get("default", 0) is None):
            out[key] = _check_value(value[key], field, _join(where, key))
        else:
            out[key] = _default(field)
    return out


def _join(where, key):
    return f"{where}.{key}" if where else key


def _cross_checks(scene, raw):
    """The rules that span several keys (the rest are in params.json)."""
    params = load_params()
    mesh_spec = next(f for f in params["scene"]["fields"] if f["key"] == "mesh")
    detail_spec = next(f for f in mesh_spec["fields"] if f["key"] == "detail")
    mesh, raw_mesh = scene["mesh"], raw.get("mesh", {})
    if "file" in raw_mesh and "shape" in raw_mesh:
        raise SceneError("mesh: both 'shape' and 'file' given; allowed: one of them")
    if mesh["file"] is not None:
        mesh["shape"] = None
    else:
        cap = CONTRACT["shapes"][mesh["shape"]]["max_detail"]
        if mesh["detail"] is None:
            mesh["detail"] = CONTRACT["shapes"][mesh["shape"]]["default_detail"]
        elif mesh["detail"] > cap:
            raise SceneError(f"mesh.detail: {mesh['detail']} is out of range for a {mesh['shape']}; "
                             f"allowed: an integer in [0, {cap}]")
    cam = scene["camera"]
    view = [t - e for t, e in zip(cam["target"], cam["eye"])]
    if all(v == 0 for v in view):
        raise SceneError("camera: eye and target are the same point; allowed: distinct points")
    cross = [view[1] * cam["up"][2] - view[2] * cam["up"][1],
             view[2] * cam["up"][0] - view[0] * cam["up"][2],
             view[0] * cam["up"][1] - view[1] * cam["up"][0]]
    if all(abs(c) < 1e-12 for c in cross):
        raise SceneError("camera.up: parallel to the view direction; allowed: any other direction")
    if not cam["near"] < cam["far"]:
        raise SceneError(f"camera: near {_fmt(cam['near'])} is not less than far {_fmt(cam['far'])}")
    # Material: the preset first, then the explicit keys override it.
    raw_mat = raw.get("material", {})
    mat = scene["material"]
    if mat["preset"] is not None:
        preset = load_materials()[mat["preset"]]
        for key in ("ambient", "diffuse", "specular", "shininess"):
            if key not in raw_mat:
                mat[key] = list(preset[key]) if isinstance(preset[key], list) else preset[key]


def parse_scene(raw, name="scene"):
    """Validate a decoded scene (a dict) and return it complete, defaults filled in.
    Raises SceneError with a message that starts with `name`."""
    params = load_params()
    try:
        scene = _check_object(raw, params["scene"], "")
        _cross_checks(scene, raw)
    except SceneError as e:
        raise SceneError(f"{name}: {e}") from None
    return scene


def load_scene(path):
    """Read and validate a scene file; mesh.file becomes an absolute path beside the scene."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise SceneError(f"{path}: cannot read the scene file ({e.__class__.__name__}: {e})") from None
    try:
        raw = json.loads(text)
    except json.JSONDecodeError as e:
        raise SceneError(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
    scene = parse_scene(raw, str(path))
    if scene["mesh"]["file"] is not None:
        mesh_file = (path.parent / scene["mesh"]["file"]).resolve()
        if not mesh_file.is_file():
            raise SceneError(f"{path}: mesh.file: {mesh_file} does not exist; allowed: a path "
                             "relative to the scene file's folder, to an OBJ, STL, PLY, OFF or GLB file")
        scene["mesh"]["file"] = str(mesh_file)
    scene["name"] = path.stem
    return scene
