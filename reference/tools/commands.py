"""What build.py's commands do once the environment is there: render, goldens (and their
report), bench."""
import json
from pathlib import Path

import numpy as np

from ..contract import SHAPES
from ..paths import LESSON, LESSON_FILE, OUTPUT, SCENES, WEB
from ..scene import SceneError, load_scene
from .compare import amplified, compare, golden_paths
from .files import log_write
from .images import read_png, write_png
from .progress import Progress
from .report import golden_page

ENGINES = ("reference", "app", "browser")


# ---------------------------------------------------------------------------------------------
# Scene files

def lesson_scene_files():
    """The lesson's scenes, in its order (web/lesson/lesson.json lists them)."""
    return [LESSON / step["scene"] for step in json.loads(LESSON_FILE.read_text("utf-8"))["steps"]]


def scene_files(names=()):
    """The scene files named (paths, or names in web/scenes/ or web/lesson/), or every golden
    scene: web/scenes/*.json, then the lesson's."""
    if not names:
        return sorted(SCENES.glob("*.json")) + lesson_scene_files()
    out = []
    for n in names:
        p = Path(n)
        for folder in (SCENES, LESSON):
            for candidate in (folder / n, folder / f"{n}.json"):
                if not p.exists() and candidate.exists():
                    p = candidate
        if not p.exists():
            raise SceneError(f"{n}: no such scene file; allowed: a path, or a name in {SCENES} or {LESSON}")
        out.append(p)
    return out


# ---------------------------------------------------------------------------------------------
# Engines

class Engines:
    """The three ways to draw a scene, with what they need started once."""

    def __init__(self, scenes_dir=SCENES):
        self.scenes_dir = Path(scenes_dir)
        self._app = None
        self._browser = None

    def reference(self, scene, mesh=None):
        from ..render import render
        return render(scene, mesh)

    def app(self, scene, mesh=None):
        from ..geometry import build_mesh
        from .egl_app import AppRenderer
        if self._app is None:
            self._app = AppRenderer()
        return self._app.render(scene, build_mesh(scene["mesh"]) if mesh is None else mesh)

    def browser(self, scene_path):
        """A scene under web/ is opened by its own address (scenes/NAME.json, lesson/NAME.json),
        as a static host serves it; another folder is served as /scenes/."""
        from .browser import Browser
        scene_path = Path(scene_path).resolve()
        folder, name = scene_path.parent, scene_path.name
        if scene_path.is_relative_to(WEB):
            folder, name = SCENES, scene_path.relative_to(WEB).as_posix()
        if self._browser is None or self._browser.scenes_dir != folder:
            self.close()
            self._browser = Browser(folder).__enter__()
        return self._browser.render(name)

    def close(self):
        if self._browser is not None:
            self._browser.__exit__(None, None, None)
            self._browser = None


# ---------------------------------------------------------------------------------------------
# Commands

def render_command(scene_path, engine, out):
    scene = load_scene(scene_path)
    engines = Engines(Path(scene_path).resolve().parent)
    if engine == "truth" and scene["mesh"]["file"]:
        raise SceneError(f"{scene_path}: mesh.file: the truth engine draws a shape's exact surface, and a mesh "
                         f"file has none (its triangles are all there is); allowed with --engine truth: "
                         f"mesh.shape ({', '.join(SHAPES)}); draw a mesh file with --engine reference")
    try:
        from ..geometry import build_mesh
        mesh = build_mesh(scene["mesh"])   # a bad mesh file is the user's mistake: say so first
    except SceneError as e:
        raise SceneError(f"{scene_path}: {e}") from None
    try:
        if engine == "reference":
            image = engines.reference(scene, mesh)["image"]
        elif engine == "truth":
            from ..truth import truth
            image = truth(scene)["image"]
        elif engine == "app":
            image = engines.app(scene, mesh)[..., :3]
        else:
            image = engines.browser(scene_path)[..., :3]
    finally:
        engines.close()
    write_png(out, image)
    log_write(out)


def goldens_command(names, check):
    """Regenerate (or, with check, only compare) the goldens; returns the exit status."""
    files = scene_files(names)
    scenes = [(p, load_scene(p)) for p in files]    # every scene valid before anything is drawn
    engines = Engines()
    progress = Progress(len(scenes), "goldens")
    results, stale = [], 0
    try:
        for path, scene in scenes:
            ref = engines.reference(scene)
            g_png, g_mask = golden_paths(path)
            if g_png.exists() and g_mask.exists():
                old, old_mask = read_png(g_png), read_png(g_mask)
                if old.shape == ref["image"].shape and old_mask.shape == ref["mask"].shape:
                    d = np.abs(old.astype(int) - ref["image"].astype(int)).max(-1)
                    changed = int((d > 0).sum()) + int((old_mask != ref["mask"]).sum())
                    state = "unchanged" if changed == 0 else (
                        f"changed: {int((d > 0).sum())} pixels (max {int(d.max())}/255), "
                        f"{int((old_mask != ref['mask']).sum())} mask pixels")
                else:
                    changed, state = 1, f"changed: size {old.shape} -> {ref['image'].shape}"
            else:
                changed, state = 1, "new"
            stale += changed > 0
            results.append((path, scene, ref, state, changed))
            progress.step(path.stem)
    finally:
        engines.close()
    for path, _, _, state, _ in results:
        print(f"{path.stem}: {state}")
    if check:
        print(f"{stale} of {len(results)} goldens stale" if stale else f"all {len(results)} goldens current")
        return 1 if stale else 0
    for path, _, ref, _, changed in results:
        if changed:
            g_png, g_mask = golden_paths(path)
            write_png(g_png, ref["image"])
            log_write(g_png)
            write_png(g_mask, ref["mask"])
            log_write(g_mask)
    report_command(results)
    return 0


