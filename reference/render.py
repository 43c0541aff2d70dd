"""The float64 reference renderer.

pyrender decides which triangle each pixel centre sees (visibility only, never a shaded value);
then, for every covered pixel at once, the camera ray through the pixel centre is intersected
with that triangle in float64 and the lighting equation (reference/lighting.py) is evaluated:
per pixel on the interpolated, renormalized normal (fragment shading), per vertex, clamped,
and interpolated with the hit point's barycentric (perspective-correct) weights (vertex shading),
or once per triangle (flat shading): at its centroid, on its geometric normal, with V from the
centroid to the eye, one colour over the triangle. The flat inputs are those the GPU receives
(geometry.flat_mesh: the centroid and the object-space face normal, float32), transformed as
shade.vert does (model matrix; inverse transpose, renormalized): mathematically the world
centroid and the unit cross product of the world edges, oriented like the vertex normals.

The reference also marks the pixels that are not fit for a comparison (`mask`):
  COVERED   compared;
  EDGE      within 2 pixels of a silhouette, a self-occlusion or a crease (a jump in geometry);
  UNSTABLE  a hard branch of the equation sits right at the pixel (the spot cone's edge, the
            N.L = 0 gate of the specular term): float32 rounding, or the sub-pixel snap of the
            vertices that GL ES allows a rasterizer, may take the other side; with flat shading
            also a pixel centre within TOL.subpixel of its triangle's edge, where the colour
            jumps and that snap decides which triangle the pixel shows.
"""
import numpy as np

from . import lighting
from .geometry import build_mesh, flat_mesh
from .visibility import triangle_ids
from .tolerance import TOL
from .transforms import camera_rays, model_matrix, normal_matrix, projection_matrix, view_matrix

BACKGROUND, COVERED, EDGE, UNSTABLE = 0, 255, 128, 64


def world_flat(scene, mesh):
    """World-space float64 centroids and unit geometric normals of the triangles as the GPU
    receives them (geometry.flat_mesh, float32 in object space): (m, 3), (m, 3)."""
    flat = flat_mesh(mesh)
    model = model_matrix(scene["transform"])
    c = flat["centroids"][::3].astype(np.float32).astype(np.float64)
    n = flat["normals"][::3].astype(np.float32).astype(np.float64)
    return c @ model[:3, :3].T + model[:3, 3], lighting.normalize(n @ normal_matrix(model).T)


def edge_distances(scene, covered, a, b, c):
    """(k,) distance in pixels from each covered pixel's centre (covered (h, w), row-major order)
    to the nearest edge of its triangle (world corners a, b, c (k, 3)) projected on the image,
    on whichever side of the edge the centre lies."""
    w, h = scene["image"]["width"], scene["image"]["height"]
    vp = projection_matrix(scene["camera"], w, h) @ view_matrix(scene["camera"])

    def pixel(p):
        clip = p @ vp[:, :3].T + vp[:, 3]
        return np.stack([(clip[:, 0] / clip[:, 3] + 1.0) * 0.5 * w, (1.0 - clip[:, 1] / clip[:, 3]) * 0.5 * h], 1)

    rows, cols = np.nonzero(covered)
    q = np.stack([cols + 0.5, rows + 0.5], 1)
    corners = [pixel(a), pixel(b), pixel(c)]
    out = np.full(len(q), np.inf)
    for i in range(3):
        p0, p1 = corners[i], corners[(i + 1) % 3]
        e = p1 - p0
        length = np.sqrt((e * e).sum(1))
        d = np.abs(e[:, 0] * (q[:, 1] - p0[:, 1]) - e[:, 1] * (q[:, 0] - p0[:, 0])) / np.where(length > 0, length, 1.0)
        out = np.minimum(out, np.where(length > 0, d, 0.0))
    return out


def world_mesh(scene, mesh):
    """World-space float64 positions and unit normals of the mesh as the GPU receives it
    (float32 in object space), transformed as shade.vert does: (n, 3), (n, 3)."""
    model = model_matrix(scene["transform"])
    p = mesh["positions"].astype(np.float32).astype(np.float64)
    n = mesh["normals"].astype(np.float32).astype(np.float64)
    world_p = p @ model[:3, :3].T + model[:3, 3]
    world_n = lighting.normalize(n @ normal_matrix(model).T)
    return world_p, world_n


