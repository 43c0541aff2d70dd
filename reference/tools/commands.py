"""What build.py's commands do once the environment is there: render, goldens, compare, report."""
import html
import json
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from ..paths import OUTPUT, SCENES
from ..scene import SceneError, load_scene
from ..tolerance import TOL

ENGINES = ("reference", "app", "browser")


# ---------------------------------------------------------------------------------------------
# Files

def log_write(path):
    print(f"wrote {path}")


def write_png(path, array):
    """Write (h, w, 3|4) or (h, w) uint8 as PNG atomically: a temporary file beside it, then a
    rename, so that a reader never sees half a file and a failure leaves the old one."""
    from PIL import Image
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            Image.fromarray(np.ascontiguousarray(array)).save(f, format="PNG")
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read_png(path):
    from PIL import Image
    with Image.open(path) as im:
        return np.asarray(im).copy()


def golden_paths(scene_path):
    p = Path(scene_path)
    return p.with_suffix(".png"), p.with_suffix(".mask.png")


def scene_files(names=()):
    """The scene files named (paths or names in tests/scenes/), or all of tests/scenes/*.json."""
    if not names:
        return sorted(SCENES.glob("*.json"))
    out = []
    for n in names:
        p = Path(n)
        if not p.exists() and (SCENES / n).exists():
            p = SCENES / n
        if not p.exists() and (SCENES / f"{n}.json").exists():
            p = SCENES / f"{n}.json"
        if not p.exists():
            raise SceneError(f"{n}: no such scene file; allowed: a path, or a name in {SCENES}")
        out.append(p)
    return out


class Progress:
    """A one-line progress bar on stderr (plain lines when stderr is not a terminal)."""

    def __init__(self, total, label):
        self.total, self.label, self.done = total, label, 0
        self.tty = sys.stderr.isatty()

    def step(self, what):
        self.done += 1
        if self.tty:
            filled = int(30 * self.done / max(self.total, 1))
            sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (30 - filled)}] "
                             f"{self.done}/{self.total} {what[:30]:30s}")
            if self.done == self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()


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
        from .browser import Browser
        scene_path = Path(scene_path).resolve()
        if self._browser is None or self._browser.scenes_dir != scene_path.parent:
            self.close()
            self._browser = Browser(scene_path.parent).__enter__()
        return self._browser.render(scene_path.name)

    def close(self):
        if self._browser is not None:
            self._browser.__exit__(None, None, None)
            self._browser = None


# ---------------------------------------------------------------------------------------------
# Comparison: the contract of the golden tests

def compare(actual, golden, mask):
    """actual (h, w, 4) uint8 (alpha 255 where covered), golden (h, w, 3) uint8, mask (h, w)
    uint8 from the reference. Returns the figures and whether they meet TOL."""
    from ..render import BACKGROUND, COVERED
    if actual.shape[:2] != golden.shape[:2]:
        return {"ok": False, "why": f"size {actual.shape[1]}x{actual.shape[0]} against "
                                     f"{golden.shape[1]}x{golden.shape[0]}"}
    compared = mask == COVERED
    steps = np.abs(actual[..., :3].astype(np.int16) - golden.astype(np.int16)).max(-1)
    within = float((steps[compared] <= TOL.within_steps).mean()) if compared.any() else 1.0
    worst = int(steps[compared].max()) if compared.any() else 0
    cov_a, cov_g = actual[..., 3] > 0, mask != BACKGROUND
    union = (cov_a | cov_g).sum()
    iou = float((cov_a & cov_g).sum() / union) if union else 1.0
    ok = within >= TOL.min_share_within and worst <= TOL.max_steps and iou >= TOL.min_iou
    return {"ok": bool(ok), "max_error": worst, "share_within": within, "iou": iou,
            "compared": int(compared.sum()), "steps": steps}


def describe(fig):
    if "why" in fig:
        return fig["why"]
    return (f"max error {fig['max_error']}/255, {100 * fig['share_within']:.3f}% within 1/255, "
            f"IoU {100 * fig['iou']:.3f}% over {fig['compared']} compared pixels")


def amplified(steps, factor=32):
    """A difference map made visible: (h, w) steps -> (h, w, 3) uint8, red where over 2/255."""
    v = np.clip(steps.astype(np.int32) * factor, 0, 255).astype(np.uint8)
    out = np.repeat(v[..., None], 3, -1)
    out[steps > TOL.max_steps] = [255, 40, 40]
    return out


def write_failure(name, engine, actual, golden, mask, fig, folder=OUTPUT / "failures"):
    """The images of a failed comparison, for a person to look at (as mitsuba's render tests);
    the difference only where the sizes agree (a size mismatch has no per-pixel steps)."""
    base = Path(folder) / f"{name}.{engine}"
    write_png(f"{base}.actual.png", actual[..., :3])
    write_png(f"{base}.expected.png", golden)
    write_png(f"{base}.mask.png", mask)
    if "steps" in fig:
        write_png(f"{base}.difference.png", amplified(fig["steps"]))
    return base


# ---------------------------------------------------------------------------------------------
# Commands

def render_command(scene_path, engine, out):
    scene = load_scene(scene_path)
    engines = Engines(Path(scene_path).resolve().parent)
    if engine == "browser" and scene["mesh"]["file"]:
        raise SceneError(f"{scene_path}: mesh.file: the page draws the built-in shapes only; "
                         "allowed with --engine browser: mesh.shape")
    try:
        from ..geometry import build_mesh
        mesh = build_mesh(scene["mesh"])   # a bad mesh file is the user's mistake: say so first
    except SceneError as e:
        raise SceneError(f"{scene_path}: {e}") from None
    try:
        if engine == "reference":
            image = engines.reference(scene, mesh)["image"]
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
                     "app-diff": amplified(fa["steps"]), "browser-diff": amplified(fb["steps"]),
                     "mask": ref["mask"]}
            for k, img in cells.items():
                write_png(folder / f"{name}.{k}.png", img)
            rows.append((name, fa, fb))
            progress.step(name)
    finally:
        engines.close()
    out = folder / "index.html"
    head = "".join(f"<th>{h}</th>" for h in ("scene", "reference", "app (EGL)", "browser",
                                               "app − ref ×32", "browser − ref ×32", "mask"))
    body = []
    for name, fa, fb in rows:
        imgs = "".join(f'<td><img src="{html.escape(name)}.{k}.png"></td>' for k in
                       ("reference", "app", "browser", "app-diff", "browser-diff", "mask"))
        body.append(f"<tr><th>{html.escape(name)}<br><small>app: {html.escape(describe(fa))}<br>"
                    f"browser: {html.escape(describe(fb))}</small></th>{imgs}</tr>")
    page = ("<!doctype html><meta charset=utf-8><title>Golden report</title><style>body{font:13px sans-serif}"
            "img{image-rendering:pixelated;width:160px}th{text-align:left;vertical-align:top;max-width:220px}"
            "</style><h1>Golden report</h1><p>mask: white compared, grey near a silhouette or crease, "
            "dark grey at a branch of the equation, black background; red in a difference: over 2/255."
            f"</p><table><tr>{head}</tr>{''.join(body)}</table>")
    tmp = out.with_suffix(".tmp")
    tmp.write_text(page, encoding="utf-8")
    os.replace(tmp, out)
    log_write(out)
    (folder / "figures.json").write_text(json.dumps(
        {n: {"app": {k: fa[k] for k in ("max_error", "share_within", "iou")},
             "browser": {k: fb[k] for k in ("max_error", "share_within", "iou")}} for n, fa, fb in rows},
        indent=1))
    log_write(folder / "figures.json")
