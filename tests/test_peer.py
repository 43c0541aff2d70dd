"""build.py bench --peer --quick: the peer benchmark (this page's renderer against three.js) runs
and writes complete, sane output: both sides drew the same-sized, lit picture of the same sphere.
No time is asserted."""
import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from reference.paths import ROOT
from reference.scene import parse_scene
from reference.tools.peer.scenes import LIGHTINGS, SIZES, SPHERE_DETAILS, points

ROW_KEYS = {"shape", "detail", "lighting", "lights", "size", "order", "load_average_1min", "triangles", "mesh",
            "here_ms", "three_ms", "ratio", "batches_ms", "frames_per_batch", "warmup_ms", "image", "three_side"}


@pytest.fixture(scope="module")
def peer(tmp_path_factory):
    out = tmp_path_factory.mktemp("peer")
    r = subprocess.run([sys.executable, str(ROOT / "build.py"), "bench", "--peer", "--quick", "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:] + r.stdout[-2000:]
    assert "Traceback" not in r.stderr
    return out, json.loads((out / "peer.json").read_text()), r.stdout


def test_every_point_is_a_valid_scene():
    full = points()
    # each sphere once; the teapot twice, three.js culling its back faces and drawing both sides
    assert len(full) == len(SIZES) * (len(SPHERE_DETAILS) + 2) * len(LIGHTINGS)
    teapots = [(p["size"], p["lighting"], p["three_side"]) for p in full if p["shape"] == "teapot"]
    assert sorted(teapots) == sorted((s, li, side) for s in SIZES for li in LIGHTINGS for side in ("front", "double"))
    for p in full:
        scene = parse_scene(p["scene"], f"peer {p['shape']} {p['lighting']}")
        assert scene["image"]["width"] == scene["image"]["height"] == p["size"]
        assert len(scene["lights"]) == int(p["lighting"].split()[0])
        assert {li["type"] for li in scene["lights"]} == {p["lighting"].split()[1]}


def test_peer_json_is_complete(peer):
    out, b, stdout = peer
    m = b["machine"]
    assert m["cpus"] >= 1 and m["chromium"] and m["webgl_renderer"] and m["three"] == "three.js 0.187.0"
    assert b["quick"] is True and len(b["points"]) == 1
    (row,) = b["points"]
    assert set(row) == ROW_KEYS, set(row) ^ ROW_KEYS
    assert row["shape"] == "sphere" and row["lights"] == 1
    assert row["triangles"]["here"] == 20 * 4 ** row["detail"] == row["triangles"]["three"]
    for side in ("here", "three"):
        assert len(row["batches_ms"][side]) == b["timing"]["batches"]
        assert all(t > 0 for t in row["batches_ms"][side]) and row["frames_per_batch"][side] >= b["timing"]["minFrames"]
        assert min(row["batches_ms"][side]) <= row[f"{side}_ms"] <= max(row["batches_ms"][side])
    assert row["ratio"] == pytest.approx(row["here_ms"] / row["three_ms"])
    assert sorted(row["order"]) == ["here", "three"]
    for what in ("first_frame", "first_frame_single_file", "control_to_pixels"):
        assert b[what]["runs_ms"] and all(t > 0 for t in b[what]["runs_ms"])
        assert min(b[what]["runs_ms"]) <= b[what]["median_ms"] <= max(b[what]["runs_ms"])
    ff = b["first_frame"]
    for phases in ff["phases_ms"]:      # the page's marks in order, each phase a wait of its own
        assert list(phases) == list(ff["phases_what"]) and all(t >= 0 for t in phases.values())
    for run, phases in zip(ff["runs_ms"], ff["phases_ms"]):
        assert sum(phases.values()) == pytest.approx(run)
    assert len(ff["second_tab_runs_ms"]) == len(ff["runs_ms"]) and all(t > 0 for t in ff["second_tab_runs_ms"])
    assert "ratio" in stdout and "time to first frame" in stdout and "second tab" in stdout


def test_both_sides_drew_the_same_lit_sphere(peer):
    out, b, _ = peer
    (row,) = b["points"]
    pictures = {}
    for side in ("here", "three"):
        img = row["image"][side]
        assert (img["width"], img["height"]) == (row["size"], row["size"])
        px = np.asarray(Image.open(out / f"peer-{side}.png"))        # the read-back pixels
        assert px.shape == (row["size"], row["size"], 4)
        covered = px[..., 3] > 0
        assert covered.sum() == img["covered_pixels"] and img["lit_pixels"] > 0.5 * img["covered_pixels"]
        pictures[side] = covered
    # the same camera and the same unit sphere: the same silhouette, to a few edge pixels
    here, three = pictures["here"], pictures["three"]
    assert here[row["size"] // 2, row["size"] // 2] and three[row["size"] // 2, row["size"] // 2]
    assert (here ^ three).sum() <= 0.03 * here.sum()


def test_peer_chart_is_written(peer):
    out, _, _ = peer
    png = out / "peer.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
