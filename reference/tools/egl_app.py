"""The app's own GLSL ES shaders (web/shaders/), headless: assembled as the page assembles them,
compiled in the reference's EGL context (reference/visibility.py: pyrender's, Mesa llvmpipe on a
machine without a GPU) and drawn with exactly the uniforms the page sets, one sample per pixel.
"""
import re

import numpy as np

from ..contract import glsl_defines
from ..geometry import flat_mesh
from ..paths import SHADERS
from ..transforms import shader_defines, uniforms
from ..visibility import offscreen

# Each vertex attribute of shade.vert and the mesh's array that feeds it (web/js/gl/renderer.js the same).
_MESH_ATTRIBUTES = {"a_position": "positions", "a_normal": "normals", "a_centroid": "centroids"}
_INCLUDE = re.compile(r'^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$', re.M)


def shader_source(name, defines=()):
    """The text of web/shaders/<name> as the GPU gets it: each `#include "file"` line replaced by
    that file, then right after the `#version` line the contract's generated #defines
    (web/data/params.json, reference/contract.py) and one `#define NAME` per define. The page
    (web/js/gl/shaders.js) assembles the source the same way."""
    def expand(text):
        return _INCLUDE.sub(lambda m: expand((SHADERS / m.group(1)).read_text(encoding="utf-8")), text)
    text = expand((SHADERS / name).read_text(encoding="utf-8"))
    first, rest = text.split("\n", 1)
    return "\n".join([first] + [f"#define {d}" for d in [*glsl_defines(), *defines]] + [rest])


_LOCATION = re.compile(r"^[ \t]*layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+\w+\s+(\w+)\s*;", re.M)


def attribute_locations(name):
    """{attribute: location} of web/shaders/<name>, as its `layout(location = N) in` lines say:
    the one place that numbers them (web/js/gl/shaders.js attributeLocations reads them too)."""
    return {attr: int(loc) for loc, attr in _LOCATION.findall((SHADERS / name).read_text(encoding="utf-8"))}


# ---------------------------------------------------------------------------------------------
# The app's shaders, headless

def numbered(source):
    """The assembled source with line numbers, as a compile error shows it (the page does the same)."""
    lines = source.split("\n")
    width = len(str(len(lines)))
    return "\n".join(f"{i:>{width}}: {line}" for i, line in enumerate(lines, 1))


def _compile(kind, source, name):
    from OpenGL import GL
    shader = GL.glCreateShader(kind)
    GL.glShaderSource(shader, source)
    GL.glCompileShader(shader)
    if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
        log = GL.glGetShaderInfoLog(shader)
        log = log.decode() if isinstance(log, bytes) else log
        raise RuntimeError(f"{name} does not compile:\n{log}\n{name} as assembled:\n{numbered(source)}")
    return shader


def program(defines=()):
    """Compile and link shade.vert + shade.frag with these defines; returns the GL program."""
    from OpenGL import GL
    vs = _compile(GL.GL_VERTEX_SHADER, shader_source("shade.vert", defines), "shade.vert")
    fs = _compile(GL.GL_FRAGMENT_SHADER, shader_source("shade.frag", defines), "shade.frag")
    prog = GL.glCreateProgram()
    GL.glAttachShader(prog, vs)
    GL.glAttachShader(prog, fs)
    # the attributes' locations are shade.vert's own layout(location = N)
    GL.glLinkProgram(prog)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        raise RuntimeError("shade.vert + shade.frag do not link:\n" + str(GL.glGetProgramInfoLog(prog)))
    return prog


def active_uniforms(prog):
    """{name: (size, GL type)} of a linked program, array names without their [0]."""
    from OpenGL import GL
    out = {}
    for i in range(GL.glGetProgramiv(prog, GL.GL_ACTIVE_UNIFORMS)):
        name, size, kind = GL.glGetActiveUniform(prog, i)
        name = name.decode() if isinstance(name, bytes) else name
        out[name.removesuffix("[0]")] = (int(size), int(kind))
    return out


def set_uniforms(prog, values):
    """Set every uniform in `values` (as transforms.uniforms gives them) by its GL type.
    Returns the names the program has but `values` did not supply (must be none)."""
    from OpenGL import GL
    active = active_uniforms(prog)
    GL.glUseProgram(prog)
    for name, (size, kind) in active.items():
        if name not in values:
            continue
        loc = GL.glGetUniformLocation(prog, name)
        v = values[name]
        if kind == GL.GL_FLOAT_MAT4:
            GL.glUniformMatrix4fv(loc, 1, GL.GL_FALSE, np.asarray(v, np.float32))
        elif kind == GL.GL_FLOAT_MAT3:
            GL.glUniformMatrix3fv(loc, 1, GL.GL_FALSE, np.asarray(v, np.float32))
        elif kind == GL.GL_FLOAT_VEC3:
            GL.glUniform3fv(loc, size, np.asarray(v, np.float32).ravel())
        elif kind == GL.GL_FLOAT_VEC4:
            GL.glUniform4fv(loc, size, np.asarray(v, np.float32).ravel())
        elif kind == GL.GL_FLOAT:
            GL.glUniform1fv(loc, size, np.atleast_1d(np.asarray(v, np.float32)))
        elif kind == GL.GL_INT:
            GL.glUniform1iv(loc, size, np.atleast_1d(np.asarray(v, np.int32)))
        else:
            raise TypeError(f"uniform {name}: GL type {kind:#x} not handled")
    return sorted(set(active) - set(values))