def intersect(origin, dirs, a, b, c):
    """Ray origin (3,) + t dirs (k, 3) against triangles a, b, c (k, 3): t (k,) and the
    barycentric weights (k, 3) of the hit point on each triangle's plane (Moller-Trumbore)."""
    e1, e2 = b - a, c - a
    pvec = np.cross(dirs, e2)
    det = lighting.dot(e1, pvec)
    det = np.where(det == 0, np.finfo(float).tiny, det)
    tvec = origin - a
    u = lighting.dot(tvec, pvec) / det
    qvec = np.cross(tvec, e1)
    v = lighting.dot(dirs, qvec) / det
    t = lighting.dot(e2, qvec) / det
    return t, np.stack([1.0 - u - v, u, v], 1)


def _dilate(m, r):
    """Boolean (h, w) grown by r pixels in every direction (a (2r+1)^2 square)."""
    out = m.copy()
    h, w = m.shape
    pad = np.pad(m, r)
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= pad[r + dy:r + dy + h, r + dx:r + dx + w]
    return out


def _geometric_edges(tri, hit, face_normal, footprint, faces):
    """Boolean (h, w): pixels beside a neighbour that sees another sheet of the surface.

    Two side-by-side covered pixels lie on one continuous sheet when their triangles share a
    vertex, or when each hit point lies (almost) on the other's triangle plane; otherwise the
    pair straddles a silhouette, a self-occlusion or a crease, and both are marked."""
    h, w = tri.shape
    covered = tri >= 0
    edge = np.zeros((h, w), bool)
    for dy, dx in ((0, 1), (1, 0)):
        a = (slice(0, h - dy), slice(0, w - dx))
        b = (slice(dy, h), slice(dx, w))
        ta, tb = tri[a], tri[b]
        both = covered[a] & covered[b]
        jump = covered[a] != covered[b]
        ia, ib = np.where(both, ta, 0), np.where(both, tb, 0)
        shared = (faces[ia][..., :, None] == faces[ib][..., None, :]).any((-1, -2))
        gap = np.abs(((hit[b] - hit[a]) * face_normal[ia]).sum(-1))
        gap = np.maximum(gap, np.abs(((hit[a] - hit[b]) * face_normal[ib]).sum(-1)))
        sheet_break = both & ~shared & (gap > TOL.sheet_gap * np.minimum(footprint[a], footprint[b]))
        edge[a] |= jump | sheet_break
        edge[b] |= jump | sheet_break
    return edge


