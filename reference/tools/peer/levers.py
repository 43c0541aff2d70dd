"""Diagnosis for the people who will speed the renderer up (not part of build.py): each lever of
issue 9 measured on the benchmark's patched copy of the page's renderer (pages/variants.js),
against the unpatched renderer and three.js in the same page, each on its own canvas, their
batches taken in turn (the machine is shared: load changes fall on all alike), with its picture
held to the unpatched one.

    .venv/bin/python -m reference.tools.peer.levers [--quick] [--out DIR] [--variant cull+ulocs ...]
"""
import argparse
import json
from pathlib import Path

import numpy as np

from ...paths import OUTPUT, ROOT
from ..files import log_write
from .run import FULL, QUICK, Session, image_stats
from .scenes import scene

DEFAULT_VARIANTS = ["none", "nocull", "loop", "prepass", "nocull+prepass", "ulocs"]
POINTS = [("sphere", 3, "1 point"), ("sphere", 3, "8 point"), ("sphere", 7, "1 point"), ("teapot", 8, "8 point")]


def three_cache():
    package = ROOT / ".cache" / "peer" / "node_modules" / "three"
    if not (package / "package.json").exists():
        raise SystemExit("three.js is not installed: run python3 build.py bench --peer --quick once first")
    return package / "build"


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m reference.tools.peer.levers", description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--variant", action="append", help="a '+'-joined set of: nocull, loop, cull, prepass, ulocs; none: an unchanged control")
    p.add_argument("--out", default=str(OUTPUT / "peer-levers"))
    args = p.parse_args(argv)
    timing = QUICK if args.quick else FULL
    variants = args.variant or DEFAULT_VARIANTS
    rows = []
    with Session(three_cache()) as session:
        for shape, detail, lighting in POINTS[:1] if args.quick else POINTS:
            sc = scene(shape, detail, lighting, 96 if args.quick else args.size)
            canvases = [{"side": "here", "variants": []}, {"side": "three"}] + \
                       [{"side": "here", "variants": v.split("+")} for v in variants]
            got = session.in_turn({"scene": sc, "timing": timing, "canvases": canvases})
            base, three = got[0], got[1]
            base_px, _ = image_stats(base["image"])
            row = {"shape": shape, "detail": detail, "lighting": lighting, "size": sc["image"]["width"],
                   "triangles": base["triangles"], "here_ms": base["median_ms"], "three_ms": three["median_ms"],
                   "batch_ms": {"here": base["batch_ms"], "three": three["batch_ms"]}, "variants": {}}
            print(f"{shape} {detail} {lighting} {row['size']}px: here {base['median_ms']:.2f} ms, three.js {three['median_ms']:.2f} ms",
                  flush=True)
            for v, r in zip(variants, got[2:]):
                px, _ = image_stats(r["image"])
                diff = np.abs(px.astype(int) - base_px.astype(int))
                row["variants"][v] = {"ms": r["median_ms"], "batch_ms": r["batch_ms"], "vs_base": r["median_ms"] / base["median_ms"],
                                      "ratio_to_three": r["median_ms"] / three["median_ms"],
                                      "same_pixels": bool(diff.max() == 0), "max_diff": int(diff.max()),
                                      "pixels_differing": int((diff.max(-1) > 0).sum())}
                x = row["variants"][v]
                print(f"    {v:>22}: {x['ms']:8.2f} ms  x{x['vs_base']:.2f} of the page's, ratio to three.js {x['ratio_to_three']:.2f}, "
                      f"same pixels: {x['same_pixels']} (max diff {x['max_diff']}, {x['pixels_differing']} px)", flush=True)
            rows.append(row)
        info = {"chromium": session.browser.version, "webgl_renderer": base["renderer"]}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "levers.json").write_text(json.dumps({"machine": info, "timing": timing, "points": rows}, indent=1))
    log_write(out / "levers.json")


if __name__ == "__main__":
    main()
