"""A scene's text and value before validation: its size, nesting and strings are checked first,
without recursion (contract.input_limits), so that no input can exhaust the stack or the memory.
web/js/scene/scene-text.js does the same.
"""
import json

from .contract import CONTRACT

INPUT_LIMITS = CONTRACT["input_limits"]


def _json_int(digits):
    """An integer literal as JavaScript's JSON.parse reads it when it is longer than a float64
    holds exactly (and Python's int() would refuse 4,300 digits or more): a float, Infinity
    beyond 1.8e308."""
    return int(digits) if len(digits) <= 15 else float(digits)


def check_limits(raw):
    """[] or [one error]: the first place where `raw` is nested deeper than max_depth, holds more
    than max_values values, or a string longer than max_string_length."""
    stack, count = [(raw, [], 0)], 0
    while stack:
        value, path, depth = stack.pop()
        count += 1
        if count > INPUT_LIMITS["max_values"]:
            return [{"path": [], "code": "too_many_values", "value": None,
                     "allowed": {"kind": "size", "max_values": INPUT_LIMITS["max_values"]}}]
        if isinstance(value, (list, dict)):
            if depth >= INPUT_LIMITS["max_depth"]:
                return [{"path": path, "code": "too_deep", "value": None,
                         "allowed": {"kind": "depth", "max_depth": INPUT_LIMITS["max_depth"]}}]
            items = value.items() if isinstance(value, dict) else enumerate(value)
            stack.extend((v, path + [k], depth + 1) for k, v in items)
        elif isinstance(value, str) and len(value) > INPUT_LIMITS["max_string_length"]:
            return [{"path": path, "code": "too_long", "value": len(value),
                     "allowed": {"kind": "string", "max_length": INPUT_LIMITS["max_string_length"]}}]
    return []


def parse_text(text):
    """(raw, errors) of a scene's JSON text: its size and nesting are checked before json.loads."""
    size = len(text.encode("utf-8"))
    if size > INPUT_LIMITS["max_bytes"]:
        return None, [{"path": [], "code": "too_large", "value": size,
                       "allowed": {"kind": "size", "max_bytes": INPUT_LIMITS["max_bytes"]}}]
    depth, deepest, in_string, escaped = 0, 0, False, False
    for ch in text:   # the nesting of the text itself, so that json.loads never recurses too far
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif ch in "]}":
            depth -= 1
    if deepest > INPUT_LIMITS["max_depth"]:
        return None, [{"path": [], "code": "too_deep", "value": None,
                       "allowed": {"kind": "depth", "max_depth": INPUT_LIMITS["max_depth"]}}]
    try:
        return json.loads(text, parse_int=_json_int), []
    except json.JSONDecodeError as e:
        return None, [{"path": [], "code": "not_json", "raw": True,
                       "value": f"line {e.lineno}, column {e.colno}: {e.msg}", "allowed": {"kind": "json"}}]
