"""The fuzz test's cases: the project's own scene files (tests/scenes/, and web/lesson/ once it
exists) mutated by a fixed set of operators from a fixed seed, so that every run tries the same
cases. A case is {kind, name, data (the file's bytes)}; the same bytes go to the Python validator,
the command line, the page's URL (#s=, percent-encoded) and its import control.

A failing case is written to output/fuzz/<channel>/<name>.json, the mutated file itself; replay it:

    .venv/bin/python -m tests.fuzz_cases output/fuzz/<channel>/<name>.json   # the validators' answer
    python3 build.py render output/fuzz/cli/<name>.json --engine reference --out /tmp/x.png
    python3 build.py serve, then import the file (or open #s=<its text> ) in the page
"""
import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from reference.paths import OUTPUT, SCENES  # noqa: E402

SEED = 11
FAILURES = OUTPUT / "fuzz"
MARKUP = ['<img src=x onerror="window.hacked=1">', '"><svg onload=window.hacked=1>',
          "</span><script>window.hacked=1</script>"]
DEEP = 10_000                       # levels of nesting of the deep cases
HOLE = "\u0000HOLE\u0000"           # where a piece of raw text (not JSON-encodable) goes in


def seed_files():
    lessons = ROOT / "web" / "lesson"
    files = sorted(SCENES.glob("*.json"))
    if lessons.is_dir():
        files += sorted(p for p in lessons.glob("*.json") if p.name != "lesson.json")
    return files


def paths_of(raw):
    """Every path into raw (dicts and lists), root first; iterative."""
    out, stack = [], [(raw, [])]
    while stack:
        value, path = stack.pop()
        out.append(path)
        if isinstance(value, dict):
            stack.extend((v, path + [k]) for k, v in value.items())
        elif isinstance(value, list):
            stack.extend((v, path + [i]) for i, v in enumerate(value))
    return out


def get(raw, path):
    for k in path:
        raw = raw[k]
    return raw


def put(raw, path, value):
    if path:
        get(raw, path[:-1])[path[-1]] = value
        return raw
    return value


def dumps(raw, hole=""):
    """JSON text (NaN and Infinity as Python writes them), with `hole` where HOLE was put."""
    return json.dumps(raw, allow_nan=True).replace(json.dumps(HOLE), hole)


def _leaf(rng, raw):
    leaves = [p for p in paths_of(raw) if p and not isinstance(get(raw, p), (dict, list))]
    return rng.choice(leaves or [["camera"]])


def _numbers(rng, raw):
    nums = [p for p in paths_of(raw) if isinstance(get(raw, p), (int, float)) and not isinstance(get(raw, p), bool)]
    return rng.choice(nums) if nums else ["material", "shininess"]


def _node(rng, raw, kind):
    nodes = [p for p in paths_of(raw) if isinstance(get(raw, p), kind)]
    return rng.choice(nodes)


# Each operator: (rng, raw (a fresh copy), text) -> the mutated file as text or bytes.
def drop_key(rng, raw, text):
    keys = [p for p in paths_of(raw) if p and isinstance(p[-1], str)]
    if keys:
        path = rng.choice(keys)
        del get(raw, path[:-1])[path[-1]]
    return dumps(raw)


def wrong_type(rng, raw, text):
    path = _leaf(rng, raw)
    old = get(raw, path)
    choices = [v for v in ("1", True, None, {}, [], 3, [1, 2], {"x": 1}) if type(v) is not type(old)]
    return dumps(put(raw, path, rng.choice(choices)))


def non_finite(rng, raw, text):
    return dumps(put(raw, _numbers(rng, raw), rng.choice([float("nan"), float("inf"), float("-inf")])))


def huge(rng, raw, text):
    literal = rng.choice(["1e308", "-1e308", "1e39", "3.5e38", "1e400", "1" + "0" * 400, "9" * 5000, "10001"])
    return dumps(put(raw, _numbers(rng, raw), HOLE), literal)


def tiny(rng, raw, text):
    return dumps(put(raw, _numbers(rng, raw), rng.choice([5e-324, 1e-320, 1e-45, -0.0, 1e-7])))


def negative(rng, raw, text):
    path = _numbers(rng, raw)
    return dumps(put(raw, path, -abs(get(raw, path)) - rng.choice([0, 1, 1e4, 1e6])))


def deep(rng, raw, text):
    nest = rng.choice(["[" * DEEP + "]" * DEEP, '{"a":' * DEEP + "1" + "}" * DEEP, "[" * DEEP + "1" + "]" * DEEP])
    return dumps(put(raw, rng.choice(paths_of(raw)[1:] or [["camera"]]), HOLE), nest)


