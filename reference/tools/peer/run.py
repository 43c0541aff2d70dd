"""Drive headless Chromium through the peer benchmark and write peer.json and peer.png.

Every point is drawn by both sides, each in a fresh page load, the order alternating from point
to point (here, three; three, here; ...) so that neither side always runs first. Each figure is
the median of `batches` batches; a batch is up to `frames` frames, every frame synchronised by
reading one pixel back (gl.finish returns before Chromium's GPU process has drawn).
"""
import base64
import json
import os
import platform
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from ..browser import CHROMIUM, CHROMIUM_ARGS
from ..files import log_write
from ..images import write_png
from .scenes import points
from .server import PeerServer

FULL = {"batches": 5, "frames": 20, "warmup": 3, "minFrames": 3, "budgetMs": 3000}
QUICK = {"batches": 2, "frames": 3, "warmup": 1, "minFrames": 2, "budgetMs": 500}
SIDES = ("here", "three")


class PeerError(RuntimeError):
    pass


def image_stats(img):
    """img {width, height, base64}: (h, w, 4) uint8 row 0 at the top, and its summary."""
    data = np.frombuffer(base64.b64decode(img["base64"]), np.uint8)
    rgba = data.reshape(img["height"], img["width"], 4)[::-1].copy()
    covered = rgba[..., 3] > 0
    lit = covered & (rgba[..., :3].max(-1) > 8)
    return rgba, {"width": img["width"], "height": img["height"], "covered_pixels": int(covered.sum()),
                  "lit_pixels": int(lit.sum()), "max_value": int(rgba[..., :3].max()),
                  "mean_lit": float(rgba[..., :3][lit].mean()) if lit.any() else 0.0}


class Session:
    """Chromium with the peer server; `side(name, spec)` loads a fresh page and runs one point."""

    def __init__(self, three_build):
        self.three_build = three_build
        self.errors = []

    def __enter__(self):
        from playwright.sync_api import sync_playwright
        self._server = PeerServer(self.three_build)
        self.url = self._server.__enter__()
        self._pw = sync_playwright().start()
        self.browser = self._pw.chromium.launch(executable_path=shutil.which("chromium") or CHROMIUM, args=CHROMIUM_ARGS)
        self.context = self.browser.new_context(viewport={"width": 1280, "height": 720})
        return self

    def __exit__(self, *exc):
        self.browser.close()
        self._pw.stop()
        self._server.__exit__(*exc)

    def side(self, name, spec, call="run"):
        page = self.context.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: m.type == "error" and errors.append(m.text))
        try:
            page.goto(f"{self.url}peer/bench.html?side={name}")
            page.wait_for_function("window.peer && window.peer.ready", timeout=60000)
            return page.evaluate(f"spec => window.peer.{call}(spec)", spec)
        except Exception as e:   # a page's error, told with the page's own messages
            raise PeerError(f"{name} side of {spec['scene']['mesh']}: {e}; page errors: {errors}") from None
        finally:
            page.close()

    def in_turn(self, spec):
        """Several renderers on one page, batches in turn (levers.py)."""
        return self.side("levers", spec, call="runInTurn")


def measure_point(session, point, timing, index, variants=(), image=True):
    """Both sides of one point; returns the JSON row and the two pictures."""
    order = SIDES if index % 2 == 0 else SIDES[::-1]
    got, pictures = {}, {}
    load = os.getloadavg()[0]
    for name in order:
        spec = {"scene": point["scene"], "timing": timing, "image": image,
                "variants": list(variants) if name == "here" else ([point["three_side"]] if point.get("three_side") == "double" else [])}
        r = session.side(name, spec)
        if image:
            pictures[name], r["image"] = image_stats(r["image"])
        got[name] = r
    here, three = got["here"], got["three"]
    row = {"shape": point["shape"], "detail": point["detail"], "lighting": point["lighting"],
           "three_side": point.get("three_side", "front"),
           "lights": len(point["scene"]["lights"]), "size": point["size"], "order": list(order),
           "load_average_1min": [load, os.getloadavg()[0]],
           "triangles": {"here": here["triangles"], "three": three["triangles"]},
           "mesh": {"here": here["mesh"], "three": three["mesh"]},
           "here_ms": here["median_ms"], "three_ms": three["median_ms"],
           "ratio": here["median_ms"] / three["median_ms"],
           "batches_ms": {"here": here["batch_ms"], "three": three["batch_ms"]},
           "frames_per_batch": {"here": here["frames_per_batch"], "three": three["frames_per_batch"]},
           "warmup_ms": {"here": here["warmup_ms"], "three": three["warmup_ms"]},
           "image": {"here": here["image"], "three": three["image"]}}
    return row, pictures, got


def shape_label(r):
    """The table's shape: the teapot with three.js drawing both sides named so (scenes.points)."""
    return r["shape"] + (" (three.js both sides)" if r.get("three_side") == "double" else "")


def print_header():
    print(f"{'size':>5} {'shape':>7} {'tri (three / here)':>20} {'lights':>8} {'three.js ms':>12} {'here ms':>9} {'ratio':>6}")


def print_row(r):
    tri = f"{r['triangles']['three']:,} / {r['triangles']['here']:,}"
    print(f"{r['size']:>5} {shape_label(r):>7} {tri:>20} {r['lighting']:>8} {r['three_ms']:>12.2f} {r['here_ms']:>9.2f} {r['ratio']:>6.2f}",
          flush=True)