def difference(fig, ref):
    """The amplified difference image of a comparison; black where the sizes did not agree."""
    return amplified(fig["steps"]) if "steps" in fig else np.zeros_like(ref["image"])


def report_command(results, folder=OUTPUT / "report"):
    """reference | app | browser | amplified differences, one row per scene, as an HTML page."""
    folder = Path(folder)
    engines = Engines()
    rows = []
    progress = Progress(len(results), "report")
    try:
        for path, scene, ref, _, _ in results:
            name = path.stem
            app = engines.app(scene)
            browser = engines.browser(path)
            fa, fb = compare(app, ref["image"], ref["mask"]), compare(browser, ref["image"], ref["mask"])
            cells = {"reference": ref["image"], "app": app[..., :3], "browser": browser[..., :3],
                     "app-diff": difference(fa, ref), "browser-diff": difference(fb, ref),
                     "mask": ref["mask"]}
            for k, img in cells.items():
                write_png(folder / f"{name}.{k}.png", img)
            rows.append((name, fa, fb))
            progress.step(name)
    finally:
        engines.close()
    golden_page(folder, rows)


# ---------------------------------------------------------------------------------------------
# Speed against accuracy

BENCH_PUBLISHED = WEB / "bench"      # the committed charts and bench.json, which the page shows
BENCH_QUICK = OUTPUT / "bench"       # bench --quick's (the test suite's): never the committed ones


def bench_folder(quick, out=None):
    """Where bench writes: --out when given; else output/bench/ for --quick, web/bench/ for a full run."""
    if out is not None:
        return Path(out)
    return BENCH_QUICK if quick else BENCH_PUBLISHED


def bench_command(quick, out=None):
    """Measure (bench.measure), run the stability suite, hold the page's frame-time readout to a
    synchronised measurement (frametime.py), write bench.json, the charts and the stability page
    into bench_folder(quick, out); print the auto choices. Returns the results."""
    from . import bench, charts, stability
    from .egl_app import AppRenderer
    from .files import write_json
    from .report import figures_only, stability_page
    folder = bench_folder(quick, out)
    app = AppRenderer()
    results, progress = bench.measure(app, bench.Settings(quick), extra_steps=2)
    cases = stability.all_cases(app, quick)
    stability_page(folder / "stability", cases)
    results["stability"] = [figures_only(c) for c in cases]
    progress.step("stability")
    from .frametime import readout_against_synchronised
    ft = results["frame_time_readout"] = readout_against_synchronised()   # the page's readout, told the truth?
    progress.step("frame-time readout")
    from . import motion
    results["motion"] = motion.measure(quick)       # frames while something moves, adaptive resolution on and off
    log_write(write_json(folder / "bench.json", results))
    for p in charts.charts(results, folder):
        log_write(p)
    for name, st in results["studies"].items():
        rel = st["auto_cost_vs_finest_fragment"]
        print(f"{name}: auto = {st['auto_why']}" + (f" ({100 * rel:.0f}% of fragment on the finest mesh)" if rel else ""))
    for name, st in results["studies"].items():
        f = st["flat_meets"]
        print(f"{name}: flat " + (f"meets 1/255 at detail {f['detail']} ({f['specular_model']}): {f['frame_ms']:.2f} ms"
                                  if f else "never meets 1/255 at a measured detail"))
    print(f"frame-time readout ({ft['method']}): {ft['readout_ms']:.2f} ms against {ft['synchronised_ms']:.2f} ms "
          f"synchronised: " + ("within" if ft["within"] else "NOT within") + f" {100 * ft['tolerance']:.0f} %")
    for size, cross in results["scaling"]["crossover_triangles_by_size"].items():
        print(f"{size}x{size}: vertex shading stops paying at " + (f"{cross} triangles" if cross else "no measured triangle count"))
    print("\n".join(motion.summary(results["motion"])))
    return results


def motion_command(quick, out=None):
    """build.py bench --motion: the frames while something moves alone (motion.py), into
    bench_folder(quick, out)/motion.json; prints the figures. Returns them."""
    from . import motion
    from .files import write_json
    m = motion.measure(quick)
    log_write(write_json(bench_folder(quick, out) / "motion.json", m))
    print("\n".join(motion.summary(m)))
    return m
