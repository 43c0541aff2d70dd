"""The contract (web/data/params.json "contract") is typed once: the code reads it, the GLSL gets it
as generated #defines, and no list or number of it reappears as a literal anywhere else."""
import itertools
import re

import pytest

from reference.contract import CONTRACT, glsl_defines
from reference.paths import ROOT, WEB

SOURCES = sorted([*WEB.glob("js/**/*.js"), *WEB.glob("shaders/*"), WEB / "index.html",
                  *(ROOT / "reference").rglob("*.py"), ROOT / "build.py"])


def texts():
    return {p.relative_to(ROOT).as_posix(): p.read_text(encoding="utf-8") for p in SOURCES}


def literal_runs(values):
    """Regexes matching a contract list written out as literals: the whole list when it is short
    (at most 4 items), any 3 neighbouring items of a longer one (5 of a list of numbers); as a list ("a", "b") or as the
    keys of a dict ("a": 0, "b": 1), which is how a copied list shows itself."""
    q = lambda v: (r"[\"']" + re.escape(v) + r"[\"']") if isinstance(v, str) else (r"(?<![\w.])" + re.escape(str(v)) + r"(?![\w.])")
    sep = r"\s*(?:,|:\s*-?[\d.]+\s*,)\s*"
    n = (len(values) if len(values) <= 4 else 3) if isinstance(values[0], str) else min(len(values), 5)
    return [re.compile(sep.join(q(v) for v in values[i:i + n])) for i in range(len(values) - n + 1)]


LISTS = {
    "light_types": CONTRACT["light_types"],
    "specular_models": CONTRACT["specular_models"],
    "shading_methods": CONTRACT["shading_methods"],
    "terms": CONTRACT["terms"],
    "shapes": list(CONTRACT["shapes"]),
    "probe_outputs": CONTRACT["probe_outputs"],
    "pitfalls": [p["key"] for p in CONTRACT["pitfalls"]],
    "views": CONTRACT["views"],
    "compares": CONTRACT["compares"],
    "shininess_row": CONTRACT["shininess_row"],
    "teapot details": CONTRACT["shapes"]["teapot"]["study_details"],
}


@pytest.mark.parametrize("name", LISTS)
def test_no_list_of_the_contract_is_copied(name):
    found = [(f, m.group(0)) for f, text in texts().items() for rx in literal_runs(LISTS[name]) for m in rx.finditer(text)]
    assert found == [], f"{name} typed again (read it from the contract): {found}"


def test_no_number_of_the_contract_is_copied():
    numbered = [re.compile(r"#define\s+(MAX_LIGHTS|LIGHT_[A-Z_]+|SPECULAR_[A-Z_]+|TERM_SLOT_[A-Z_]+|PROBE_OUTPUT_[A-Z_]+)\s+\d"),
                re.compile(r"u_probeOutput\s*==\s*\d"), re.compile(r"u_terms\.[xyzw]"),
                re.compile(r"MAX_LIGHTS\s*=\s*\d"), re.compile(r"\[\s*pad\s*\]\s*\*\s*\(\s*\d"),
                re.compile(r"PITFALL_[A-Z_]+\s*\+\s*PITFALL")]
    found = [(f, m.group(0)) for f, text in texts().items() for rx in numbered for m in rx.finditer(text)]
    assert found == [], found


def test_the_detectors_catch_a_copy():
    """The checks above can fail: each finds the copies that the project used to have."""
    old = ('LIGHT_TYPES = {"directional": 0, "point": 1, "spot": 2}\n'
           'const SHAPES = ["sphere", "plane", "cube", "torus", "teapot"];\n'
           "teapot: [1, 2, 4, 6, 8, 12, 16, 24, 32]\n#define MAX_LIGHTS 8\nif (u_probeOutput == 3) return\n")
    assert any(rx.search(old) for rx in literal_runs(LISTS["light_types"]))
    assert any(rx.search(old) for rx in literal_runs(LISTS["shapes"]))
    assert any(rx.search(old) for rx in literal_runs(LISTS["teapot details"]))
    assert re.search(r"#define\s+MAX_LIGHTS\s+\d", old) and re.search(r"u_probeOutput\s*==\s*\d", old)


def test_glsl_gets_the_contract_from_both_assemblers(browser):
    """The page's and the harness's shader assembly prepend the same generated block."""
    browser.open()
    page = browser.page.evaluate("async () => (await import('./js/scene/contract.js')).glslDefines()")
    assert page == glsl_defines()
    numbers = dict(d.split(" ", 1) for d in page)
    assert numbers["MAX_LIGHTS"] == str(CONTRACT["max_lights"])
    for kind, prefix in (("light_types", "LIGHT_"), ("specular_models", "SPECULAR_")):
        assert [numbers[prefix + v.upper().replace("-", "_")] for v in CONTRACT[kind]] == [str(i) for i in range(len(CONTRACT[kind]))]


def test_the_shape_builders_are_the_contracts_shapes():
    from reference.geometry import BUILDERS
    assert list(BUILDERS) == list(CONTRACT["shapes"])


def test_every_pitfall_define_exists_in_the_shaders():
    shaders = "".join(p.read_text() for p in WEB.glob("shaders/*"))
    defines = set(itertools.chain.from_iterable(p["defines"] for p in CONTRACT["pitfalls"]))
    assert defines and all(f"PITFALL_{d.removeprefix('PITFALL_')}" in shaders for d in defines)
    assert set(re.findall(r"#ifn?def (PITFALL_\w+)", shaders)) == defines
