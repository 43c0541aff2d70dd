"""Where methods fail: the stability suite.

Each case is a scene (tests/stability/*.json), a measurement here, a test (tests/test_stability.py)
and a section of the report (reference/tools/report.py, stability_page): the naive variant beside
the project's output and the truth (or the float64 reference), with the errors measured, never
assumed. The naive variants are the shaders' PITFALL_* defines (web/shaders/lighting.glsl), which
the page's "pitfall" menu switches on for a class. The mediump case evaluates the reference's own
equation (reference/lighting.py) in float16.
"""
import math

import numpy as np

from .. import lighting
from ..contract import PITFALLS, SHAPES
from ..geometry import build_mesh, patch_eval, teapot, teapot_control_points
from ..paths import ROOT
from ..render import COVERED, render
from ..scene import load_scene
from ..transforms import shader_defines
from ..truth import truth
from .compare import compare, errors

CASES = ROOT / "tests" / "stability"


def scene(name, size=None):
    s = load_scene(CASES / f"{name}.json")
    if size:
        s["image"].update(width=size, height=size)
    return s


def _naive_vs_correct(app, s, pitfall=(), mesh=None, naive_mesh=None):
    """The correct app picture and the naive one (the shader with the PITFALL_* defines, and/or
    drawing naive_mesh) against the float64 reference."""
    mesh = build_mesh(s["mesh"]) if mesh is None else mesh
    ref = render(s, mesh)
    good = app.render(s, mesh)
    bad = app.render(s, mesh if naive_mesh is None else naive_mesh, defines=shader_defines(s) + list(pitfall))
    fig_good, fig_bad = compare(good, ref["image"], ref["mask"]), compare(bad, ref["image"], ref["mask"])
    return ref, good, bad, fig_good, fig_bad


def _figures(fig):
    return {k: fig[k] for k in ("max_error", "share_within", "iou", "compared")}


def _pitfall_case(app, name, pitfall, size, what, mesh=None):
    """pitfall: the defines of a pitfall of the contract (PITFALLS), or one PITFALL_* define (a naive shader has none of the guards)."""
    pitfall = (pitfall,) if isinstance(pitfall, str) else tuple(pitfall)
    s = scene(name, size)
    ref, good, bad, fg, fb = _naive_vs_correct(app, s, pitfall, mesh)
    black = (bad[..., 3] > 0) & (bad[..., :3].max(-1) == 0) & (ref["image"].max(-1) > 8)
    both = (ref["mask"] != 0) & (bad[..., 3] > 0)
    return {"case": name, "what": what, "pitfall": pitfall, "correct": _figures(fg), "naive": _figures(fb),
            "naive_on_covered": {"max_error": int(fb["steps"][both].max()) if both.any() else 0,
                                 "pixels_over_2": int((fb["steps"][both] > 2).sum())},
            "naive_black_pixels": int(black.sum()), "correct_finite": bool(np.isfinite(good).all()),
            "images": {"naive": bad, "correct": good, "reference": ref["image"]},
            "diff": {"naive": fb["steps"], "correct": fg["steps"]}}


# ---------------------------------------------------------------------------------------------
# 4. Gouraud against detail; 9. the spot cone's aliasing

def halfway_case(app, size):
    """L = -V exactly at the plane's centre vertex (vertex shading, seen from below). IEEE
    arithmetic makes the naive halfway vector normalize(0) = NaN; whether that NaN reaches the
    picture is the driver's business (llvmpipe's max() and clamp() swallow it): both are measured."""
    case = _pitfall_case(app, "halfway-undefined", PITFALLS["no-zero-check"], size,
                         "L = -V exactly: the halfway vector normalize(0)")
    s = scene("halfway-undefined", size)
    V = lighting.normalize(np.asarray([s["camera"]["eye"]], float) - np.zeros((1, 3)))
    L, _ = lighting.light_vector(s["lights"][0], np.zeros((1, 3)), np.array([[0.0, 1.0, 0.0]]))
    with np.errstate(invalid="ignore"):
        H = (L + V) / np.sqrt(lighting.dot(L + V, L + V))[:, None]
    case["L_plus_V_at_centre"] = float(np.sqrt(lighting.dot(L + V, L + V))[0])
    case["naive_halfway_is_nan"] = bool(np.isnan(H).any())
    return case


