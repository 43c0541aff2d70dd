"""Headless OpenGL through EGL for the reference: pyrender's offscreen context and its rasterizer,
which decides visibility only (which triangle each pixel centre sees; never a shaded value).

Why pyrender's context and not moderngl's: the reference already needs pyrender for visibility,
so the app's shaders (reference/tools/egl_app.py) run in that very EGL context (Mesa llvmpipe on a
machine without a GPU) through PyOpenGL, which pyrender brings: one GL stack and one dependency fewer.
"""
import os

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import numpy as np

from .transforms import model_matrix, projection_matrix, view_matrix

# ---------------------------------------------------------------------------------------------
# The context

_renderer = None


def _no_msaa(target, samples, internalformat, width, height):
    """pyrender allocates 4x multisampled buffers; one sample per pixel is what we compare."""
    from OpenGL import GL
    GL.glRenderbufferStorage(target, internalformat, width, height)


def offscreen(width, height):
    """pyrender's OffscreenRenderer, resized to width x height, multisampling off, its EGL context
    current. One for the whole process, so that compiled programs stay valid across sizes."""
    global _renderer
    import pyrender
    import pyrender.renderer
    pyrender.renderer.glRenderbufferStorageMultisample = _no_msaa
    if _renderer is None:
        _renderer = pyrender.OffscreenRenderer(width, height)
    _renderer.viewport_width, _renderer.viewport_height = width, height
    _renderer._platform.make_current()
    return _renderer


def renderer_info():
    """(GL_RENDERER, GL_VERSION) of the current context, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'."""
    from OpenGL import GL
    offscreen(1, 1)
    return GL.glGetString(GL.GL_RENDERER).decode(), GL.glGetString(GL.GL_VERSION).decode()


# ---------------------------------------------------------------------------------------------
# Visibility: which triangle covers each pixel, from pyrender's rasterizer

def triangle_ids(scene, mesh):
    """(h, w) int64: the index of the triangle seen through each pixel centre, -1 for none.

    pyrender draws the mesh unlit (RenderFlags.FLAT, one sample per pixel, no culling) as a
    triangle soup whose vertex colour spells its triangle index + 1 in 24 bits."""
    import pyrender

    w, h = scene["image"]["width"], scene["image"]["height"]
    faces = mesh["faces"]
    if len(faces) >= 2 ** 24 - 1:
        raise ValueError("more than 2^24 - 2 triangles cannot be told apart in 8-bit RGB")
    positions = mesh["positions"].astype(np.float32)[faces.ravel()]
    ids = np.repeat(np.arange(1, len(faces) + 1), 3)
    colours = np.stack([ids & 255, (ids >> 8) & 255, (ids >> 16) & 255, np.full_like(ids, 255)], 1)
    material = pyrender.MetallicRoughnessMaterial(doubleSided=True, baseColorFactor=[1.0, 1.0, 1.0, 1.0])  # floats: pyrender reads ints as 0..255
    prim = pyrender.Primitive(positions=positions, color_0=colours.astype(np.uint8),
                              mode=pyrender.GLTF.TRIANGLES, material=material)
    projection = projection_matrix(scene["camera"], w, h)

    class Camera(pyrender.camera.Camera):
        def get_projection_matrix(self, width=None, height=None):
            return projection

    pr_scene = pyrender.Scene(bg_color=[0, 0, 0, 0], ambient_light=[0, 0, 0])
    pr_scene.add(pyrender.Mesh([prim]), pose=model_matrix(scene["transform"]))
    pr_scene.add(Camera(znear=scene["camera"]["near"], zfar=scene["camera"]["far"]),
                 pose=np.linalg.inv(view_matrix(scene["camera"])))
    r = offscreen(w, h)
    flags = pyrender.RenderFlags.FLAT | pyrender.RenderFlags.SKIP_CULL_FACES
    colour, _ = r.render(pr_scene, flags=flags)
    c = colour.astype(np.int64)
    return (c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16)) - 1
