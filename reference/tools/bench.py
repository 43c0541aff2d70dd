"""Speed against accuracy (build.py bench).

For each study scene (tests/studies/*.json): every method (fragment, vertex or flat shading,
Phong or Blinn-Phong) at every mesh detail is drawn by the app's own shaders in the EGL harness, timed, and
its picture held to the `truth` engine (reference/truth.py): max error in 8-bit steps, RMSE, share
of pixels within 1/255, and NVIDIA's FLIP. Then: how frame time grows with triangles and with
pixels, what the specialized shader saves, which method and detail is the cheapest that meets the
tolerance ("auto"). reference/tools/commands.py (bench_command) adds the stability suite's
figures and writes bench.json and the charts (reference/tools/charts.py).

Frame times are wall times of clear + draw + glFinish, the median of many frames after a warm-up;
GL_TIME_ELAPSED is kept beside them where the driver has timer queries (llvmpipe's measures only
the command submission, not its deferred rasterization: the wall time is the figure to read).
"""
import os
import platform
import time

import numpy as np

from ..contract import SHADING_METHODS, SHAPES
from ..geometry import build_mesh
from ..paths import ROOT
from ..scene import load_scene
from ..transforms import shader_defines
from ..truth import truth
from ..visibility import renderer_info
from .compare import errors
from .progress import Progress

STUDIES = ROOT / "tests" / "studies"
METHODS = [(s, m) for s in SHADING_METHODS for m in ("phong", "blinn-phong")]
# The contract lists the shading methods from the most model to the least (params.json
# "shading_about"): between two that cost the same, "auto" takes the lesser.
LEAST_MODEL_FIRST = SHADING_METHODS[::-1]
DETAILS = {shape: v["study_details"] for shape, v in SHAPES.items()}
QUICK_DETAILS = {shape: v["quick_details"] for shape, v in SHAPES.items()}
SIZES = [128, 256, 512, 1024]


class Settings:
    def __init__(self, quick):
        self.quick = quick
        self.details = QUICK_DETAILS if quick else DETAILS
        self.frames, self.warmup = (3, 1) if quick else (25, 5)
        self.size = 96 if quick else 256
        self.sizes = [64, 128] if quick else SIZES


# ---------------------------------------------------------------------------------------------
# Cost

def frame_time(app, scene, mesh, settings, defines=None):
    image = app.render(scene, mesh, frames=settings.frames, warmup=settings.warmup, defines=defines)
    gpu = app.last_gpu_times
    return image, {"frame_ms": 1e3 * float(np.median(app.last_frame_times)),
                   "frame_ms_spread": [1e3 * float(np.percentile(app.last_frame_times, q)) for q in (25, 75)],
                   "gpu_ms": 1e3 * float(np.median(gpu)) if gpu else None}


# ---------------------------------------------------------------------------------------------
# The choice: no more model than the scene needs

def pareto(points):
    """Indices of the points no other point beats in both frame time and RMSE."""
    order = sorted(range(len(points)), key=lambda i: (points[i]["frame_ms"], points[i]["rmse"]))
    front, best = [], float("inf")
    for i in order:
        if points[i]["rmse"] < best:
            front.append(i)
            best = points[i]["rmse"]
    return front


def describe_method(p):
    return f"{p['shading']} {p['specular_model']} at detail {p['detail']}"


def choose(points):
    """The cheapest point that meets the tolerance, and a sentence that says why. No more model
    than the scene needs: of the points that meet it and whose median time is within the
    cheapest one's spread (at most its 75th percentile: the two cannot be told apart), the least
    model (flat before vertex before fragment), then the coarsest mesh."""
    ok = [p for p in points if p["meets"]]
    if not ok:
        best = min(points, key=lambda p: p["max_error"])
        return None, f"nothing measured meets 1/255; closest: {describe_method(best)} ({best['max_error']}/255)"
    cheapest = min(ok, key=lambda p: p["frame_ms"])
    window = cheapest.get("frame_ms_spread", [cheapest["frame_ms"]] * 2)[1]
    tied = [p for p in ok if p["frame_ms"] <= window]
    best = min(tied, key=lambda p: (LEAST_MODEL_FIRST.index(p["shading"]), p["detail"], p["frame_ms"]))
    why = f"{describe_method(best)}: {best['frame_ms']:.2f} ms"
    if best is not cheapest:
        why += f" (the least model among those as fast as {describe_method(cheapest)}, {cheapest['frame_ms']:.2f} ms)"
    for other in SHADING_METHODS:
        if other == best["shading"]:
            continue
        rivals = [p for p in ok if p["shading"] == other]
        if rivals:
            r = min(rivals, key=lambda p: p["frame_ms"])
            why += f"; {other} would need detail {r['detail']}: {r['frame_ms']:.2f} ms"
        else:
            why += f"; {other} shading meets it at no measured detail"
    return best, why


# ---------------------------------------------------------------------------------------------
# The studies

