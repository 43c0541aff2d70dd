"""The peer benchmark's chart: frame time against triangles, both renderers, one line per light
setting (the sphere), the teapot as single marks; one panel per image size; log axes."""
from pathlib import Path

COLOURS = {"1 point": "#1f77b4", "8 point": "#d62728", "8 spot": "#2ca02c"}
STYLE = {"here": ("-", "o", "this page"), "three": ("--", "s", "three.js")}


def chart(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = results["points"]
    sizes = sorted({r["size"] for r in rows})
    fig, axes = plt.subplots(1, len(sizes), figsize=(6.2 * len(sizes), 4.8), squeeze=False)
    for ax, size in zip(axes[0], sizes):
        for lighting, colour in COLOURS.items():
            for side, (ls, marker, label) in STYLE.items():
                sphere = sorted((r for r in rows if r["size"] == size and r["lighting"] == lighting and r["shape"] == "sphere"),
                                key=lambda r: r["triangles"][side])
                if sphere:
                    ax.plot([r["triangles"][side] for r in sphere], [r[f"{side}_ms"] for r in sphere], ls=ls, marker=marker,
                            color=colour, label=f"{label}, sphere, {lighting}")
                for r in rows:
                    if r["size"] == size and r["lighting"] == lighting and r["shape"] != "sphere":
                        ax.plot([r["triangles"][side]], [r[f"{side}_ms"]], marker="*" if side == "here" else "x",
                                ms=11, ls="none", color=colour, label=f"{label}, {r['shape']}, {lighting}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("triangles")
        ax.set_ylabel("frame time (ms, median of batches, pixel-synchronised)")
        ax.set_title(f"{size}x{size}")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=2)
    m = results["machine"]
    fig.suptitle(f"this page vs {m.get('three') or 'three.js'} MeshPhongMaterial, Blinn-Phong per fragment\n"
                 f"Chromium {m['chromium']}, {m['webgl_renderer']}, {m['cpus']} CPUs", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
