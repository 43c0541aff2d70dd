"""The tools' HTML reports, one page builder for all: the goldens report (reference | app |
browser | differences | mask per scene, output/report/) and the stability suite's page
(naive | project | reference per case, web/bench/stability/)."""
import html
import json
from pathlib import Path

import numpy as np

from .compare import amplified, describe
from .files import atomic_write, log_write, write_json
from .images import write_png

BASE_STYLE = "body{font:13px sans-serif}img{image-rendering:pixelated}"


def esc(text):
    return html.escape(str(text))


def write_page(path, title, body, heading=None, style=""):
    """A self-contained HTML page (no script, nothing fetched but the images beside it), written
    atomically; every text put in it by a caller goes through esc()."""
    page = (f"<!doctype html><meta charset=utf-8><title>{esc(title)}</title>"
            f"<style>{BASE_STYLE}{style}</style><h1>{esc(heading or title)}</h1>{body}")
    atomic_write(path, page)
    log_write(path)
    return Path(path)


# ---------------------------------------------------------------------------------------------
# The goldens report

GOLDEN_COLUMNS = (("reference", "reference"), ("app", "app (EGL)"), ("browser", "browser"),
                  ("app-diff", "app − ref ×32"), ("browser-diff", "browser − ref ×32"), ("mask", "mask"))


def golden_page(folder, rows):
    """rows: (name, app figures, browser figures), whose images NAME.<column>.png are in folder
    already. Writes index.html and figures.json there."""
    folder = Path(folder)
    head = "".join(f"<th>{esc(h)}</th>" for h in ("scene", *(label for _, label in GOLDEN_COLUMNS)))
    body = []
    for name, fa, fb in rows:
        imgs = "".join(f'<td><img src="{esc(name)}.{k}.png"></td>' for k, _ in GOLDEN_COLUMNS)
        body.append(f"<tr><th>{esc(name)}<br><small>app: {esc(describe(fa))}<br>"
                    f"browser: {esc(describe(fb))}</small></th>{imgs}</tr>")
    write_page(folder / "index.html", "Golden report",
               "<p>mask: white compared, grey near a silhouette or crease, dark grey at a branch of the "
               "equation, black background; red in a difference: over 2/255."
               f"</p><table><tr>{head}</tr>{''.join(body)}</table>",
               style="img{width:160px}th{text-align:left;vertical-align:top;max-width:220px}")
    figures = {n: {"app": {k: fa.get(k) for k in ("max_error", "share_within", "iou")},
                   "browser": {k: fb.get(k) for k in ("max_error", "share_within", "iou")}} for n, fa, fb in rows}
    log_write(write_json(folder / "figures.json", figures))


# ---------------------------------------------------------------------------------------------
# The stability suite's page

def figures_only(case):
    """A stability case without its images: what bench.json keeps."""
    return {k: v for k, v in case.items() if k not in ("images", "diff")}


def stability_page(folder, cases):
    """Each case's images (CASE.<label>.png, amplified CASE.<label>-diff.png) and its figures."""
    folder = Path(folder)
    sections = []
    for c in cases:
        cells = []
        for label, img in c.get("images", {}).items():
            f = f"{c['case']}.{label.replace(' ', '-')}.png"
            write_png(folder / f, img[..., :3])
            cells.append(f'<figure><img src="{esc(f)}"><figcaption>{esc(label)}</figcaption></figure>')
        for label, steps in c.get("diff", {}).items():
            f = f"{c['case']}.{label.replace(' ', '-')}-diff.png"
            write_png(folder / f, amplified(np.asarray(steps)))
            cells.append(f'<figure><img src="{esc(f)}"><figcaption>{esc(label)} − reference ×32</figcaption></figure>')
        pretty = json.dumps(figures_only(c), indent=1, default=float)
        sections.append(f"<section><h2>{esc(c['case'])}: {esc(c['what'])}</h2>{''.join(cells)}"
                        f"<pre>{esc(pretty)}</pre></section>")
    return write_page(folder / "index.html", "Stability suite", "".join(sections), heading="Where methods fail",
                      style="figure{display:inline-block;margin:4px}img{width:192px}pre{background:#eee;padding:6px}")
