"""The page's shaders against the golden images, headless through EGL and in Chromium.

Tolerance (reference/tolerance.py): on the pixels the reference marks as compared, at least
99.9 % within 1/255 and none beyond 2/255 per channel; covered-pixel sets agree on >= 99 % IoU."""
import numpy as np
import pytest

from conftest import SCENE_FILES, assert_matches_golden
from reference.scene import load_scene
from reference.transforms import shader_defines, uniforms


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_app_egl_matches_golden(path, app_renderer):
    """The general shader, as build.py render --engine app draws it."""
    from reference.geometry import build_mesh
    scene = load_scene(path)
    assert_matches_golden(app_renderer.render(scene, build_mesh(scene["mesh"])), path, "app")


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_specialized_shader_matches_golden(path, app_renderer):
    """The shader specialized to the scene (only its light types and terms compiled in), as the
    page draws it: the same picture."""
    from reference.geometry import build_mesh
    scene = load_scene(path)
    image = app_renderer.render(scene, build_mesh(scene["mesh"]), defines=shader_defines(scene, True))
    assert_matches_golden(image, path, "specialized")


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.stem for p in SCENE_FILES])
def test_browser_matches_golden(path, browser, scene_page):
    browser.console_errors.clear()
    actual = scene_page(path)
    # The page set exactly the uniforms the Python harness sets (float64 before the GPU).
    page = browser.page.evaluate("window.lightingExplorer.uniforms")
    ours = uniforms(load_scene(path))
    assert sorted(page) == sorted(ours)
    for name in ours:
        np.testing.assert_allclose(np.asarray(page[name], float), np.asarray(ours[name], float),
                                   rtol=0, atol=1e-12, err_msg=name)
    page_defines = browser.page.evaluate("""async () => (await import('./js/gl/uniforms.js'))
        .shaderDefines(window.lightingExplorer.scene, true)""")
    assert page_defines == shader_defines(load_scene(path), True)
    assert browser.console_errors == []
    assert_matches_golden(actual, path, "browser")