def long_string(rng, raw, text):
    s = rng.choice(["x" * 100_000, "é" * 2000, "x" * 1025])
    if rng.random() < 0.5:
        return dumps(put(raw, _leaf(rng, raw), s))
    get(raw, _node(rng, raw, dict))[s] = 1
    return dumps(raw)


def unknown_key(rng, raw, text):
    get(raw, _node(rng, raw, dict))[rng.choice(["colour", "Eye", "__proto__", "constructor", "a\nb", "", "x" * 80])] = 1
    return dumps(raw)


def markup(rng, raw, text):
    m = rng.choice(MARKUP)
    if rng.random() < 0.5:
        return dumps(put(raw, _leaf(rng, raw), m))
    get(raw, _node(rng, raw, dict))[m] = m
    return dumps(raw)


def empty_list(rng, raw, text):
    lists = [p for p in paths_of(raw) if isinstance(get(raw, p), list)]
    return dumps(put(raw, rng.choice(lists), []) if lists else dict(raw, lights=[]))


def too_many_lights(rng, raw, text):
    light = (raw.get("lights") or [{}])[0]
    return dumps(dict(raw, lights=[light] * rng.choice([9, 100, 10_001])))


def truncated(rng, raw, text):
    return text[:rng.randrange(0, max(len(text) - 1, 1))]


def non_utf8(rng, raw, text):
    data = text.encode("utf-8")
    at = rng.randrange(0, len(data))
    return data[:at] + rng.choice([b"\xff", b"\xfe\xff", b"\xc3", b"\xed\xa0\x80", b"\x80abc"]) + data[at:]


def duplicate_key(rng, raw, text):
    key, value = rng.choice([("fov_y", 400), ("cutoff", 95), ("shininess", -1), ("width", 0)])
    section = {"fov_y": "camera", "cutoff": None, "shininess": "material", "width": "image"}[key]
    if section is None:
        return dumps(dict(raw, lights=[HOLE]), '{"type": "spot", "cutoff": 30, "cutoff": %s}' % value)
    return dumps(dict(raw, **{section: HOLE}), '{"%s": 30, "%s": %s}' % (key, key, value))


def not_a_scene(rng, raw, text):
    return rng.choice(["", " ", "null", "[]", "42", '"scene"', "true", "\ufeff" + text, "\u0000", "{}{}", "[{}]"])


OPERATORS = {f.__name__: f for f in (drop_key, wrong_type, non_finite, huge, tiny, negative, deep, long_string,
                                     unknown_key, markup, empty_list, too_many_lights, truncated, non_utf8,
                                     duplicate_key, not_a_scene)}


def cases(per_kind=16):
    """[{kind, name, data}]: per_kind cases of each operator, each on a scene file drawn from the
    seed files by a fixed seed."""
    rng, files, out = random.Random(SEED), seed_files(), []
    texts = {f: f.read_text(encoding="utf-8") for f in files}
    for kind, op in OPERATORS.items():
        for i in range(per_kind):
            f = rng.choice(files)
            data = op(rng, json.loads(texts[f]), texts[f])
            out.append({"kind": kind, "name": f"{kind}-{i:02d}-{f.stem}",
                        "data": data if isinstance(data, bytes) else data.encode("utf-8", "surrogatepass")})
    return out


def write_failure(channel, case, why):
    """output/fuzz/<channel>/<name>.json (the case's bytes) and .why.txt; returns the path."""
    folder = FAILURES / channel
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{case['name']}.json"
    path.write_bytes(case["data"])
    path.with_suffix(".why.txt").write_text(f"{why}\n", encoding="utf-8")
    return path


def python_answer(data):
    """(scene or None, errors) of the Python side for a file's bytes, as load_scene reads it."""
    from reference.scene import parse_text, validate
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        return None, [{"path": [], "code": "cannot_read", "value": str(e), "allowed": {"kind": "file"}}]
    raw, errors = parse_text(text)
    if errors:
        return None, errors
    return validate(raw)


if __name__ == "__main__":
    from reference.scene import format_error
    for name in sys.argv[1:]:
        scene, errors = python_answer(Path(name).read_bytes())
        print(f"{name}: {'accepted' if not errors else f'{len(errors)} errors'}")
        for e in errors:
            print("  " + format_error(e))


# ---------------------------------------------------------------------------------------------
# The bounds: every number of the scene format at its documented min and max, just inside, and
# the extremes together; each must draw, finite, in the reference, the EGL app and the page.

def _fields(spec, path=()):
    for f in spec["fields"]:
        q = (*path, f["key"])
        if f["type"] == "object":
            yield from _fields(f, q)
        elif f["type"] == "list":
            yield from _fields(f["item"], (*q, 0))
        else:
            yield q, f


def _with(path, value, light="spot"):
    raw = {"image": {"width": 24, "height": 24}, "lights": [{"type": light, "cutoff": 30}]}
    node = raw
    for k in path[:-1]:
        node = node[k] if isinstance(k, int) else node.setdefault(k, {})
    node[path[-1]] = value
    return raw