def gouraud_against_detail(app, size, quick=False):
    """Vertex shading misses a highlight and a narrow spot pool inside large triangles: its error
    against the truth falls with detail, fragment shading's does not need the detail. Each study
    runs its shape's details of the contract (quick_details, or study_details as the bench)."""
    out = {}
    for name in ("shiny-sphere", "narrow-spot-plane"):
        s = load_scene(ROOT / "tests" / "studies" / f"{name}.json")
        s["image"].update(width=size, height=size)
        ref = truth(s)
        rows = []
        for d in SHAPES[s["mesh"]["shape"]]["quick_details" if quick else "study_details"]:
            mesh = build_mesh({**s["mesh"], "detail": d})
            row = {"detail": d, "triangles": len(mesh["faces"])}
            for shading in ("vertex", "fragment"):
                img = app.render({**s, "shading": shading, "mesh": {**s["mesh"], "detail": d}}, mesh)
                row[shading] = {k: v for k, v in errors(img, ref).items() if k in ("max_error", "rmse", "meets")}
            rows.append(row)
        out[name] = rows
    return out


def cone_aliasing(app, size, samples=4):
    """The hard cone edge: one sample per pixel against a box-filtered supersampled truth. The
    error sits on the edge pixels; elsewhere the picture is the pixel-centre truth."""
    s = scene("cone-edge", size)
    mesh = build_mesh(s["mesh"])
    one = app.render(s, mesh)
    big = {**s, "image": {**s["image"], "width": size * samples, "height": size * samples}}
    ref_big = render(big, mesh)
    box = ref_big["colour"].reshape(size, samples, size, samples, 3).mean((1, 3))
    steps = np.abs(one[..., :3].astype(float) - 255 * box).max(-1)
    ref = render(s, mesh)
    covered = ref["mask"] == COVERED
    correct = compare(one, ref["image"], ref["mask"])       # against the pixel-centre reference
    # the edge: pixels whose supersamples straddle the cone
    L, _ = lighting.light_vector(s["lights"][0], ref_big["point"].reshape(-1, 3), ref_big["normal"].reshape(-1, 3))
    inside = (lighting.spot_cosine(L, s["lights"][0]["direction"]) >= lighting.cos_cutoff(s["lights"][0]))
    inside = inside.reshape(size, samples, size, samples).mean((1, 3))
    edge = (inside > 0) & (inside < 1)
    return {"case": "cone-edge", "what": "the hard spot cone edge, one sample per pixel against 4x4 supersampling",
            "edge_pixels": int(edge.sum()), "edge_max_error": float(steps[edge].max()),
            "edge_mean_error": float(steps[edge].mean()),
            "off_edge_max_error": float(steps[covered & ~edge].max()),
            "correct": _figures(correct), "correct_finite": bool(np.isfinite(one).all()),
            "images": {"one sample": one[..., :3], "supersampled": lighting.to_8bit(box), "reference": ref["image"]},
            "diff": {"one sample": np.round(steps).astype(int)}}


# ---------------------------------------------------------------------------------------------
# 5. Phong against Blinn-Phong

