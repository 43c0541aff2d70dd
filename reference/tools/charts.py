"""The charts of build.py bench: error against cost per study, and how cost grows with work."""
from pathlib import Path

from .files import atomic_write


def save(fig, path):
    """A matplotlib figure as PNG, atomically (files.atomic_write)."""
    import io
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return atomic_write(path, buf.getvalue())


def charts(results, folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    renderer = results["machine"]["renderer"]
    written = []
    colours = {("vertex", "phong"): "#d95f02", ("vertex", "blinn-phong"): "#e6ab02",
               ("fragment", "phong"): "#1b9e77", ("fragment", "blinn-phong"): "#7570b3",
               ("flat", "phong"): "#e7298a", ("flat", "blinn-phong"): "#666666"}
    for name, st in results["studies"].items():
        fig, ax = plt.subplots(figsize=(7, 4.6), dpi=110)
        pts = st["points"]
        for (shading, model), colour in colours.items():
            series = [p for p in pts if p["shading"] == shading and p["specular_model"] == model]
            xs = [p["frame_ms"] for p in series]
            ys = [max(p["rmse"], 1e-3) for p in series]
            ax.plot(xs, ys, "-", color=colour, alpha=0.6, lw=1)
            for p, x, y in zip(series, xs, ys):
                ax.plot(x, y, "o", color=colour, mfc=colour if p["meets"] else "white", ms=6)
                ax.annotate(str(p["detail"]), (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7, color=colour)
            ax.plot([], [], "o-", color=colour, label=f"{shading}, {model}")
        front = [pts[i] for i in st["pareto"]]
        ax.plot([p["frame_ms"] for p in front], [max(p["rmse"], 1e-3) for p in front], "k--", lw=1, label="Pareto front")
        if st["auto"]:
            a = st["auto"]
            ax.plot(a["frame_ms"], max(a["rmse"], 1e-3), "*", color="k", ms=14, mfc="none", label="auto (cheapest within 1/255)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("frame time (ms, median; clear + draw + glFinish)")
        ax.set_ylabel("RMSE against the truth (8-bit steps)")
        ax.set_title(f"{name}: error against cost, {st['image']}x{st['image']} on {renderer}\n"
                     "filled: every pixel within 1/255 of the truth; labels: mesh detail", fontsize=9)
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=7, loc="upper right")
        fig.tight_layout()
        out = save(fig, Path(folder) / f"{name}.png")
        plt.close(fig)
        written.append(out)
    sc = results["scaling"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.8), dpi=110)
    for shading, colour in (("vertex", "#d95f02"), ("fragment", "#7570b3"), ("flat", "#e7298a")):
        for size, style in zip(sc["triangle_sizes"], (":", "-")):
            t = [p for p in sc["triangles"] if p["shading"] == shading and p["size"] == size]
            a1.plot([p["triangles"] for p in t], [p["frame_ms"] for p in t], "o" + style, color=colour, ms=4,
                    label=f"{shading}, {size}x{size}")
        px = [p for p in sc["pixels"] if p["shading"] == shading]
        a2.plot([p["pixels"] for p in px], [p["frame_ms"] for p in px], "o-", color=colour, label=shading)
    for size, cross in sc["crossover_triangles_by_size"].items():
        if cross:
            a1.axvline(cross, color="k", ls="--", lw=1, label=f"{size}x{size}: vertex stops paying at {cross} triangles")
    for a, x in ((a1, "triangles (sphere)"), (a2, "pixels (sphere at detail 4)")):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlabel(x)
        a.set_ylabel("frame time (ms)")
        a.grid(True, which="both", alpha=0.25)
        a.legend(fontsize=7)
    fig.suptitle(f"How cost grows with work, on {renderer}", fontsize=9)
    fig.tight_layout()
    out = save(fig, Path(folder) / "scaling.png")
    plt.close(fig)
    written.append(out)
    return written