EXTREMES = {   # the documented limits together (far eye, tiny scale, far light, huge attenuation...)
    "eye-far-scale-tiny": {"camera": {"eye": [1e4] * 3, "far": 1e7}, "transform": {"scale": [0.001] * 3}},
    "eye-far-fov-1": {"camera": {"eye": [0, 0, 1e4], "fov_y": 1, "far": 1e5}},
    "fov-179-near-min-far-max": {"camera": {"eye": [0, 0, 1e4], "fov_y": 179, "near": 1e-6, "far": 1e7}},
    "near-far-both-min": {"camera": {"near": 1e-6, "far": 2e-6}},
    "near-far-both-max": {"camera": {"near": 999999, "far": 1e6, "eye": [0, 0, 1e4]}},
    "eye-target-min-apart-far-out": {"camera": {"eye": [1e4, 0, 0], "target": [1e4 - 1.1e-6, 0, 0]}},
    "up-at-min-sine": {"camera": {"up": [0, 2e-6, 1]}},
    "up-at-min-length": {"camera": {"up": [0, 1.1e-6, 0]}},
    "scale-max-translate-max": {"transform": {"scale": [1000] * 3, "translate": [1e4] * 3}, "camera": {"far": 1e7}},
    "scale-mixed": {"transform": {"scale": [1000, 0.001, -1000]}},
    "light-far-attenuation-max": {"lights": [{"type": "point", "position": [1e4] * 3, "attenuation": [1e6] * 3}]},
    "light-on-surface-quadratic-max": {"lights": [{"type": "point", "position": [0, 0, 1], "attenuation": [0, 0, 1e6]}]},
    "attenuation-zero": {"lights": [{"type": "point", "position": [0, 0, 2], "attenuation": [0, 0, 0]}]},
    "spot-narrow-sharp": {"lights": [{"type": "spot", "direction": [1.1e-6, 0, 0], "cutoff": 0, "exponent": 1000}]},
    "spot-direction-max": {"lights": [{"type": "spot", "direction": [1e4, -1e4, 1e4], "cutoff": 90, "exponent": 1000}]},
    "shininess-max": {"material": {"shininess": 10000, "specular": [1, 1, 1]}},
    "object-far-in-view": {"transform": {"translate": [1e4] * 3}, "camera": {"eye": [1e4, 1e4, 9996], "target": [1e4] * 3},
                           "lights": [{"type": "point", "position": [1e4, 1e4, 9997]}]},
    "object-tiny-close": {"transform": {"scale": [0.001] * 3}, "camera": {"eye": [0, 0, 0.004], "near": 1e-6, "far": 1},
                          "lights": [{"type": "point", "position": [0, 0, 0.003]}]},
    "everything-at-a-limit": {"camera": {"eye": [1e4] * 3, "target": [-1e4] * 3, "near": 1e-6, "far": 1e7, "fov_y": 179},
                              "transform": {"scale": [0.001] * 3, "translate": [-1e4] * 3, "rotate": [360, -360, 360]},
                              "lights": [{"type": "spot", "position": [1e4, -1e4, 1e4], "direction": [-1e4, 1e4, -1e4],
                                          "attenuation": [1e6] * 3, "exponent": 1000, "cutoff": 90}],
                              "material": {"shininess": 10000}},
}


def bound_cases():
    """[(name, raw)]: each number alone at min, max and just inside; each vector all-min,
    all-max, mixed (and at min_abs); the EXTREMES. Pairs that the cross-checks refuse (near at
    its max is not less than the default far) are left to the validator's tests."""
    from reference.scene import load_params, validate
    out = []
    for path, f in _fields(load_params()["scene"]):
        name = ".".join(map(str, path))
        if f["type"] in ("number", "int") and "min" in f and "max" in f:
            eps = 1 if f["type"] == "int" else (f["max"] - f["min"]) * 1e-9
            out += [(f"{name}={v}", _with(path, v)) for v in (f["min"], f["max"], f["min"] + eps, f["max"] - eps)]
        if f["type"] == "vec3":
            lo, hi = f["min"], f["max"]
            vs = [[lo] * 3, [hi] * 3, [lo, hi, lo]] + ([[f["min_abs"]] * 3, [-f["min_abs"], hi, f["min_abs"]]] if "min_abs" in f else [])
            lights = ("spot", "point", "directional") if path[0] == "lights" else ("spot",)
            out += [(f"{name}={v}-{t}", _with(path, v, t)) for v in vs for t in lights]
    out += [(name, {"image": {"width": 24, "height": 24}, **raw}) for name, raw in EXTREMES.items()]
    return [(n, r) for n, r in out if not validate(r)[1] or n in EXTREMES]
