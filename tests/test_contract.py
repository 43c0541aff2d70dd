"""The contract (web/data/params.json "contract") is typed once: the code reads it, the GLSL gets it
as generated #defines, and no list or number of it reappears as a literal anywhere else."""
import itertools
import re

import pytest

from helpers import explorer_document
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
    "sphere details": CONTRACT["shapes"]["sphere"]["study_details"],
    "material preset keys": CONTRACT["material_table"]["preset_keys"],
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


def any_two(names):
    """A regex matching two names of a contract list written side by side as literals, in any
    order ("point", "spot"): how a part of the list (the closed shapes, the light types that use
    a field) shows itself when it is typed instead of read."""
    q = "|".join(re.escape(n) for n in names)
    return re.compile(rf"[\"']({q})[\"']\s*,\s*[\"']({q})[\"']")


SHAPE_NAMES = "|".join(re.escape(n) for n in CONTRACT["shapes"])
# Copies of a part of the contract, or of what it says per item: the regex and what to read instead.
PARTS = {
    "part of the light types": (any_two(CONTRACT["light_types"]), "contract.light_fields"),
    "part of the shapes": (any_two(CONTRACT["shapes"]), "contract.closed_shapes"),
    "a switch over the shapes": (re.compile(rf"case\s+[\"']({SHAPE_NAMES})[\"']"), "one table keyed by the contract's shapes"),
    "numbers per shape": (re.compile(rf"[\"']?\b({SHAPE_NAMES})\b[\"']?\s*:\s*[\[(]\s*-?\d"), "contract.shapes"),
    "light types per light field": (re.compile(rf"\b({'|'.join(CONTRACT['light_fields']['applies_to'])})[\"']?\s*:\s*\[\s*"
                                               rf"[\"']({'|'.join(CONTRACT['light_types'])})[\"']"), "contract.light_fields"),
}


@pytest.mark.parametrize("name", PARTS)
def test_no_part_of_the_contract_is_copied(name):
    rx, instead = PARTS[name]
    found = [(f, m.group(0)) for f, text in texts().items() for m in rx.finditer(text)]
    assert found == [], f"{name} typed again (read {instead}): {found}"


def test_attribute_locations_are_written_once_in_the_vertex_shaders():
    """Each vertex attribute's location is its `layout(location = N)` in web/shaders/*.vert, the
    same for the same name in every shader; the code that feeds the attributes reads them from
    there (gl/shaders.js attributeLocations, egl_app.py attribute_locations) and never binds or
    numbers one itself (by a literal or by the order of an array)."""
    declared = {}
    for vert in sorted(WEB.glob("shaders/*.vert")):
        text = vert.read_text(encoding="utf-8")
        bare = re.findall(r"^\s*in\s+\w+\s+(\w+)\s*;", text, re.M)
        assert bare == [], f"{vert.name}: attributes without layout(location = N): {bare}"
        for loc, name in re.findall(r"^\s*layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+\w+\s+(\w+)\s*;", text, re.M):
            assert declared.setdefault(name, loc) == loc, f"{name} at two locations"
    assert declared and len(set(declared.values())) == len(declared), declared
    users = {**texts(), **{p.relative_to(ROOT).as_posix(): p.read_text(encoding="utf-8")
                           for p in (ROOT / "reference" / "tools" / "peer" / "pages").glob("*.js")}}
    numbered = re.compile(r"(?i)bindAttribLocation|(?:enableVertexAttribArray|vertexAttribPointer)\(\s*\d")
    assert [(f, m.group(0)) for f, text in users.items() for m in numbered.finditer(text)
            if not f.endswith("meshbench.py")] == []       # meshbench: its own one-attribute shader
    # each attribute enabled is at a location read from the shader: `name = attributeLocations(...)`
    # (or attribute_locations) in the same file, the call's argument starting with that name
    calls = [(f, m.group(1)) for f, text in users.items() if not f.endswith("meshbench.py")
             for m in re.finditer(r"(?:enableVertexAttribArray|vertexAttribPointer)\(\s*(\w+)", text, re.I)]
    read = [(f, name) for f, name in calls
            if re.search(rf"\b{name}\s*=\s*(?:attributeLocations|attribute_locations)\(", users[f])]
    assert calls and read == calls, sorted(set(calls) - set(read))