def blinn_factor(size):
    """The exponent factor k for which Blinn-Phong (N.H)^(k n) best matches Phong (R.V)^n (least
    squares over the lit pixels of a sphere, over several n and light directions), and how far
    the two part at grazing angles with the same n."""
    base = scene("phong-blinn-fit", size)
    mesh = build_mesh(base["mesh"])
    geo = render(base, mesh)
    covered = geo["mask"] != 0
    P, N = geo["point"][covered], geo["normal"][covered]
    V = lighting.normalize(np.asarray(base["camera"]["eye"]) - P)
    ks = np.linspace(2.0, 6.0, 81)
    per, grazing = [], []
    total = np.zeros(len(ks))                     # squared error summed over every setting
    for n in (10, 30, 100):
        for angle in (20, 50, 80):
            a = math.radians(angle)
            L = np.broadcast_to([math.sin(a), 0.0, math.cos(a)], P.shape).copy()
            NdotL = lighting.dot(N, L)
            phong = lighting.specular(N, L, V, NdotL, n, "phong")
            err = np.array([((lighting.specular(N, L, V, NdotL, k * n, "blinn-phong") - phong) ** 2).sum() for k in ks])
            total += err
            per.append({"n": n, "light_angle": angle, "best_k": float(ks[int(np.argmin(err))])})
            same = lighting.specular(N, L, V, NdotL, n, "blinn-phong")
            grazing.append({"n": n, "light_angle": angle, "max_difference_steps": float(255 * np.abs(same - phong).max())})
    return {"case": "phong-blinn-fit", "what": "Blinn-Phong's exponent factor that best matches Phong",
            "best_factor": float(ks[int(np.argmin(total))]), "per_setting": per, "same_n_difference": grazing}


# ---------------------------------------------------------------------------------------------
# 6. mediump: the equation with every intermediate rounded to IEEE half precision

def _half_error(s):
    """Max 8-bit error, on the compared pixels, of reference/lighting.py's shade() evaluated in
    float16 (every operation rounded, from inputs as a mediump GPU would hold them) against the
    float64 reference. A NaN (0 * inf, inf - inf once d^2 overflows) shows as black."""
    ref = render(s)
    c = ref["mask"] == COVERED
    P, N = ref["point"][c].astype(np.float16), ref["normal"][c].astype(np.float16)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        V = lighting.normalize(np.asarray(s["camera"]["eye"], np.float16) - P)
        half = lighting.shade(s, P, N, V, dtype=np.float16)
    half = np.nan_to_num(half.astype(np.float64), nan=0.0)
    return int(np.abs(lighting.to_8bit(half).astype(int) - ref["image"][c].astype(int)).max())


def _moved(s, offset):
    """The whole scene moved by `offset` (object, camera and light): the same picture in exact
    arithmetic, so any change is precision."""
    out = {**s, "transform": {**s["transform"], "translate": list(np.add(s["transform"]["translate"], offset))},
           "camera": {**s["camera"], "eye": list(np.add(s["camera"]["eye"], offset)),
                      "target": list(np.add(s["camera"]["target"], offset))},
           "lights": [{**s["lights"][0], "position": list(np.add(s["lights"][0]["position"], offset))}]}
    return out


def mediump(size, quick=False):
    """Where half precision breaks: shininess, the object's distance from the origin, the light's
    distance. A threshold is the first value whose error passes 1/255 (2 steps or more)."""
    s = scene("mediump", size)
    shin = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000] if not quick else [1, 10, 100, 1000]
    dist = [0, 1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024] if not quick else [0, 16, 256, 1024]
    light = [2, 4, 8, 16, 32, 64, 128, 256, 512] if not quick else [4, 64, 512]
    by_n = [{"shininess": n, "max_error": _half_error({**s, "material": {**s["material"], "shininess": n}})} for n in shin]
    by_d = [{"distance": d, "max_error": _half_error(_moved(s, [d, 0, 0]))} for d in dist]
    by_l = []
    for r in light:
        # the light r units away along its direction, its attenuation chosen so the picture stays
        # the same (att = 1 / (c3 d^2) with c3 = 1 / r^2 near the object): only precision changes
        p = np.asarray(s["lights"][0]["position"], float)
        pos = list(p / np.linalg.norm(p) * r)
        lit = {**s, "lights": [{**s["lights"][0], "position": pos, "attenuation": [0.0, 0.0, 1.0 / (r * r)]}]}
        by_l.append({"light_distance": r, "max_error": _half_error(lit)})

    def first(rows, key):
        bad = [r[key] for r in rows if r["max_error"] > 1]
        return bad[0] if bad else None
    return {"case": "mediump", "what": "every intermediate rounded to float16, against float64",
            "by_shininess": by_n, "by_distance": by_d, "by_light_distance": by_l,
            "shininess_threshold": first(by_n, "shininess"), "distance_threshold": first(by_d, "distance"),
            "light_distance_threshold": first(by_l, "light_distance")}


