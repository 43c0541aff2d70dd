"""Every tolerance of the project, in one place (after trimesh's `tol`)."""
from types import SimpleNamespace

TOL = SimpleNamespace(
    # Image comparison (the contract of the golden tests), per channel in 8-bit steps:
    within_steps=1,           # a pixel "agrees" when every channel is within 1/255 ...
    min_share_within=0.999,   # ... and at least 99.9 % of the compared pixels agree,
    max_steps=2,              # ... and none is off by more than 2/255;
    min_iou=0.99,             # covered-pixel sets agree on at least 99 % (intersection / union).
    # What the reference leaves out of the comparison:
    edge_margin=2,            # pixels this close to a silhouette, self-occlusion or crease;
    sheet_gap=0.5,            # neighbours whose hit points leave each other's plane by this many
                              # pixel footprints (and whose triangles share no vertex) break a sheet;
    branch=1e-4,              # a branch of the equation decided by less than this (cosine units),
    subpixel=1.0 / 16.0,      # ... or by less than its change over this much of a pixel: the
                              # vertex snap a GL ES 3.0 rasterizer may make (4 sub-pixel bits).
    # Geometry: JavaScript and NumPy build the same float64 meshes, compared after float32.
    geometry_atol=1e-6,
    # Closed-form checks of the reference.
    closed_form=1e-12,
)