def test_one_bounding_sphere():
    """The bounding sphere (the bounding box's centre, the largest distance from it) is found in
    one function, math/bounds.js boundingSphere, which every user imports; one spelling, centre."""
    js = {f: t for f, t in texts().items() if f.endswith(".js")}
    box = re.compile(r"\[\s*-?Infinity\s*,\s*-?Infinity\s*,\s*-?Infinity\s*\]")
    assert sorted({f for f, t in js.items() if box.search(t)}) == ["web/js/math/bounds.js"]
    assert sorted(f for f, t in js.items() if re.search(r"function\s+boundingSphere\b", t)) == ["web/js/math/bounds.js"]
    assert [(f, m.group(0)) for f, t in js.items() for m in re.finditer(r"(?<![\"'])\bcenter\b(?![\"'])", t)] == []


def test_the_detectors_catch_a_copy():
    """The checks above can fail: each finds the copies that the project used to have."""
    old = ('LIGHT_TYPES = {"directional": 0, "point": 1, "spot": 2}\n'
           'const SHAPES = ["sphere", "plane", "cube", "torus", "teapot"];\n'
           "teapot: [1, 2, 4, 6, 8, 12, 16, 24, 32]\n#define MAX_LIGHTS 8\nif (u_probeOutput == 3) return\n")
    assert any(rx.search(old) for rx in literal_runs(LISTS["light_types"]))
    assert any(rx.search(old) for rx in literal_runs(LISTS["shapes"]))
    assert any(rx.search(old) for rx in literal_runs(LISTS["teapot details"]))
    assert re.search(r"#define\s+MAX_LIGHTS\s+\d", old) and re.search(r"u_probeOutput\s*==\s*\d", old)
    older = ('const APPLIES_TO = { position: ["point", "spot"], cutoff: ["spot"] };\n'
             'export const CLOSED_SHAPES = ["sphere", "cube", "torus"];\n    case "sphere": return 20 * n;\n'
             'details = {"sphere": [1, 3] if quick else [0, 1, 2, 3, 4, 5, 6]}\n')
    assert all(PARTS[name][0].search(older) for name in PARTS)
    assert any(rx.search(older) for rx in literal_runs(LISTS["sphere details"]))
    assert any(rx.search('for key in ("ambient", "diffuse", "specular", "shininess"):') for rx in literal_runs(LISTS["material preset keys"]))


def test_glsl_gets_the_contract_from_both_assemblers(browser):
    """The page's and the harness's shader assembly prepend the same generated block."""
    explorer_document(browser)        # one page for the tests that only import its modules
    page = browser.page.evaluate("async () => (await import('./js/scene/contract.js')).glslDefines()")
    assert page == glsl_defines()
    numbers = dict(d.split(" ", 1) for d in page)
    assert numbers["MAX_LIGHTS"] == str(CONTRACT["max_lights"])
    for kind, prefix in (("light_types", "LIGHT_"), ("specular_models", "SPECULAR_")):
        assert [numbers[prefix + v.upper().replace("-", "_")] for v in CONTRACT[kind]] == [str(i) for i in range(len(CONTRACT[kind]))]


def test_the_shape_builders_are_the_contracts_shapes():
    from reference.geometry import BUILDERS, CLOSED_SHAPES
    assert list(BUILDERS) == list(CONTRACT["shapes"])
    assert list(CLOSED_SHAPES) == CONTRACT["closed_shapes"]["shapes"]


def test_the_pages_shape_table_is_the_contracts_shapes(browser):
    """One table in mesh/shapes.js builds each shape and counts its triangles (no switch over
    the names): its shapes are the contract's, and its count is what it builds."""
    explorer_document(browser)        # one page for the tests that only import its modules
    page = browser.page.evaluate("""async () => {
        const g = await import('./js/mesh/shapes.js');
        const teapot = g.parseTeapot(await (await fetch('data/utah-teapot.txt')).text());
        return {shapes: Object.keys(g.SHAPES), closed: g.CLOSED_SHAPES,
                counts: Object.keys(g.SHAPES).map((shape) => [0, 1, 2].map((detail) =>
                    [g.triangleCount({shape, detail}, teapot), g.buildMesh({shape, detail}, teapot).faces.length / 3]))};
    }""")
    assert page["shapes"] == list(CONTRACT["shapes"]) and page["closed"] == CONTRACT["closed_shapes"]["shapes"]
    assert all(counted == built for shape in page["counts"] for counted, built in shape), page["counts"]


def test_every_pitfall_define_exists_in_the_shaders():
    shaders = "".join(p.read_text() for p in WEB.glob("shaders/*"))
    defines = set(itertools.chain.from_iterable(p["defines"] for p in CONTRACT["pitfalls"]))
    assert defines and all(f"PITFALL_{d.removeprefix('PITFALL_')}" in shaders for d in defines)
    assert set(re.findall(r"#ifn?def (PITFALL_\w+)", shaders)) == defines