def render(scene, mesh=None):
    """Render a validated scene. Returns a dict:
    image (h, w, 3) uint8, colour (h, w, 3) float64 in [0, 1], mask (h, w) uint8 (BACKGROUND,
    COVERED, EDGE, UNSTABLE), triangle (h, w) int64 (-1: none), point (h, w, 3) world hit
    points, normal (h, w, 3) world unit normals used for shading (fragment shading; flat: the
    triangle's geometric normal)."""
    mesh = build_mesh(scene["mesh"]) if mesh is None else mesh
    w, h = scene["image"]["width"], scene["image"]["height"]
    tri = triangle_ids(scene, mesh)
    covered = tri >= 0
    world_p, world_n = world_mesh(scene, mesh)
    faces = mesh["faces"]

    eye, dirs = camera_rays(scene["camera"], w, h)
    idx = tri[covered]
    f = faces[idx]                                            # (k, 3) vertex indices
    a, b, c = world_p[f[:, 0]], world_p[f[:, 1]], world_p[f[:, 2]]
    t, bary = intersect(eye, dirs[covered], a, b, c)
    P = eye + t[:, None] * dirs[covered]                      # (k, 3) world hit points
    V = lighting.normalize(eye - P)                           # towards the eye

    unstable = np.zeros(len(idx), bool)
    if scene["shading"] == "fragment":
        N = lighting.normalize(np.einsum("kj,kjc->kc", bary, world_n[f]))
        parts = {}
        colour = lighting.shade(scene, P, N, V, parts)
        unstable = unstable_pixels(branch_distances(scene, parts), covered)
    elif scene["shading"] == "flat":
        centroid, face_n = world_flat(scene, mesh)
        seen = np.unique(idx)                                 # the triangles seen at all
        parts = {}
        face_colour = np.zeros((len(faces), 3))
        face_colour[seen] = lighting.shade(scene, centroid[seen], face_n[seen],
                                           lighting.normalize(eye - centroid[seen]), parts)
        face_unstable = np.zeros(len(faces), bool)
        for q in branch_distances(scene, parts):   # one value per triangle: no raster in it
            face_unstable[seen] |= np.abs(q) < TOL.branch
        colour = face_colour[idx]
        unstable = face_unstable[idx] | (edge_distances(scene, covered, a, b, c) < TOL.subpixel)
        N = face_n[idx]
    else:
        used = np.unique(f)                                   # the vertices seen at all
        Vv = lighting.normalize(eye - world_p[used])
        parts = {}
        vertex_colour = np.zeros((len(world_p), 3))
        vertex_colour[used] = lighting.shade(scene, world_p[used], world_n[used], Vv, parts)
        vertex_unstable = np.zeros(len(world_p), bool)
        for q in branch_distances(scene, parts):   # vertices do not move with the raster
            vertex_unstable[used] |= np.abs(q) < TOL.branch
        colour = np.einsum("kj,kjc->kc", bary, vertex_colour[f])
        unstable = vertex_unstable[f].any(1)
        N = lighting.normalize(np.einsum("kj,kjc->kc", bary, world_n[f]))

    bg = np.asarray(scene["image"]["background"], np.float64)
    image_colour = np.broadcast_to(bg, (h, w, 3)).copy()
    image_colour[covered] = np.clip(colour, 0.0, 1.0)

    hit = np.zeros((h, w, 3))
    hit[covered] = P
    normal = np.zeros((h, w, 3))
    normal[covered] = N
    face_normal = lighting.normalize(np.cross(world_p[faces[:, 1]] - world_p[faces[:, 0]],
                                              world_p[faces[:, 2]] - world_p[faces[:, 0]]))
    tan_half = np.tan(np.radians(scene["camera"]["fov_y"]) / 2.0)
    footprint = np.zeros((h, w))
    footprint[covered] = t * 2.0 * tan_half / h               # world size of a pixel there
    edges = _dilate(_geometric_edges(tri, hit, face_normal, footprint, faces), TOL.edge_margin)

    mask = np.full((h, w), BACKGROUND, np.uint8)
    mask[covered] = COVERED
    unstable_img = np.zeros((h, w), bool)
    unstable_img[covered] = unstable
    mask[covered & unstable_img] = UNSTABLE
    mask[covered & edges] = EDGE
    return {"image": lighting.to_8bit(image_colour), "colour": image_colour, "mask": mask,
            "triangle": tri, "point": hit, "normal": normal}


def branch_distances(scene, parts):
    """How far each point is from flipping a hard branch of the equation: a list of (k,) arrays,
    one per branch in use, of (quantity - threshold): the spot cone's s - cos(cutoff), N.L at
    the specular gate (where a highlight can switch on or off), and |L + V| where Blinn-Phong's
    halfway vector turns undefined (L = -V: its direction swings with any rounding)."""
    out = []
    spec_on = scene["terms"]["specular"] and any(v > 0 for v in scene["material"]["specular"])
    for light, NdotL, s, lv in zip(scene["lights"], parts["NdotL"], parts["spot_s"], parts["halfway"]):
        if s is not None:
            out.append(s - lighting.cos_cutoff(light))
        if spec_on and any(v > 0 for v in light["specular"]):
            out.append(NdotL)
        if lv is not None:
            out.append(lv)
    return out


def unstable_pixels(distances, covered):
    """(k,) bool over the covered pixels: a branch is within reach of a tiny change of the
    inputs. Beside float32 rounding (TOL.branch), a rasterizer may snap vertices to a 1/16-pixel
    grid (GL ES 3.0 asks for at least 4 sub-pixel bits), which moves every sample by up to
    TOL.subpixel pixels across the triangle: so the margin grows with the quantity's change
    from one pixel to the next."""
    h, w = covered.shape
    out = np.zeros(int(covered.sum()), bool)
    for q in distances:
        img = np.zeros((h, w))
        img[covered] = q
        grad = np.zeros((h, w))
        for dy, dx in ((0, 1), (1, 0)):
            a, b = (slice(0, h - dy), slice(0, w - dx)), (slice(dy, h), slice(dx, w))
            step = np.where(covered[a] & covered[b], np.abs(img[b] - img[a]), 0.0)
            grad[a] = np.maximum(grad[a], step)
            grad[b] = np.maximum(grad[b], step)
        out |= np.abs(q) < TOL.branch + TOL.subpixel * grad[covered]
    return out
