"""How reference/ is built: the float64 reference at the top, the harnesses and tools in
reference/tools/; no import cycle, no private name taken from another module, one atomic-write
helper, one HTML page builder; the README under 20 KB and no set-up output committed."""
import ast
import re

import pytest

from helpers import assert_no_cycle
from reference.paths import ROOT

PACKAGE = ROOT / "reference"
MODULES = sorted(PACKAGE.rglob("*.py"))


def module_name(path):
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path):
    """(imported module, [names]) of every import of reference's own modules in the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module_name(path) if path.name == "__init__.py" else module_name(path).rsplit(".", 1)[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "reference":
                continue
            names = [a.name for a in node.names]
            if node.module is None:       # from . import lighting: each name is a module
                out += [(f"{target}.{n}", []) for n in names]
            else:
                out.append((target, names))
        elif isinstance(node, ast.Import):
            out += [(a.name, []) for a in node.names if a.name.split(".")[0] == "reference"]
    return out


GRAPH = {module_name(p): imports(p) for p in MODULES}


def test_there_is_no_import_cycle():
    known = set(GRAPH)
    assert_no_cycle({m: {t for t, _ in deps if t in known and t != m} for m, deps in GRAPH.items()})


def test_no_private_name_crosses_a_module():
    crossing = [(m, t, n) for m, deps in GRAPH.items() for t, names in deps for n in names
                if n.startswith("_") and t != m]
    assert crossing == []


def test_the_reference_does_not_import_its_tools():
    top = {m: deps for m, deps in GRAPH.items() if not m.startswith("reference.tools")}
    assert top and all(not t.startswith("reference.tools") for deps in top.values() for t, _ in deps)


@pytest.mark.parametrize("pattern, owner", [(r"os\.replace\(|\.rename\(|mkstemp\(", "reference/tools/files.py"),
                                            (r"<!doctype html", "reference/tools/report.py")])
def test_one_helper_for_atomic_writes_and_one_html_builder(pattern, owner):
    where = [str(p.relative_to(ROOT)) for p in MODULES if re.search(pattern, p.read_text(encoding="utf-8"), re.I)]
    assert where == [owner]


def test_the_readme_stays_the_users_guide_under_20_kb():
    """Issue 16: the README is the user's guide, under 20 KB; the method, the benchmark and the
    design live in docs/, and every docs/ page the README links exists."""
    readme = (ROOT / "README.md").read_bytes()
    assert len(readme) < 20_000, f"README.md is {len(readme)} bytes"
    for target in re.findall(r"\]\((docs/[^)#]+)", readme.decode("utf-8")):
        assert (ROOT / target).is_file(), target


def test_no_set_up_output_is_tracked():
    """What the test command makes on a machine (.venv, .cache, output) is never committed: a
    committed link to one machine's .venv once made a clean clone use that machine's packages."""
    import subprocess
    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    made = {".venv", ".cache", "output", ".gl", ".whl"}
    assert not [p for p in tracked if p.split("/")[0] in made]