_query = []


def _timer_query():
    """A GL_TIME_ELAPSED query object, or None where the driver has none."""
    from OpenGL import GL
    if not _query:
        try:
            q = GL.glGenQueries(1)
            q = int(q[0]) if hasattr(q, "__len__") else int(q)
            GL.glBeginQuery(GL.GL_TIME_ELAPSED, q)
            GL.glEndQuery(GL.GL_TIME_ELAPSED)
            GL.glGetQueryObjectuiv(q, GL.GL_QUERY_RESULT)   # (PyOpenGL 3.1.0's ui64v is broken)
            _query.append(q)
        except Exception:  # no ARB_timer_query (PyOpenGL raises its own error types)
            _query.append(None)
    return _query[0]


class AppRenderer:
    """Draws scenes with the page's shaders into an RGBA8 framebuffer, one sample per pixel."""

    def __init__(self):
        self._programs = {}

    def _program(self, defines):
        key = tuple(defines)
        if key not in self._programs:
            self._programs[key] = program(defines)
        return self._programs[key]

    def render(self, scene, mesh, frames=1, warmup=0, defines=None):
        """(h, w, 4) uint8, row 0 at the top; alpha 255 where a triangle covers the pixel.

        With frames > 1 it times the draw: after `warmup` untimed frames, each frame is cleared,
        drawn and finished (glFinish), and its wall time kept in self.last_frame_times (s); where
        the driver has timer queries, GL_TIME_ELAPSED also goes to self.last_gpu_times (s)."""
        from OpenGL import GL
        w, h = scene["image"]["width"], scene["image"]["height"]
        offscreen(w, h)
        prog = self._program(shader_defines(scene) if defines is None else defines)
        missing = set_uniforms(prog, uniforms(scene))
        if missing:
            raise RuntimeError(f"uniforms the shaders declare but the scene does not set: {missing}")

        fbo = GL.glGenFramebuffers(1)
        colour_rb, depth_rb = GL.glGenRenderbuffers(2)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour_rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, w, h)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth_rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, w, h)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, colour_rb)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth_rb)

        vao = GL.glGenVertexArrays(1)
        GL.glBindVertexArray(vao)
        if scene["shading"] == "flat":        # every triangle its own corners, centroid, normal
            mesh = flat_mesh(mesh)
        buffers = GL.glGenBuffers(4)
        # each attribute at shade.vert's location for it; a_centroid for a flat mesh only
        locations = attribute_locations("shade.vert")
        attributes = [(a, mesh[key]) for a, key in _MESH_ATTRIBUTES.items() if key in mesh]
        for buffer, (name, data) in zip(buffers, attributes):
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer)
            GL.glBufferData(GL.GL_ARRAY_BUFFER, np.ascontiguousarray(data, np.float32), GL.GL_STATIC_DRAW)
            GL.glEnableVertexAttribArray(locations[name])
            GL.glVertexAttribPointer(locations[name], 3, GL.GL_FLOAT, GL.GL_FALSE, 0, None)
        indices = np.ascontiguousarray(mesh["faces"], np.uint32)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, buffers[3])
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, indices, GL.GL_STATIC_DRAW)

        GL.glViewport(0, 0, w, h)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_MULTISAMPLE)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glColorMask(True, True, True, True)
        bg = scene["image"]["background"]
        times, gpu_times = [], []
        import time
        query = _timer_query()
        for i in range(warmup + frames):
            t0 = time.perf_counter()
            if query is not None and i >= warmup:
                GL.glBeginQuery(GL.GL_TIME_ELAPSED, query)
            GL.glClearColor(bg[0], bg[1], bg[2], 0.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            GL.glDrawElements(GL.GL_TRIANGLES, indices.size, GL.GL_UNSIGNED_INT, None)
            if query is not None and i >= warmup:
                GL.glEndQuery(GL.GL_TIME_ELAPSED)
            GL.glFinish()
            if i >= warmup:
                times.append(time.perf_counter() - t0)
                if query is not None:
                    gpu_times.append(int(GL.glGetQueryObjectuiv(query, GL.GL_QUERY_RESULT)) * 1e-9)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()

        GL.glBindVertexArray(0)
        GL.glDeleteVertexArrays(1, [vao])
        GL.glDeleteBuffers(4, buffers)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(2, [colour_rb, depth_rb])
        self.last_frame_times, self.last_gpu_times = times, gpu_times
        return image