def markdown(results):
    """The ratio table for the README, the machine and browser named."""
    m = results["machine"]
    lines = [f"Measured on {m['cpus']} CPUs ({m['platform']}), Chromium {m['chromium']} headless, "
             f"{m['webgl_renderer']}; {m['three']} MeshPhongMaterial against this page's renderer; "
             f"median of {results['timing']['batches']} batches of up to {results['timing']['frames']} pixel-synchronised frames."]
    loads = [x for r in results["points"] for x in r.get("load_average_1min", [])]
    if loads:
        lines[0] += (f" Load average (1 min) on this shared machine during the points: {min(loads):.1f} to {max(loads):.1f}"
                     f" for {m['cpus']} CPUs (other work slows both sides; the sides alternate).")
    lines.append("")
    for size in sorted({r["size"] for r in results["points"]}):
        lines += [f"**{size}x{size}**", "", "| shape | triangles (three.js / here) | lights | three.js ms | this page ms | ratio |",
                  "|---|---|---|---|---|---|"]
        for r in (r for r in results["points"] if r["size"] == size):
            lines.append(f"| {shape_label(r)} | {r['triangles']['three']:,} / {r['triangles']['here']:,} | {r['lighting']} | "
                         f"{r['three_ms']:.2f} | {r['here_ms']:.2f} | {r['ratio']:.2f} |")
        lines.append("")
    for what, label in (("first_frame", "time to first frame"), ("first_frame_single_file", "time to first frame, the single file"),
                        ("control_to_pixels", "control to pixels")):
        if what in results:
            lines.append(f"- {label}: median {results[what]['median_ms']:.0f} ms "
                         f"(runs: {', '.join(f'{t:.0f}' for t in results[what]['runs_ms'])}); {results[what]['what']}")
    if "phases_median_ms" in results.get("first_frame", {}):
        ff = results["first_frame"]
        lines.append("- its phases (medians, each from the one before): " + "; ".join(
            f"{ff['phases_what'][k]} {v:.0f} ms" for k, v in ff["phases_median_ms"].items()))
        lines.append(f"- the page again in a second tab of that browser (its GPU process has made a WebGL2 context before): "
                     f"median {ff['second_tab_median_ms']:.0f} ms (runs: {', '.join(f'{t:.0f}' for t in ff['second_tab_runs_ms'])}); "
                     + "; ".join(f"{ff['phases_what'][k]} {v:.0f} ms" for k, v in ff["second_tab_phases_median_ms"].items()))
    return "\n".join(lines) + "\n"


def machine(session, sample):
    return {"cpus": os.cpu_count(), "load_average": os.getloadavg(), "platform": platform.platform(), "python": sys.version.split()[0],
            "chromium": session.browser.version, "chromium_args": CHROMIUM_ARGS,
            "webgl_renderer": sample["renderer"], "user_agent": sample["userAgent"],
            "three": sample.get("three_version")}


def peer_command(quick, out_folder, three_build, three_version, variants=(), startup=True):
    """The whole benchmark; writes peer.json and peer.png into out_folder; returns the results."""
    from .chart import chart
    from .startup import control_to_pixels, first_frame, first_frame_single_file
    folder = Path(out_folder)
    folder.mkdir(parents=True, exist_ok=True)
    timing = QUICK if quick else FULL
    pts = points(quick)
    rows = []
    t0 = time.time()
    print_header()
    with Session(three_build) as session:
        for i, point in enumerate(pts):
            row, pictures, got = measure_point(session, point, timing, i, variants)
            rows.append(row)
            if quick:
                for name, px in pictures.items():
                    write_png(folder / f"peer-{name}.png", px)
                    log_write(folder / f"peer-{name}.png")
            print_row(row)
        sample = got["here"]
        info = machine(session, {**sample, "three_version": three_version})
    results = {"machine": info, "quick": quick, "timing": timing, "variants": list(variants),
               "method": "each figure the median of the batches; a batch's figure the mean frame time of its frames, "
                         "each frame synchronised by reading one pixel back; sides in fresh page loads, order alternating",
               "points": rows}
    if startup:
        runs = 2 if quick else 5
        results["first_frame"] = first_frame(three_build, runs)
        results["control_to_pixels"] = control_to_pixels(three_build, 2 if quick else 7)
        from ..bundle import bundle_command
        from ...paths import OUTPUT
        single = results["first_frame_single_file"] = first_frame_single_file(bundle_command(OUTPUT / "lighting-explorer.html"), runs)
        print(f"time to first frame, the single file from file://: median {single['median_ms']:.0f} ms of {runs} cold starts", flush=True)
        ff = results["first_frame"]
        print(f"time to first frame: median {ff['median_ms']:.0f} ms of {runs} cold starts ("
              + ", ".join(f"{ff['phases_what'][k]} {v:.0f}" for k, v in ff["phases_median_ms"].items())
              + f"), {ff['second_tab_median_ms']:.0f} ms in a second tab; "
              f"control to pixels: median {results['control_to_pixels']['median_ms']:.0f} ms", flush=True)
    results["elapsed_s"] = time.time() - t0
    out = folder / "peer.json"
    out.write_text(json.dumps(results, indent=1))
    log_write(out)
    md = folder / "peer.md"
    md.write_text(markdown(results))
    log_write(md)
    png = chart(results, folder / "peer.png")
    log_write(png)
    return results