def study(app, path, settings, progress):
    scene = load_scene(path)
    scene["image"].update(width=settings.size, height=settings.size)
    shape = scene["mesh"]["shape"]
    t0 = time.perf_counter()
    refs = {m: truth({**scene, "specular_model": m}) for m in ("phong", "blinn-phong")}   # each model its own truth
    truth_s = (time.perf_counter() - t0) / 2
    points = []
    meshes = {d: build_mesh({**scene["mesh"], "detail": d}) for d in settings.details[shape]}
    for shading, model in METHODS:
        for d, mesh in meshes.items():
            s = {**scene, "shading": shading, "specular_model": model, "mesh": {**scene["mesh"], "detail": d}}
            image, cost = frame_time(app, s, mesh, settings, shader_defines(s, True))
            points.append({"shading": shading, "specular_model": model, "detail": d,
                           "vertices": 3 * len(mesh["faces"]) if shading == "flat" else len(mesh["positions"]),
                           "triangles": len(mesh["faces"]),
                           **cost, **errors(image, refs[model])})
            progress.step(f"{path.stem} {shading} {model} {d}")
    best, why = choose(points)
    flat = [p for p in points if p["shading"] == "flat" and p["meets"]]
    finest = max(p["detail"] for p in points)
    reference_cost = next(p["frame_ms"] for p in points
                          if p["shading"] == "fragment" and p["detail"] == finest and p["specular_model"] == scene["specular_model"])
    return {"scene": path.name, "image": settings.size, "truth_seconds": truth_s, "points": points,
            "pareto": pareto(points), "auto": best, "auto_why": why,
            "flat_meets": min(flat, key=lambda p: p["frame_ms"]) if flat else None,
            "auto_cost_vs_finest_fragment": (best["frame_ms"] / reference_cost) if best else None}


def scaling(app, settings, progress):
    """Frame time against triangles (at a small and the study image size) and against pixels
    (fixed mesh), per shading; where vertex shading stops being clearly the cheaper one."""
    scene = load_scene(STUDIES / "shiny-sphere.json")
    out = {"triangles": [], "pixels": [], "triangle_sizes": [64, settings.size]}
    for d in settings.details["sphere"]:
        mesh = build_mesh({**scene["mesh"], "detail": d})
        for size in out["triangle_sizes"]:
            for shading in SHADING_METHODS:
                s = {**scene, "shading": shading, "image": {**scene["image"], "width": size, "height": size}}
                _, cost = frame_time(app, s, mesh, settings, shader_defines(s, True))
                out["triangles"].append({"shading": shading, "size": size, "triangles": len(mesh["faces"]), **cost})
        progress.step(f"scaling detail {d}")
    mesh = build_mesh({**scene["mesh"], "detail": 4})
    for size in settings.sizes:
        for shading in SHADING_METHODS:
            s = {**scene, "shading": shading, "image": {**scene["image"], "width": size, "height": size}}
            _, cost = frame_time(app, s, mesh, settings, shader_defines(s, True))
            out["pixels"].append({"shading": shading, "pixels": size * size, "size": size, **cost})
        progress.step(f"scaling {size}px")
    out["crossover_triangles_by_size"] = {}
    for size in out["triangle_sizes"]:
        by = {sh: {p["triangles"]: p for p in out["triangles"] if p["shading"] == sh and p["size"] == size}
              for sh in ("vertex", "fragment")}
        # vertex shading stops paying where its median is no longer clearly below fragment
        # shading's: at or above fragment's 25th percentile (the two spreads overlap)
        crossing = [t for t in sorted(by["vertex"])
                    if by["vertex"][t]["frame_ms"] >= by["fragment"][t]["frame_ms_spread"][0]]
        out["crossover_triangles_by_size"][str(size)] = crossing[0] if crossing else None
    out["crossover_triangles"] = out["crossover_triangles_by_size"][str(settings.size)]
    return out


def specialization(app, settings, progress):
    """Frame time of the general shader against the one specialized to each study scene."""
    out = []
    for path in sorted(STUDIES.glob("*.json")):
        scene = load_scene(path)
        scene["image"].update(width=settings.size, height=settings.size)
        detail = settings.details[scene["mesh"]["shape"]][-2 if len(settings.details[scene["mesh"]["shape"]]) > 1 else 0]
        mesh = build_mesh({**scene["mesh"], "detail": detail})
        row = {"scene": path.name, "detail": detail}
        for shading in SHADING_METHODS:
            s = {**scene, "shading": shading}
            general, g = frame_time(app, s, mesh, settings, shader_defines(s, False))
            special, p = frame_time(app, s, mesh, settings, shader_defines(s, True))
            row[shading] = {"general_ms": g["frame_ms"], "specialized_ms": p["frame_ms"],
                            "saving": 1 - p["frame_ms"] / g["frame_ms"],
                            "same_picture": bool(np.array_equal(general, special))}
        out.append(row)
        progress.step(f"specialization {path.stem}")
    return out


# ---------------------------------------------------------------------------------------------

def measure(app, settings, extra_steps=0):
    """Every study, the scaling and the specialization, drawn by `app` (an AppRenderer): the
    results dict that bench.json holds (without "stability"), and the progress bar, which has
    extra_steps left for the caller."""
    studies = sorted(STUDIES.glob("*.json"))
    total = sum(len(METHODS) * len(settings.details[load_scene(p)["mesh"]["shape"]]) for p in studies)
    total += len(settings.details["sphere"]) + len(settings.sizes) + len(studies) + extra_steps
    progress = Progress(total, "bench")
    gl_renderer, gl_version = renderer_info()
    results = {"machine": {"renderer": gl_renderer.split(" (")[0], "renderer_full": gl_renderer, "gl": gl_version,
                           "cpus": os.cpu_count(), "platform": platform.platform(), "quick": settings.quick,
                           "frames": settings.frames, "warmup": settings.warmup},
               "studies": {p.stem: study(app, p, settings, progress) for p in studies}}
    results["scaling"] = scaling(app, settings, progress)
    results["specialization"] = specialization(app, settings, progress)
    return results, progress
