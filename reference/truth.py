"""The `truth` engine: what each pixel would show with no tessellation at all.

For the shapes whose surface is known exactly (sphere, plane, cube, torus) the camera ray through
each pixel centre is intersected with the exact surface in float64 and shaded per pixel with the
exact normal; so the error of any method measured against it includes its tessellation error.
Coverage and the comparison mask come from a fine tessellation drawn by the reference (whose
facets lie inside the sphere and the torus, so every pixel it covers hits the true surface too).

The teapot's truth is the Bezier surface itself: each pixel's hit on a fine tessellation gives
its patch and a first (u, v, t), which Newton's method moves onto the bicubic patch along the
ray; the normal is the patch's own. (A tessellation never converges to "no pixel changes": from
detail 96 to 128 still 112 pixels flip by one 8-bit step; `teapot_convergence` measures it.)
"""
import numpy as np

from . import lighting
from .geometry import TORUS_MAJOR, TORUS_MINOR, build_mesh, patch_eval, patch_normals, teapot_control_points
from .contract import SHAPES
from .render import COVERED, UNSTABLE, branch_distances, render, unstable_pixels
from .transforms import camera_rays, model_matrix, normal_matrix

FINE_DETAIL = {shape: v["truth_detail"] for shape, v in SHAPES.items()}   # Newton's starting mesh
NEWTON_STEPS = 12


def _fine(scene, detail):
    s = {**scene, "mesh": {**scene["mesh"], "detail": detail}}
    return s


def _sphere(o, d):
    a = (d * d).sum(1)
    b = (o * d).sum(1)
    c = (o * o).sum(1) - 1.0
    disc = np.maximum(b * b - a * c, 0.0)
    t = (-b - np.sqrt(disc)) / a
    return t, o + t[:, None] * d


def _plane(o, d):
    t = -o[:, 1] / d[:, 1]
    return t, np.broadcast_to([0.0, 1.0, 0.0], o.shape).copy()


def _cube(o, d):
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-1.0 - o) / d, (1.0 - o) / d
    near = np.minimum(t1, t2)
    axis = near.argmax(1)
    t = near[np.arange(len(o)), axis]
    n = np.zeros_like(o)
    p = o + t[:, None] * d
    n[np.arange(len(o)), axis] = np.sign(p[np.arange(len(o)), axis])
    return t, n


def _torus_f(p, d):
    """The torus's implicit function and its derivative along d: (k,), (k,)."""
    big, small = TORUS_MAJOR, TORUS_MINOR
    s = (p * p).sum(1) + big * big - small * small
    f = s * s - 4.0 * big * big * (p[:, 0] ** 2 + p[:, 2] ** 2)
    df = 4.0 * s * (p * d).sum(1) - 8.0 * big * big * (p[:, 0] * d[:, 0] + p[:, 2] * d[:, 2])
    return f, df


def _torus(o, d, t0):
    t = t0.copy()
    for _ in range(NEWTON_STEPS):
        f, df = _torus_f(o + t[:, None] * d, d)
        t = t - f / np.where(df == 0, 1.0, df)
    p = o + t[:, None] * d
    s = (p * p).sum(1) + TORUS_MAJOR ** 2 - TORUS_MINOR ** 2
    grad = 4.0 * s[:, None] * p - 8.0 * TORUS_MAJOR ** 2 * p * np.array([1.0, 0.0, 1.0])
    return t, grad


