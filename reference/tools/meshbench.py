"""A figure, not a test: how long the page takes to parse (in its worker) and upload a
1M-triangle mesh file, binary STL and OBJ, here. `python -m reference.tools.meshbench [--triangles N]`.

The mesh: a torus grid of 1000 x 500 quads (exactly 1,000,000 triangles, 500,000 positions),
written by trimesh into output/meshbench/. Parse: loadMeshFile (web/js/mesh/file.js in
mesh/worker.js) from the file's ArrayBuffer to the mesh back on the main thread. Upload: float32
positions and normals and uint32 indices into WebGL2 buffers, one draw, one pixel read back.
"""
import argparse
import math
import time

import numpy as np

from .browser import Browser
from ..mesherrors import LIMITS
from ..paths import OUTPUT

PAGE_TIMING = """async ([name, limits, repeats]) => {
    const { loadMeshFile } = await import('./js/mesh/file.js');
    const bytes = await (await fetch('scenes/' + name)).arrayBuffer();
    const parse = [];
    let mesh;
    for (let i = 0; i < repeats; i++) {
        const copy = bytes.slice(0);
        const t0 = performance.now();
        mesh = await loadMeshFile(copy, name, limits);
        parse.push(performance.now() - t0);
    }
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 64;
    const gl = canvas.getContext('webgl2');
    const t1 = performance.now();
    for (const [target, data] of [[gl.ARRAY_BUFFER, new Float32Array(mesh.positions)],
                                  [gl.ARRAY_BUFFER, new Float32Array(mesh.normals)],
                                  [gl.ELEMENT_ARRAY_BUFFER, mesh.faces]]) {
        gl.bindBuffer(target, gl.createBuffer());
        gl.bufferData(target, data, gl.STATIC_DRAW);
    }
    const vs = gl.createShader(gl.VERTEX_SHADER), fs = gl.createShader(gl.FRAGMENT_SHADER);
    gl.shaderSource(vs, '#version 300 es\\nin vec3 a_position; void main() { gl_Position = vec4(0.5 * a_position, 1.0); }');
    gl.shaderSource(fs, '#version 300 es\\nprecision highp float; out vec4 o; void main() { o = vec4(1.0); }');
    gl.compileShader(vs); gl.compileShader(fs);
    const prog = gl.createProgram();
    gl.attachShader(prog, vs); gl.attachShader(prog, fs); gl.linkProgram(prog); gl.useProgram(prog);
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(mesh.positions), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0); gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    gl.drawElements(gl.TRIANGLES, mesh.faces.length, gl.UNSIGNED_INT, 0);
    gl.readPixels(32, 32, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    const upload = performance.now() - t1;
    return {parse, upload, triangles: mesh.faces.length / 3, vertices: mesh.positions.length / 3,
            renderer: gl.getParameter(gl.RENDERER)};
}"""


def torus_grid(big, small):
    """positions (big * small, 3), faces (2 * big * small, 3): a torus, radii 1 and 0.4."""
    u = 2 * math.pi * np.arange(big) / big
    w = 2 * math.pi * np.arange(small) / small
    ring = 1 + 0.4 * np.cos(w)[None, :]
    pos = np.stack([ring * np.cos(u)[:, None], np.broadcast_to(0.4 * np.sin(w), (big, small)),
                    -ring * np.sin(u)[:, None]], -1).reshape(-1, 3)
    i, j = (a.ravel() for a in np.meshgrid(np.arange(big), np.arange(small), indexing="ij"))
    a, b = i * small + j, (i + 1) % big * small + j
    c, d = (i + 1) % big * small + (j + 1) % small, i * small + (j + 1) % small
    return pos, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def main(argv=None):
    import trimesh
    from .meshfile import load_mesh_file
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    folder = OUTPUT / "meshbench"
    folder.mkdir(parents=True, exist_ok=True)
    m = trimesh.Trimesh(*torus_grid(1000, 500), process=False)
    (folder / "torus-1m.stl").write_bytes(trimesh.exchange.stl.export_stl(m))
    (folder / "torus-1m.obj").write_text(trimesh.exchange.obj.export_obj(m, include_normals=False))
    with Browser(folder) as b:
        b.open()
        for name in ("torus-1m.stl", "torus-1m.obj"):
            size = (folder / name).stat().st_size
            r = b.page.evaluate(PAGE_TIMING, [name, LIMITS, args.repeats])
            t0 = time.perf_counter()
            load_mesh_file(folder / name)
            py = time.perf_counter() - t0
            print(f"{name}: {size / 2 ** 20:.1f} MiB, {r['triangles']} triangles, {r['vertices']} vertices; "
                  f"page parse (worker) median {sorted(r['parse'])[len(r['parse']) // 2]:.0f} ms "
                  f"(all {', '.join(f'{t:.0f}' for t in r['parse'])}); upload + first draw {r['upload']:.0f} ms "
                  f"({r['renderer']}); Python (trimesh + rules) {1000 * py:.0f} ms")


if __name__ == "__main__":
    main()
