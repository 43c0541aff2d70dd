"""build.py as a user runs it: bad input gives one clear line and writes nothing."""
import ast
import json
import shutil
import socket
import subprocess
import sys
import time
import urllib.request

import numpy as np
import pytest

from helpers import run_here
from reference.paths import ROOT, SCENES

BUILD = [sys.executable, str(ROOT / "build.py")]


def run(*args, cwd=ROOT):
    return subprocess.run(BUILD + [str(a) for a in args], cwd=cwd, capture_output=True, text=True, timeout=600)


BAD = {
    "unknown-key": ({"lights": [{"colour": [1, 0, 0]}]}, "lights[0].colour: unknown key; allowed: type, position"),
    "wrong-type": ({"camera": {"fov_y": [45]}}, "camera.fov_y: [45] is not a number"),
    "negative-attenuation": ({"lights": [{"type": "point", "attenuation": [1, 0, -0.1]}]},
                             "lights[0].attenuation: [1, 0, -0.1] is out of range"),
    "cutoff": ({"lights": [{"type": "spot", "cutoff": 120}]},
               "lights[0].cutoff: 120 is out of range; allowed: a number in [0, 90], or exactly 180"),
    "zero-direction": ({"lights": [{"type": "spot", "direction": [0, 0, 0]}]},
                       "lights[0].direction: [0, 0, 0] has zero length"),
    "missing-mesh": ({"mesh": {"file": "nowhere.obj"}}, "nowhere.obj does not exist"),
    "unreadable-mesh": ({"mesh": {"file": "garbage.ply"}}, "garbage.ply: cannot read the mesh file"),
}


# In this process (build.main), but for two cases run as a user runs them, a process of their own.
AS_PROCESS = {("unknown-key", "reference"), ("unreadable-mesh", "app")}


@pytest.mark.parametrize("case", BAD)
@pytest.mark.parametrize("engine", ["reference", "app"])
def test_bad_scene_one_line_no_traceback_nothing_written(tmp_path, capsys, case, engine):
    raw, message = BAD[case]
    (tmp_path / "garbage.ply").write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 99\nend_header\n\x01")
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps(raw))
    out = tmp_path / "out.png"
    args = ("render", scene, "--engine", engine, "--out", out)
    r = run(*args) if (case, engine) in AS_PROCESS else run_here(capsys, *args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and "Traceback" not in r.stdout
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert str(scene) in lines[0] or "mesh" in lines[0]
    assert message in lines[0], lines[0]
    assert not out.exists()


@pytest.mark.gl
def test_render_writes_the_image(tmp_path, capsys):
    out = tmp_path / "o.png"
    r = run_here(capsys, "render", SCENES / "shininess-10.json", "--engine", "reference", "--out", out)
    assert r.returncode == 0, r.stderr
    assert f"wrote {out}" in r.stdout
    from reference.tools.images import read_png
    assert (read_png(out) == read_png(SCENES / "shininess-10.png")).all()


@pytest.mark.gl
def test_goldens_are_current():
    """The committed goldens are what the reference draws now (else: build.py goldens)."""
    r = run("goldens", "--check")
    print(r.stdout)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "goldens current" in r.stdout


@pytest.mark.gl
def test_goldens_check_finds_a_stale_golden_and_a_failed_run_keeps_the_old_ones(tmp_path):
    for name in ("shininess-5", "light-point"):
        for suffix in (".json", ".png", ".mask.png"):
            shutil.copy(SCENES / f"{name}{suffix}", tmp_path / f"{name}{suffix}")
    stale = tmp_path / "light-point.png"
    from reference.tools.images import read_png, write_png
    img = read_png(stale)
    img[100, 100] = 255 - img[100, 100]
    write_png(stale, img)
    before = stale.read_bytes()
    r = run("goldens", "--check", tmp_path / "shininess-5.json", tmp_path / "light-point.json")
    assert r.returncode == 1
    assert "light-point: changed: 1 pixels" in r.stdout and "shininess-5: unchanged" in r.stdout
    assert stale.read_bytes() == before                      # --check writes nothing
    # a run that fails on one scene writes none of them
    (tmp_path / "broken.json").write_text('{"lights": [{"cutoff": 200}]}')
    r = run("goldens", tmp_path / "light-point.json", tmp_path / "broken.json")
    assert r.returncode == 2 and "broken.json: lights[0].cutoff: 200 is out of range" in r.stderr
    assert stale.read_bytes() == before
    assert not list(tmp_path.glob(".*.tmp"))


def test_server_module_needs_only_the_standard_library():
    # `serve` imports reference.tools.server, and with it both packages' __init__
    for module in ("reference/tools/server.py", "reference/tools/__init__.py", "reference/__init__.py"):
        tree = ast.parse((ROOT / module).read_text())
        imported = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        imported |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 0}
        assert imported <= set(sys.stdlib_module_names), (module, imported - set(sys.stdlib_module_names))
    paths = ast.parse((ROOT / "reference" / "paths.py").read_text())
    assert all(a.name in sys.stdlib_module_names for n in ast.walk(paths) if isinstance(n, ast.Import) for a in n.names)


def test_serve_serves_the_page_and_the_scenes():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    # the system's Python with no site packages: serve must need nothing installed
    proc = subprocess.Popen(["python3", "-S", str(ROOT / "build.py"), "serve", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        base = f"http://127.0.0.1:{port}/"
        for _ in range(100):
            try:
                urllib.request.urlopen(base, timeout=1)
                break
            except OSError:
                time.sleep(0.1)
        page = urllib.request.urlopen(base + "index.html").read().decode()
        assert '<canvas id="view"' in page
        assert "vec3 shade(" in urllib.request.urlopen(base + "shaders/lighting.glsl").read().decode()
        assert json.loads(urllib.request.urlopen(base + "scenes/all-terms.json").read())["lights"]
        with pytest.raises(urllib.error.HTTPError):
            urllib.request.urlopen(base + "scenes/../../build.py")
    finally:
        proc.terminate()
        proc.wait(10)


@pytest.mark.browser
def test_render_in_the_browser_draws_a_scene_with_a_mesh_file(tmp_path):
    """--engine browser on a scene naming a mesh file beside it: the page fetches it and draws
    what the golden shows, within the browser's tolerance."""
    from reference.tools.compare import compare, golden_paths
    from reference.tools.images import read_png
    from reference.tolerance import TOL
    scene = SCENES / "mesh-torus-obj.json"
    out = tmp_path / "o.png"
    r = run("render", scene, "--engine", "browser", "--out", out)
    assert r.returncode == 0, r.stderr
    golden, mask = (read_png(p) for p in golden_paths(scene))
    drawn = read_png(out)
    # The PNG has no coverage (alpha): its colours are held to the golden's on the compared pixels.
    fig = compare(np.dstack([drawn, np.full(drawn.shape[:2], 255, np.uint8)]), golden, mask)
    assert fig["max_error"] <= TOL.max_steps and fig["share_within"] >= TOL.min_share_within, fig


def test_the_server_is_quiet_about_a_client_that_hangs_up_and_only_that(capsys):
    """A browser closed while its preloads download resets the connection: normal, not an error
    (the peer benchmark's test read the printed traceback as a failure)."""
    from reference.tools.server import BackgroundServer
    background = BackgroundServer()
    try:
        for error, printed in ((ConnectionResetError(), False), (BrokenPipeError(), False), (ValueError("bad"), True)):
            try:
                raise error
            except Exception:
                background.server.handle_error(None, ("127.0.0.1", 1))
            assert ("Traceback" in capsys.readouterr().err) == printed, error
    finally:
        background.server.server_close()