def _teapot(o, d, t0, base, covered, mesh):
    """Newton on P(u, v) = o + t d for each pixel, from its hit on the fine tessellation."""
    from .render import intersect
    tri = mesh["faces"][base["triangle"][covered]]
    a, b, c = (mesh["positions"][tri[:, i]] for i in range(3))
    _, bary = intersect(np.zeros(3), d, a - o, b - o, c - o)
    puv = np.einsum("kj,kjc->kc", bary, mesh["patch_uv"][tri])
    patch = mesh["patch_uv"][tri[:, 0], 0].astype(int)     # one patch per triangle
    u, v, t = np.clip(puv[:, 1], 0, 1), np.clip(puv[:, 2], 0, 1), t0.copy()
    cps = teapot_control_points()
    for _ in range(NEWTON_STEPS):
        p, du, dv = np.zeros_like(o), np.zeros_like(o), np.zeros_like(o)
        for k in np.unique(patch):
            sel = patch == k
            p[sel], du[sel], dv[sel] = patch_eval(cps[k], u[sel], v[sel])
        F = p - o - t[:, None] * d
        J = np.stack([du, dv, -d], -1)                        # (k, 3, 3)
        ok = np.abs(np.linalg.det(J)) > 1e-14
        step = np.zeros_like(o)
        step[ok] = np.linalg.solve(J[ok], -F[ok][..., None])[..., 0]
        u, v, t = np.clip(u + step[:, 0], 0, 1), np.clip(v + step[:, 1], 0, 1), t + step[:, 2]
    n = np.zeros_like(o)
    for k in np.unique(patch):
        sel = patch == k
        n[sel] = patch_normals(cps[k], u[sel], v[sel])
    return t, n


def truth(scene):
    """Like render.render, but every covered pixel shaded on the exact surface (fragment-style,
    whatever the scene's shading). Returns the same dict."""
    shape = scene["mesh"]["shape"]
    if shape not in FINE_DETAIL:
        raise ValueError(f"no exact surface for {shape!r}")
    fine = _fine({**scene, "shading": "fragment"}, FINE_DETAIL[shape])
    fine_mesh = build_mesh(fine["mesh"])
    base = render(fine, fine_mesh)
    covered = base["mask"] != 0
    w, h = scene["image"]["width"], scene["image"]["height"]
    eye, dirs = camera_rays(scene["camera"], w, h)
    model = model_matrix(scene["transform"])
    inv = np.linalg.inv(model)
    d_world = dirs[covered]
    o = np.broadcast_to(inv[:3, :3] @ eye + inv[:3, 3], d_world.shape)
    d = d_world @ inv[:3, :3].T                               # object space, not unit
    if shape == "sphere":
        t, n_obj = _sphere(o, d)
    elif shape == "plane":
        t, n_obj = _plane(o, d)
    elif shape == "cube":
        t, n_obj = _cube(o, d)
    else:
        t0 = np.einsum("kc,kc->k", base["point"][covered] - eye, d_world)   # unit d_world
        if shape == "torus":
            t, n_obj = _torus(o, d, t0)
        else:
            t, n_obj = _teapot(o, d, t0, base, covered, fine_mesh)
    P = eye + t[:, None] * d_world                            # world, on the exact surface
    N = lighting.normalize(n_obj @ normal_matrix(model).T)
    V = lighting.normalize(eye - P)
    parts = {}
    colour = lighting.shade(fine, P, N, V, parts)
    image_colour = base["colour"].copy()
    image_colour[covered] = colour
    mask = base["mask"].copy()
    unstable = unstable_pixels(branch_distances(fine, parts), covered)
    m = mask[covered]
    m[(m == COVERED) & unstable] = UNSTABLE
    mask[covered] = m
    point, normal = base["point"].copy(), base["normal"].copy()
    point[covered], normal[covered] = P, N
    return {"image": lighting.to_8bit(image_colour), "colour": image_colour, "mask": mask,
            "triangle": base["triangle"], "point": point, "normal": normal}


def teapot_convergence(scene, details=(96, 128)):
    """How many compared pixels change (8-bit) from one teapot tessellation to the next finer."""
    a = render(_fine({**scene, "shading": "fragment"}, details[0]))
    b = render(_fine({**scene, "shading": "fragment"}, details[1]))
    both = (a["mask"] == COVERED) & (b["mask"] == COVERED)
    steps = np.abs(a["image"].astype(int) - b["image"].astype(int)).max(-1)
    return {"details": list(details), "changed_pixels": int((steps[both] > 0).sum()),
            "max_steps": int(steps[both].max()) if both.any() else 0, "compared": int(both.sum())}
