"""build.py bench --quick: its output is complete and well formed (never a time asserted)."""
import hashlib
import json
import subprocess
import sys
import time

import pytest

from helpers import explorer_document
from reference.contract import CONTRACT
from reference.paths import OUTPUT, ROOT, WEB
from reference.tools.bench import choose, pareto
from reference.tools.commands import bench_folder

STUDIES = {"diffuse-sphere", "diffuse-cube", "shiny-sphere", "narrow-spot-plane", "teapot"}
POINT_KEYS = {"shading", "specular_model", "detail", "vertices", "triangles", "frame_ms", "frame_ms_spread",
              "gpu_ms", "max_error", "rmse", "share_within", "flip", "finite", "meets"}
PUBLISHED = WEB / "bench"


def published():
    """{path: sha256} of the committed results in web/bench/."""
    return {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(PUBLISHED.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def bench():
    """build.py bench --quick as the test suite runs it: no --out."""
    before, started = published(), time.time()
    r = subprocess.run([sys.executable, str(ROOT / "build.py"), "bench", "--quick"],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    assert published() == before and before, "bench --quick changed the committed web/bench/"
    out = OUTPUT / "bench"
    assert (out / "bench.json").stat().st_mtime >= started - 1
    assert f"wrote {out / 'bench.json'}" in r.stdout
    return out, json.loads((out / "bench.json").read_text()), r.stdout


def test_bench_writes_where_it_is_told():
    assert bench_folder(quick=True) == OUTPUT / "bench"           # the test suite's: never web/bench/
    assert bench_folder(quick=False) == WEB / "bench"             # a full run publishes
    assert bench_folder(quick=True, out="elsewhere") == bench_folder(quick=False, out="elsewhere")


@pytest.mark.gl
def test_bench_json_is_complete(bench):
    out, b, stdout = bench
    assert b["machine"]["renderer"] and b["machine"]["quick"] is True
    assert set(b["studies"]) == STUDIES
    for name, st in b["studies"].items():
        assert len(st["points"]) >= 8
        methods = {(p["shading"], p["specular_model"]) for p in st["points"]}
        assert methods == {(s, m) for s in CONTRACT["shading_methods"] for m in ("phong", "blinn-phong")}
        for p in st["points"]:
            assert set(p) == POINT_KEYS, set(p) ^ POINT_KEYS
            assert p["frame_ms"] > 0 and p["triangles"] > 0 and p["vertices"] > 0
            assert 0 <= p["max_error"] <= 255 and p["rmse"] >= 0 and 0 <= p["share_within"] <= 1 and 0 <= p["flip"] <= 1
            assert p["finite"] and p["meets"] == (p["max_error"] <= 1)
        assert st["pareto"] and all(0 <= i < len(st["points"]) for i in st["pareto"])
        flat = [p for p in st["points"] if p["shading"] == "flat"]
        assert all(p["vertices"] == 3 * p["triangles"] for p in flat)        # no vertex shared
        assert isinstance(st["auto_why"], str) and st["auto_why"]
        if st["auto"] is not None:
            assert st["auto"]["meets"] and 0 < st["auto_cost_vs_finest_fragment"]
        assert f"{name}: auto = " in stdout
    # A cube under a directional light with no specular term: one colour per face is the truth,
    # so flat shading meets 1/255 on the coarsest cube; on the shiny sphere it never does.
    # (Which flat point is reported is the fastest that meets it: a timing, which a busy machine
    # reorders, so the accuracy is asserted on the coarsest point itself.)
    cube = b["studies"]["diffuse-cube"]
    coarsest = min(p["detail"] for p in cube["points"])
    assert all(p["meets"] for p in cube["points"] if p["shading"] == "flat" and p["detail"] == coarsest)
    flat_meeting = [p for p in cube["points"] if p["shading"] == "flat" and p["meets"]]
    assert cube["flat_meets"] is not None and cube["flat_meets"] == min(flat_meeting, key=lambda p: p["frame_ms"])
    assert b["studies"]["shiny-sphere"]["flat_meets"] is None
    sc = b["scaling"]
    assert {p["shading"] for p in sc["triangles"]} == set(CONTRACT["shading_methods"]) and len(sc["pixels"]) >= 4
    assert set(sc["crossover_triangles_by_size"]) == {str(s) for s in sc["triangle_sizes"]}
    for row in b["specialization"]:
        for shading in CONTRACT["shading_methods"]:
            assert row[shading]["general_ms"] > 0 and row[shading]["specialized_ms"] > 0
            assert row[shading]["same_picture"]             # specializing changes no pixel
    assert len(b["stability"]) == 12
    # the frame-time readout against a synchronised measurement: recorded, both sides measured
    ft = b["frame_time_readout"]
    assert ft["method"] in ("gpu", "sync") and ft["tolerance"] == 0.25
    assert len(ft["readouts_ms"]) == len(ft["synchronised_runs_ms"]) == 7 and ft["readout_ms"] > 0 and ft["synchronised_ms"] > 0
    assert ft["within"] == (abs(ft["readout_ms"] - ft["synchronised_ms"]) <= 0.25 * ft["synchronised_ms"])
    assert "frame-time readout (" in stdout
    # frames while something moves: the orbit at 1280x720 with adaptive resolution on and off, both drawn
    mo = b["motion"]["sizes"]["1280x720"]["orbit"]
    assert mo["on"]["frames"] > 1 and mo["off"]["frames"] > 1 and mo["off"]["reduced"] == []
    assert len(b["motion"]["machine_load_before"]) == 3 and "1280x720 orbit: adaptive" in stdout


@pytest.mark.gl
def test_bench_charts_are_written(bench):
    out, b, _ = bench
    for name in list(STUDIES) + ["scaling"]:
        png = out / f"{name}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
    assert (out / "stability" / "index.html").stat().st_size > 2000


def point(shading, detail, ms, err):
    return {"shading": shading, "specular_model": "blinn-phong", "detail": detail, "frame_ms": ms,
            "max_error": err, "rmse": err / 2, "meets": err <= 1}


def test_auto_chooses_the_cheapest_within_tolerance_and_says_why():
    pts = [point("vertex", 2, 0.2, 30), point("vertex", 6, 0.9, 1), point("fragment", 3, 0.4, 1),
           point("fragment", 1, 0.3, 5)]
    best, why = choose(pts)
    assert best["shading"] == "fragment" and best["detail"] == 3
    assert why == ("fragment blinn-phong at detail 3: 0.40 ms; vertex would need detail 6: 0.90 ms; "
                   "flat shading meets it at no measured detail")
    assert choose([point("vertex", 1, 0.1, 9)])[0] is None
    assert [pts[i]["detail"] for i in pareto(pts)] == [2, 1, 3]


def test_auto_takes_the_least_model_among_equal_costs():
    """Flat and fragment shading both exact, flat's time within fragment's spread: flat; a flat
    point clearly slower than the cheapest is not taken."""
    tied = [{**point("fragment", 0, 0.30, 0), "frame_ms_spread": [0.28, 0.33]}, point("flat", 0, 0.32, 0),
            point("vertex", 0, 0.31, 1), point("flat", 1, 0.50, 0)]
    best, why = choose(tied)
    assert (best["shading"], best["detail"]) == ("flat", 0)
    assert why.startswith("flat blinn-phong at detail 0: 0.32 ms (the least model among those as fast as "
                          "fragment blinn-phong at detail 0, 0.30 ms)")
    slow = [{**point("fragment", 0, 0.30, 0), "frame_ms_spread": [0.28, 0.31]}, point("flat", 0, 0.32, 0)]
    assert choose(slow)[0]["shading"] == "fragment"


def test_page_auto_agrees_with_python(browser):
    """web/js/panels/speed-measure.js chooses as reference/bench.py does, on the same numbers."""
    pts = [point("vertex", 2, 0.2, 30), point("vertex", 6, 0.9, 1), point("fragment", 3, 0.4, 1)]
    explorer_document(browser)        # one page for the tests that only import its modules
    got = browser.page.evaluate("async (pts) => (await import('./js/panels/speed-measure.js')).choose(pts)", pts)
    assert got["best"]["detail"] == 3
    assert got["why"] == choose(pts)[1].replace("fragment blinn-phong", "fragment")
    tied = [{**point("fragment", 0, 0.30, 0), "frame_ms_spread": [0.28, 0.33]}, point("flat", 0, 0.32, 0)]
    got = browser.page.evaluate("async (pts) => (await import('./js/panels/speed-measure.js')).choose(pts)", tied)
    assert got["why"] == choose(tied)[1].replace(" blinn-phong", "")
