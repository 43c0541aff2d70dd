"""The GLSL files, the uniforms the harness and the page set, and the parameter file agree."""
import re

import pytest

from reference.tools import egl_app as gl
from reference.paths import SHADERS
from reference.contract import glsl_defines
from reference.scene import load_params, parse_scene
from reference.transforms import shader_defines, uniforms


def declared_uniforms():
    names = set()
    for f in SHADERS.glob("*"):
        names |= set(re.findall(r"^\s*uniform\s+\w+\s+(\w+)", f.read_text(), re.M))
    return names


def params_uniforms():
    params = load_params()
    names = set(params["uniforms_from_code"])

    def walk(spec):
        for f in spec.get("fields", []) + ([spec["item"]] if "item" in spec else []):
            names.update(v for k, v in f.items() if k in ("uniform", "count_uniform"))
            names.update(f.get("uniforms", []))      # a product made on the CPU (I_a k_a, ...)
            walk(f)
    walk(params["scene"])
    return names


def test_glsl_uniforms_params_and_harness_agree():
    scene_uniforms = set(uniforms(parse_scene({})))
    page_only = set(load_params()["page_only_uniforms"])
    assert declared_uniforms() == params_uniforms() | page_only
    assert params_uniforms() == scene_uniforms
    assert not page_only & scene_uniforms


@pytest.mark.parametrize("defines", [(), ("SHADING_VERTEX",), ("PROBE",)], ids=["fragment", "vertex", "probe"])
def test_shaders_compile_and_every_active_uniform_is_set(egl, defines):
    egl.offscreen(8, 8)
    prog = gl.program(defines)
    active = gl.active_uniforms(prog)
    assert active, "the program has no active uniforms"
    probe = {"u_probeOutput": 0, "u_probeLight": 0} if "PROBE" in defines else {}
    assert gl.set_uniforms(prog, {**uniforms(parse_scene({})), **probe}) == []
    # ... and a missing one is reported, as ogl warns on an unsupplied uniform
    values = {**uniforms(parse_scene({})), **probe}
    del values["u_shininess"]
    assert gl.set_uniforms(prog, values) == ["u_shininess"]


def test_shader_source_assembly():
    text = gl.shader_source("shade.frag", ["SHADING_VERTEX"])
    lines = text.split("\n")
    contract = [f"#define {d}" for d in glsl_defines()]
    assert lines[0] == "#version 300 es"
    assert lines[1:1 + len(contract)] == contract and "#define MAX_LIGHTS 8" in contract
    assert lines[1 + len(contract)] == "#define SHADING_VERTEX"
    assert "#include" not in text and "vec3 shade(vec3 P, vec3 N, vec3 V)" in text
    assert "precision highp float;" in text


def test_a_compile_error_shows_the_assembled_source_with_line_numbers(app_renderer):
    with pytest.raises(RuntimeError) as e:
        gl.program(["SPECULAR_MODEL no_such_thing"])
    text = str(e.value)
    assert "shade.frag does not compile" in text or "shade.vert does not compile" in text
    assert "as assembled:" in text and "  1: #version 300 es" in text
    assert re.search(r"\n *\d+: vec3 shade\(vec3 P, vec3 N, vec3 V\) \{", text)


def test_specialized_defines_unroll_the_lights_with_constant_types():
    scene = parse_scene({"lights": [{"type": "point"}, {"type": "spot"}], "specular_model": "phong",
                         "terms": {"emission": False}})
    defines = shader_defines(scene, specialized=True)
    assert "SPECULAR_MODEL SPECULAR_PHONG" in defines and "TERM_EMISSION" not in defines
    assert "TERM_AMBIENT" in defines and "TERM_DIFFUSE" in defines and "TERM_SPECULAR" in defines
    add = next(d for d in defines if d.startswith("ADD_EACH_LIGHT("))
    assert add == ("ADD_EACH_LIGHT(colour, P, N, V) colour += lightColour(0, LIGHT_POINT, P, N, V);"
                   " colour += lightColour(1, LIGHT_SPOT, P, N, V);")
    assert shader_defines(parse_scene({"shading": "vertex"})) == ["SHADING_VERTEX"]


def test_the_shader_reads_in_the_lectures_order():
    """What arrives from the light, then what the surface does, then what needs no light; no
    `if (true)` tricks; the model's unused vector is not computed in the routine itself."""
    text = (SHADERS / "lighting.glsl").read_text()
    order = [text.index(s) for s in ("// 1. What arrives at P from light i", "// 2. What the surface does with it",
                                     "// 3. What needs no light", "vec3 shade(vec3 P, vec3 N, vec3 V)")]
    assert order == sorted(order)
    assert "if (true)" not in text and "if (false)" not in text
    body = text[text.index("LightTerms shadeLight("):text.index("vec3 lightSum(")]
    assert "reflected(" not in body and "halfway(" not in body   # only specularFactor asks for R or H
    for name in re.findall(r"[\w/.-]+\.(?:js|py|glsl|vert|frag|json)\b", text):
        assert (SHADERS.parent.parent / name).exists() or (SHADERS / name).exists(), name


def test_visibility_pass_has_one_sample_per_pixel(egl):
    """Every covered pixel names a real triangle: with multisampling its ID colours would blend."""
    from reference.geometry import icosphere
    scene = parse_scene({"mesh": {"shape": "sphere", "detail": 2}, "image": {"width": 96, "height": 96}})
    mesh = icosphere(2)
    ids = egl.triangle_ids(scene, mesh)
    covered = ids >= 0
    assert 0.2 < covered.mean() < 0.6
    assert ids.max() < len(mesh["faces"])
    # back faces count too (no culling): the sphere seen from inside still covers everything
    inside = parse_scene({"mesh": {"shape": "sphere", "detail": 2}, "camera": {"eye": [0, 0, 0.1]},
                          "image": {"width": 32, "height": 32}})
    assert (egl.triangle_ids(inside, mesh) >= 0).all()


def test_app_renders_alpha_coverage(app_renderer):
    from reference.geometry import icosphere
    scene = parse_scene({"image": {"width": 64, "height": 48, "background": [0, 0, 1]}})
    img = app_renderer.render(scene, icosphere(2))
    assert img.shape == (48, 64, 4)
    assert (img[0, 0] == [0, 0, 255, 0]).all()          # background, uncovered
    assert img[24, 32, 3] == 255 and img[24, 32, 0] > 0  # the sphere's centre, lit
