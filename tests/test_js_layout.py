"""How the page's code (web/js/) is built: folders that say what the code is about, no import
cycle, and the drawing and the maths never reaching the interface.

    core/    plain values and the error classes (imports nothing)
    math/    vectors, matrices, bounding spheres
    scene/   the contract, the scene and its validation, the URL state, import and export, history
    mesh/    the built-in shapes, mesh files, their parsers and worker
    gl/      WebGL2: renderer, programs, shader sources, uniforms, culling, frame time
    view/    what the canvas shows: views, the frame, overlays, orbit, drag, snapshot, animation
    panels/  the side panels: probe, diagram, equation, plots, speed
    ui/      controls, toolbar, keys, drawer, status line, messages, words
    lesson/  the lesson and the pitfalls
    exercises/  the student's exercises: match the target, compute the pixel, write the shader
and at the top main.js (the start), store.js (the one state) and testhook.js (the one test hook).
"""
import posixpath
import re

import pytest

from helpers import assert_no_cycle
from reference.paths import WEB

JS = WEB / "js"
IMPORT = re.compile(r'^\s*(?:import|export)\s[^;]*?from\s+"(\.\.?/[^"]+)"|^\s*import\s+"(\.\.?/[^"]+)"', re.M)
FOLDERS = {"core", "math", "scene", "mesh", "gl", "view", "panels", "ui", "lesson", "exercises"}
TOP = {"main.js", "store.js", "testhook.js"}
# What each low folder may import (itself included): the drawing and the maths never the interface.
MAY_IMPORT = {"core": {"core"}, "math": {"core", "math"}, "gl": {"core", "math", "gl", "scene/contract.js"}}


def modules():
    return sorted(p.relative_to(JS).as_posix() for p in JS.rglob("*.js"))


def imports(name):
    here = posixpath.dirname(name)
    return [posixpath.normpath(posixpath.join(here, m.group(1) or m.group(2)))
            for m in IMPORT.finditer((JS / name).read_text(encoding="utf-8"))]


GRAPH = {m: imports(m) for m in modules()}


def folder(name):
    return name.split("/")[0] if "/" in name else None


def test_every_module_is_in_a_folder_of_its_kind_or_at_the_top():
    stray = [m for m in GRAPH if folder(m) not in FOLDERS and m not in TOP]
    assert stray == []
    assert all(re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*\.js", posixpath.basename(m)) for m in GRAPH), \
        "one naming style: lower-case words joined by hyphens"


def test_every_import_names_a_module_that_exists():
    missing = [(m, t) for m, deps in GRAPH.items() for t in deps if t not in GRAPH]
    assert missing == []


def test_there_is_no_import_cycle():
    assert_no_cycle({m: set(deps) for m, deps in GRAPH.items()})


def reach(m):
    seen, todo = set(), [m]
    while todo:
        n = todo.pop()
        for t in GRAPH.get(n, []):
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


@pytest.mark.parametrize("low", sorted(MAY_IMPORT))
def test_the_drawing_and_the_maths_never_reach_the_interface(low):
    allowed = MAY_IMPORT[low]
    wrong = sorted((m, t) for m in GRAPH if folder(m) == low for t in reach(m)
                   if folder(t) not in allowed and t not in allowed)
    assert wrong == []


def test_the_benchmark_pages_import_modules_that_exist():
    """The peer benchmark's pages (reference/tools/peer/pages/) draw with the page's own modules,
    served at /js/: a module moved or renamed must not leave them pointing at nothing."""
    from reference.paths import ROOT
    pages = sorted((ROOT / "reference" / "tools" / "peer" / "pages").glob("*.js"))
    named = [(p.name, m.group(1)) for p in pages
             for m in re.finditer(r'from\s+"/js/([^"]+)"', p.read_text(encoding="utf-8"))]
    assert named and [(p, m) for p, m in named if m not in GRAPH] == []


def test_one_way_to_copy_a_value():
    """Deep copies are core/values.js's clone, not structuredClone or a JSON round trip typed again."""
    copies = [m for m in GRAPH if m != "core/values.js"
              and re.search(r"structuredClone\(|JSON\.parse\(JSON\.stringify\(", (JS / m).read_text(encoding="utf-8"))]
    assert copies == []
