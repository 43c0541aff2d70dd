"""A picture against the reference: the contract of the golden tests (compare), the errors against
the truth engine that the bench and the stability suite measure (errors), and the images a failed
comparison leaves for a person (write_failure)."""
from pathlib import Path

import numpy as np

from ..paths import OUTPUT
from ..render import BACKGROUND, COVERED
from ..tolerance import TOL
from .images import write_png

FAILURES = OUTPUT / "failures"


def golden_paths(scene_path):
    """The golden image and mask beside a scene file: NAME.png, NAME.mask.png."""
    p = Path(scene_path)
    return p.with_suffix(".png"), p.with_suffix(".mask.png")


def compare(actual, golden, mask):
    """actual (h, w, 4) uint8 (alpha 255 where covered), golden (h, w, 3) uint8, mask (h, w)
    uint8 from the reference. Returns the figures and whether they meet TOL; on a size mismatch
    only ok (False) and why."""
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


def write_failure(name, engine, actual, golden, mask, fig, folder=FAILURES):
    """The images of a failed comparison, for a person to look at (as mitsuba's render tests);
    the difference only where the sizes agree (a size mismatch has no per-pixel steps)."""
    base = Path(folder) / f"{name}.{engine}"
    write_png(f"{base}.actual.png", actual[..., :3])
    write_png(f"{base}.expected.png", golden)
    write_png(f"{base}.mask.png", mask)
    if "steps" in fig:
        write_png(f"{base}.difference.png", amplified(fig["steps"]))
    return base


def errors(actual, ref):
    """actual (h, w, 4) uint8 from the app; ref the truth's dict (reference/truth.py). Compared:
    pixels the truth marks as compared and the method covers. Steps are 8-bit steps (1/255)."""
    import flip_evaluator
    compared = (ref["mask"] == COVERED) & (actual[..., 3] > 0)
    steps = np.abs(actual[..., :3].astype(np.float64) - ref["colour"] * 255.0)      # against float truth
    steps8 = np.abs(actual[..., :3].astype(int) - ref["image"].astype(int)).max(-1)
    flip_map, _, _ = flip_evaluator.evaluate(ref["image"].astype(np.float32) / 255.0,
                                             actual[..., :3].astype(np.float32) / 255.0, "LDR",
                                             applyMagma=False, computeMeanError=False)
    flip_map = np.asarray(flip_map).reshape(actual.shape[:2])
    c = compared
    return {"max_error": int(steps8[c].max()) if c.any() else 0,
            "rmse": float(np.sqrt((steps[c] ** 2).mean())) if c.any() else 0.0,
            "share_within": float((steps8[c] <= TOL.within_steps).mean()) if c.any() else 1.0,
            "flip": float(flip_map[c].mean()) if c.any() else 0.0,
            "finite": bool(np.isfinite(actual).all()),
            "meets": bool(c.any() and steps8[c].max() <= TOL.within_steps)}