# ---------------------------------------------------------------------------------------------
# 10. The teapot's degenerate patch points; 11. capped against uncapped attenuation

def teapot_apex(app, size):
    """Normals straight from du x dv (no nudge where they vanish) against the project's."""
    s = scene("teapot-apex", size)
    mesh = teapot(s["mesh"]["detail"])
    naive = dict(mesh)
    steps = max(s["mesh"]["detail"], 1)
    t = np.arange(steps + 1) / steps
    uu, vv = (a.ravel() for a in np.meshgrid(t, t, indexing="ij"))
    with np.errstate(invalid="ignore"):
        normals = []
        for cp in teapot_control_points():
            _, du, dv = patch_eval(cp, uu, vv)
            n = np.cross(du, dv)
            normals.append(-n / np.sqrt((n * n).sum(1))[:, None])
    naive["normals"] = np.concatenate(normals)
    ref, good, bad, fg, fb = _naive_vs_correct(app, s, mesh=mesh, naive_mesh=naive)
    return {"case": "teapot-apex", "what": "du x dv vanishes at the lid knob and the bottom centre",
            "naive_nan_normals": int((~np.isfinite(naive["normals"]).all(1)).sum()),
            "project_nan_normals": int((~np.isfinite(mesh["normals"]).all(1)).sum()),
            "correct": _figures(fg), "naive": _figures(fb), "correct_finite": bool(np.isfinite(good).all()),
            "images": {"naive": bad, "correct": good, "reference": ref["image"]},
            "diff": {"naive": fb["steps"], "correct": fg["steps"]}}


def uncapped(app, size):
    case = _pitfall_case(app, "attenuation-cap", PITFALLS["uncapped"], size,
                         "min(1/(c1 + c2 d + c3 d^2), 1) against OpenGL's uncapped 1/(c1 + c2 d + c3 d^2)")
    s = scene("attenuation-cap", size)
    ref = render(s)
    c = ref["mask"] != 0
    light = s["lights"][0]
    d = np.linalg.norm(ref["point"][c] - np.asarray(light["position"]), axis=1)
    den = light["attenuation"][0] + light["attenuation"][1] * d + light["attenuation"][2] * d * d
    differs = case["diff"]["naive"][c] > 1
    case["pixels_with_denominator_below_1"] = int((den < 1).sum())
    case["pixels_that_differ"] = int(differs.sum())
    case["differ_only_where_denominator_below_1"] = bool((den[differs] < 1).all())
    return case


# ---------------------------------------------------------------------------------------------

def all_cases(app, quick=False):
    size = 96 if quick else 192
    return [
        _pitfall_case(app, "no-gate", PITFALLS["no-gate"], size, "specular on the unlit side without the N.L gate"),
        _pitfall_case(app, "pow-zero", PITFALLS["raw-pow"], size, "pow(0, 0) at shininess 0, and pow of a negative base"),
        halfway_case(app, size),
        _pitfall_case(app, "light-at-point", PITFALLS["no-zero-check"], size,
                      "a light exactly at the surface point: d = 0, L = normalize(0)"),
        {"case": "gouraud", "what": "Gouraud missing a highlight and a narrow spot pool: error against detail",
         "studies": gouraud_against_detail(app, size, quick)},
        blinn_factor(size),
        mediump(64 if quick else 128, quick),
        _pitfall_case(app, "model-normals", PITFALLS["model-normals"], size, "non-uniform scale: normals through the model matrix"),
        _pitfall_case(app, "unnormalized", PITFALLS["unnormalized"], size, "interpolated normals left un-normalized"),
        cone_aliasing(app, size),
        teapot_apex(app, size),
        uncapped(app, size),
    ]
