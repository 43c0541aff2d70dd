"""The words of a scene's mistakes: a structured error ({path, code, value, allowed}, made by
reference/scene.py) as one line in English or Italian, with the word files' "error.<code>" and
"allowed.<kind>" (web/i18n/<lang>.json). web/js/ui/scene-wording.js writes the same lines from the
same files (a test compares the two).
"""
import json
import math
import re

from .contract import load_words


class SceneError(Exception):
    """A user's mistake in a scene: `errors` (the structured errors), `name` (the file); the message
    is the first error's, in English, prefixed by the name. Outside validation (a mesh file, a
    command's argument) it may be a message alone, with no structured errors."""

    def __init__(self, errors, name="scene"):
        if isinstance(errors, str):
            self.errors, self.name = [], None
            super().__init__(errors)
            return
        self.errors, self.name = errors, name
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        super().__init__(f"{name}: {format_error(errors[0])}{more}")


# ---------------------------------------------------------------------------------------------
# Messages

_QUOTED_KEY = re.compile(r"^$|[\x00-\x1f\x7f\u2028\u2029]")


def where_text(path):
    """["lights", 0, "cutoff"] -> 'lights[0].cutoff'; [] -> 'scene'. A key that is empty or holds a
    control character or a line separator is shown in JSON's quotes, so that a message stays one
    line and names it."""
    out = ""
    for p in path:
        if isinstance(p, str) and _QUOTED_KEY.search(p):
            p = json.dumps(p, ensure_ascii=False)
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "scene"


def value_text(value, limit=60):
    """A value as a message shows it: JSON-like, NaN and Infinity by name, cut to `limit`
    characters. Iterative, so that no value can exhaust the stack."""
    out, stack = [], [value]
    while stack and sum(map(len, out)) <= limit:
        v = stack.pop()
        if isinstance(v, _Token):
            out.append(v.text)
        elif isinstance(v, bool) or v is None:
            out.append(json.dumps(v))
        elif isinstance(v, (int, float)):
            out.append(number_text(v))
        elif isinstance(v, str):
            out.append(json.dumps(v, ensure_ascii=False))
        elif isinstance(v, list):
            parts = [_Token("[")] + [x for item in v for x in (_Token(", "), item)][1:] + [_Token("]")]
            stack.extend(reversed(parts))
        elif isinstance(v, dict):
            items = [x for k, item in v.items() for x in (_Token(", "), _Token(json.dumps(k) + ": "), item)][1:]
            stack.extend(reversed([_Token("{")] + items + [_Token("}")]))
        else:
            out.append(str(v))
    text = "".join(out)
    return text if len(text) <= limit and not stack else text[:limit] + "…"


class _Token:
    def __init__(self, text):
        self.text = text


def as_float(v):
    """float(v), an integer too large for a float64 being +-Infinity (as JavaScript reads it)."""
    try:
        return float(v)
    except OverflowError:
        return math.inf if v > 0 else -math.inf


def number_text(v):
    """A number in a message, as web/js/scene/scene.js writes it: integers as such, the shortest digits
    that read back the same, an exponent below 1e-4 and from 1e16 ('1e-6', '1.5e+20')."""
    if isinstance(v, int):
        if abs(v) < 10 ** 16:
            return str(v)
        v = as_float(v)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "Infinity" if v > 0 else "-Infinity"
    if v.is_integer() and abs(v) < 1e16:
        return str(int(v))
    if v != 0 and not 1e-4 <= abs(v) < 1e16:
        mantissa, exp = repr(v).split("e")
        return f"{mantissa}e{'+' if int(exp) >= 0 else '-'}{abs(int(exp))}"
    return repr(v)


def _words(group, key, lang):
    return load_words(lang)[f"{group}.{key}"]


def allowed_text(allowed, lang="en"):
    """What is allowed, in words: {"kind": "number", "min": 0, "max": 90, "also": [180]} ->
    'a number in [0, 90], or exactly 180'."""
    kind, w = allowed["kind"], (lambda key: _words("allowed", key, lang))
    if kind in ("number", "integer", "vector"):
        lo, hi = allowed.get("min"), allowed.get("max")
        text = w(kind)
        if lo is not None and hi is not None:
            text += " " + w("range").format(min=number_text(lo), max=number_text(hi))
        elif lo is not None:
            text += " " + w("at_least").format(min=number_text(lo))
        if allowed.get("min_abs") is not None:
            text += " " + w("min_abs").format(min_abs=number_text(allowed["min_abs"]))
        for extra in allowed.get("also", []):
            text += w("or_exactly").format(also=number_text(extra))
        return text
    if kind in ("keys", "one_of"):
        values = allowed["values"]
        shown = ", ".join(v if kind == "keys" else json.dumps(v, ensure_ascii=False) for v in values)
        return w(kind).format(values=shown)
    if kind == "list":
        return w("list").format(max_items=allowed["max_items"])
    if kind == "string":
        return w("string").format(max_length=allowed["max_length"])
    return w(kind)


def format_error(error, lang="en"):
    """The one-line message of a structured error, in English or Italian."""
    allowed = error.get("allowed") or {}
    fields = {k: (number_text(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v)
              for k, v in allowed.items() if k != "kind"}
    text = _words("error", error["code"], lang)
    if "{allowed}" in text:
        fields["allowed"] = allowed_text(allowed, lang)
    if "shape" in allowed:
        fields["shape"] = _words("shape", allowed["shape"], lang)
    value = error.get("value")
    return text.format(where=where_text(error["path"]), value=value if error.get("raw") else value_text(value), **fields)
