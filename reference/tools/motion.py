"""Frames while something moves (web/js/view/adaptive.js): the intervals between the page's drawn
frames during a scripted orbit (a real mouse drag on the view), a light's handle dragged and the
animation, at a projector's 1280x720 and a tablet's 820x1180, with adaptive resolution on and off
(the setting `adapt`, #adapt=0), in one browser, one after the other; with the machine's load
before and after. A benchmark's figures, never a test's: a busy machine moves them."""
import math
import os
import statistics
import time

from ..paths import SCENES
from .browser import Browser

SIZES = [(1280, 720), (820, 1180)]
MOVES = 40                 # pointer moves of a drag, PIXELS apart
PIXELS = 6
ANIMATION_S = 3.0
ROUNDS = 3                 # each motion on and off this many times, the order alternating (the browser's
                           # warm-up and the machine's drift fall on both sides); the median round kept

# Each drawn frame's time and, where it was drawn smaller, its size: the renderer's draw() wrapped
# (one panel per frame on the default page; the canvas's drawing buffer is the smaller picture, under
# the view's own size).
WATCH = """() => {
  const r = window.lightingExplorer.renderer;
  window.motionFrames = [];
  if (!r.motionDraw) {
    r.motionDraw = r.draw;
    r.draw = function (...args) {
      const [w, h] = window.lightingExplorer.viewSize, c = this.canvas;
      window.motionFrames.push([performance.now(), c.width < w || c.height < h ? `${c.width}x${c.height}` : '']);
      return this.motionDraw(...args);
    };
  }
}"""


def _figures(frames, wall_s):
    """{frames, fps, median_ms, p90_ms, worst_ms, reduced (the sizes seen), wall_s} of [[t_ms, reduced]]."""
    times = sorted({round(t, 3) for t, _ in frames})
    gaps = [b - a for a, b in zip(times, times[1:])]
    if not gaps:
        return {"frames": len(times), "fps": None, "median_ms": None, "p90_ms": None, "worst_ms": None,
                "reduced": sorted({r for _, r in frames if r}), "wall_s": wall_s}
    gaps.sort()
    median = statistics.median(gaps)
    return {"frames": len(times), "fps": 1000 / median, "median_ms": median, "p90_ms": gaps[math.ceil(0.9 * (len(gaps) - 1))],
            "worst_ms": gaps[-1], "reduced": sorted({r for _, r in frames if r}), "wall_s": wall_s}


def _drag(page, x, y):
    """A real mouse drag from (x, y), MOVES moves right and a little down: its wall time in seconds."""
    page.mouse.move(x, y)
    page.mouse.down()
    t0 = time.perf_counter()
    for i in range(1, MOVES + 1):
        page.mouse.move(x + i * PIXELS, y + i * PIXELS / 4)
    page.mouse.up()
    return time.perf_counter() - t0


def _run(page, motion):
    """The frames of one motion on the page as it is open: _figures()."""
    page.evaluate(WATCH)
    view = page.locator("#view").bounding_box()
    if motion == "orbit":
        wall = _drag(page, view["x"] + view["width"] * 0.3, view["y"] + view["height"] * 0.5)
    elif motion == "light":
        handle = page.locator('.gizmo[data-light="0"][data-role="main"]')
        if not handle.count():
            return None
        b = handle.bounding_box()
        wall = _drag(page, b["x"] + b["width"] / 2, b["y"] + b["height"] / 2)
    else:                                   # the animation: its key, p, twice
        page.locator("#view").focus()
        t0 = time.perf_counter()
        page.keyboard.press("p")
        page.wait_for_timeout(ANIMATION_S * 1000)
        page.keyboard.press("p")
        wall = time.perf_counter() - t0
    frames = page.evaluate("window.motionFrames")
    page.wait_for_timeout(500)              # at rest again
    return _figures(frames, wall)


def measure(quick=False):
    """{machine_load_before, machine_load_after, cpus, sizes: {"WxH": {motion: {"on": figures, "off":
    figures, "fps_ratio": on / off}}}, what}; quick: 1280x720 and the orbit alone."""
    sizes = SIZES[:1] if quick else SIZES
    motions = ["orbit"] if quick else ["orbit", "light", "animation"]
    out = {"machine_load_before": os.getloadavg(), "cpus": os.cpu_count(), "sizes": {}}
    with Browser(SCENES) as b:
        for w, h in sizes:
            b.page.set_viewport_size({"width": w, "height": h})
            runs = {}
            for k in range(1 if quick else ROUNDS):
                for adapt in (("on", "off") if k % 2 == 0 else ("off", "on")):
                    for motion in motions:
                        b.page.goto("about:blank")
                        b.page.goto(b.url + "index.html" + ("" if adapt == "on" else "#adapt=0"))
                        b.page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
                        b.page.wait_for_timeout(700)          # the first frames' timer samples
                        runs.setdefault((motion, adapt), []).append(_run(b.page, motion))
            by_motion = {}
            for (motion, adapt), rs in runs.items():
                done = sorted((r for r in rs if r and r["fps"]), key=lambda r: r["fps"])
                kept = done[len(done) // 2] if done else rs[0]
                if kept:
                    kept["rounds_fps"] = [r and r["fps"] for r in rs]
                by_motion.setdefault(motion, {})[adapt] = kept
            for motion, r in by_motion.items():
                on, off = r.get("on"), r.get("off")
                r["fps_ratio"] = on["fps"] / off["fps"] if on and off and on["fps"] and off["fps"] else None
            out["sizes"][f"{w}x{h}"] = by_motion
    out["machine_load_after"] = os.getloadavg()
    out["what"] = (f"intervals between drawn frames of the default page (index.html) in headless Chromium (SwiftShader): "
                   f"a mouse drag of {MOVES} moves {PIXELS} px apart on the view (orbit) and on light 0's handle, "
                   f"and {ANIMATION_S:.0f} s of the animation; adaptive resolution on, and off (#adapt=0); "
                   f"fps = 1000 / the median interval; wall_s: the scripted motion's wall time; each the median of "
                   f"{1 if quick else ROUNDS} rounds (rounds_fps), on and off alternating in order")
    return out


def summary(m):
    """Lines for the console: each size and motion, on against off."""
    lines = [f"load {m['machine_load_before'][0]:.2f} before, {m['machine_load_after'][0]:.2f} after ({m['cpus']} cpus)"]
    for size, by_motion in m["sizes"].items():
        for motion, r in by_motion.items():
            def one(f):
                return "n/a" if not f or not f["fps"] else (f"{f['fps']:.1f} fps (median {f['median_ms']:.0f} ms, worst "
                                                           f"{f['worst_ms']:.0f} ms, {f['wall_s']:.1f} s wall)")
            ratio = f" ratio {r['fps_ratio']:.2f}" if r.get("fps_ratio") else ""
            lines.append(f"{size} {motion}: adaptive {one(r.get('on'))}; off {one(r.get('off'))};{ratio}")
    return lines
