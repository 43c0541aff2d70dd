"""The contract: the enumerations and limits of web/data/params.json ("contract"), for Python and,
as generated #defines, for GLSL. web/js/scene/contract.js reads the same file the same way, and the
shaders get the same block of #defines from both (a test compares the two).
"""
import json
import re
from functools import lru_cache

from .paths import PARAMS_FILE, WORDS_DIR


@lru_cache(maxsize=None)
def load_params(path=PARAMS_FILE):
    """The whole parameter file: {"contract": ..., "scene": ..., ...}."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


@lru_cache(maxsize=None)
def load_words(lang):
    """The words of `lang` (web/i18n/<lang>.json, as the page has them): {key: words}, a template's
    {placeholders} as str.format fills them."""
    with open(WORDS_DIR / f"{lang}.json", encoding="utf-8") as f:
        return json.load(f)


CONTRACT = load_params()["contract"]
MAX_LIGHTS = CONTRACT["max_lights"]
LIGHT_TYPES = {name: i for i, name in enumerate(CONTRACT["light_types"])}
SPECULAR_MODELS = {name: i for i, name in enumerate(CONTRACT["specular_models"])}
SHADING_METHODS = tuple(CONTRACT["shading_methods"])
TERMS = tuple(CONTRACT["terms"])
SHAPES = CONTRACT["shapes"]
PROBE_OUTPUTS = {name: i for i, name in enumerate(CONTRACT["probe_outputs"])}
PITFALLS = {p["key"]: tuple(p["defines"]) for p in CONTRACT["pitfalls"]}


def field_at(path):
    """The scene field (params.json's "scene") a control's data-path names: "lights.0.direction.0" ->
    the light's `direction` field (a list's index and a vector's component name no field of their own),
    as web/js/scene/contract.js fieldAt finds it."""
    spec = load_params()["scene"]
    for part in path.split("."):
        if spec["type"] == "list":
            spec = spec["item"]
        elif spec["type"] == "object":
            spec = next(f for f in spec["fields"] if f["key"] == part)
    return spec


def glsl_name(*parts):
    """'LIGHT', 'blinn-phong' -> 'LIGHT_BLINN_PHONG'; 'PROBE_OUTPUT', 'I_ambient' -> 'PROBE_OUTPUT_I_AMBIENT'."""
    return "_".join(re.sub(r"[^0-9A-Za-z]+", "_", p).upper() for p in parts)


def glsl_defines():
    """The contract as '#define' bodies ('NAME VALUE'), in the order web/js/scene/contract.js writes them."""
    out = [f"MAX_LIGHTS {MAX_LIGHTS}"]
    out += [f"{glsl_name('LIGHT', n)} {i}" for n, i in LIGHT_TYPES.items()]
    out += [f"{glsl_name('SPECULAR', n)} {i}" for n, i in SPECULAR_MODELS.items()]
    out += [f"{glsl_name('PROBE_OUTPUT', n)} {i}" for n, i in PROBE_OUTPUTS.items()]
    return out
