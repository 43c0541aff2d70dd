"""The exercise "write the shader" (web/js/exercises/shader.js), through the real controls: the
student types a function of the lighting routine; a right one passes the check against the
project's shader, each of the contract's pitfalls gets its name, a syntax error its own line, a
NaN and a long loop their messages (and the page draws again), and the code survives a reload,
its file and a link (which runs nothing before the student presses the button)."""
import json

import numpy as np
import pytest

from reference.paths import WEB

from helpers import pixels, state

# Right solutions, written here (not the page's): each as a student might.
RIGHT = {
    "diffuse": "float diffuseFactor(vec3 N, vec3 L) {\nfloat c = dot(N, L);\nreturn c > 0.0 ? c : 0.0;\n}",
    "phong": ("float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {\nif (NdotL <= 0.0) return 0.0;\n"
              "float c = max(dot(reflect(-L, N), V), 0.0);\nif (u_shininess == 0.0) return 1.0;\n"
              "return c > 0.0 ? pow(c, u_shininess) : 0.0;\n}"),
    "blinn": ("float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {\nvec3 h = L + V;\n"
              "if (NdotL <= 0.0 || dot(h, h) == 0.0) return 0.0;\nfloat c = max(dot(N, normalize(h)), 0.0);\n"
              "if (u_shininess == 0.0) return 1.0;\nreturn c > 0.0 ? pow(c, u_shininess) : 0.0;\n}"),
    "attenuation": "float attenuation(float d, vec3 c) {\nfloat q = c.x + c.y * d + c.z * d * d;\nreturn q < 1.0 ? 1.0 : 1.0 / q;\n}",
    "spot": ("float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent) {\nif (cosCutoff <= -1.0) return 1.0;\n"
             "float s = dot(-L, D);\nif (s < cosCutoff) return 0.0;\nif (exponent == 0.0) return 1.0;\n"
             "return s > 0.0 ? pow(s, exponent) : 0.0;\n}"),
    "sum": ("vec3 shade(vec3 P, vec3 N, vec3 V) {\nvec3 n = normalize(N);\nvec3 sum = u_emission + u_globalAmbientProduct;\n"
            "for (int i = 0; i < MAX_LIGHTS; i++) {\nif (i >= u_lightCount) break;\n"
            "LightTerms t = shadeLight(i, u_lightType[i], P, n, V);\nsum += lightSum(t);\n}\n"
            "return clamp(sum, 0.0, 1.0);\n}"),
}

# Each pitfall of the contract as a student types it, in the exercise where it is made.
PITFALLS = [
    ("phong", "no-gate", "float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {\n"
     "float c = max(dot(reflect(-L, N), V), 0.0);\nif (u_shininess == 0.0) return 1.0;\nreturn c > 0.0 ? pow(c, u_shininess) : 0.0;\n}"),
    ("phong", "raw-pow", "float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {\n"
     "if (NdotL <= 0.0) return 0.0;\nreturn pow(dot(2.0 * NdotL * N - L, V), u_shininess);\n}"),
    ("blinn", "no-zero-check", "float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {\n"
     "if (NdotL <= 0.0) return 0.0;\nvec3 H = normalize(L + V);\nreturn pow(dot(N, H), u_shininess);\n}"),
    ("attenuation", "uncapped", "float attenuation(float d, vec3 c) {\nreturn 1.0 / (c.x + c.y * d + c.z * d * d);\n}"),
    ("sum", "unnormalized", "vec3 shade(vec3 P, vec3 N, vec3 V) {\nvec3 sum = u_emission + u_globalAmbientProduct;\n"
     "for (int i = 0; i < MAX_LIGHTS; i++) {\nif (i >= u_lightCount) break;\n"
     "LightTerms t = shadeLight(i, u_lightType[i], P, N, V);\nsum += lightSum(t);\n}\nreturn clamp(sum, 0.0, 1.0);\n}"),
]


@pytest.fixture(scope="module")
def shader_page(browser):
    """One page for the module: the explorer in Italian with the exercise open (the tab's click)."""
    page = browser.page
    page.set_viewport_size({"width": 1280, "height": 720})
    page.goto("about:blank")
    page.goto(browser.url + "index.html#lang=it")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    page.click("#exercises-button")
    page.click("#exercise-tab-shader")
    page.wait_for_selector("#shader-code")
    return page


def type_code(page, text):
    """Replace the editor's text by typing it, key by key."""
    page.click("#shader-code")
    page.keyboard.press("Control+A")
    page.keyboard.press("Delete")
    page.keyboard.type(text)


def check(page):
    """Press "verifica" and wait for its verdict: (verdict, the verdict's text, the hint)."""
    page.click("#shader-check")
    page.wait_for_function("document.querySelector('#shader-result').dataset.verdict", timeout=120000)
    return (page.get_attribute("#shader-result", "data-verdict"), page.text_content("#shader-verdict"),
            page.text_content("#shader-hint"))


@pytest.mark.parametrize("task", list(RIGHT))
def test_a_right_solution_typed_passes(shader_page, task):
    page = shader_page
    page.select_option("#shader-task", task)
    type_code(page, RIGHT[task])
    page.wait_for_function("document.querySelector('#shader-compile').textContent.includes('Compila')")
    verdict, text, hint = check(page)
    assert (verdict, hint) == ("pass", ""), text
    assert "Giusto" in text


@pytest.mark.parametrize("task,pitfall,code", PITFALLS, ids=[p[1] for p in PITFALLS])
def test_each_pitfall_typed_gets_its_named_hint(shader_page, task, pitfall, code):
    page = shader_page
    page.select_option("#shader-task", task)
    type_code(page, code)
    verdict, text, hint = check(page)
    assert verdict in ("miss", "nan"), text
    assert page.get_attribute("#shader-hint", "data-pitfall") == pitfall
    assert "errore tipico" in hint
    # the difference and the worst pixel's terms, yours beside the reference's
    assert page.locator("#shader-diff").is_visible()
    assert page.locator("#shader-terms tr").count() >= 3


def test_a_forgotten_max_shows_the_negative_diffuse_term(shader_page):
    page = shader_page
    page.select_option("#shader-task", "diffuse")
    type_code(page, "float diffuseFactor(vec3 N, vec3 L) {\nreturn dot(N, L);\n}")
    verdict, text, hint = check(page)
    assert verdict == "miss", text
    assert "fattore diffuso" in hint and "-" in hint.split("vale")[1].split(",")[0], hint
    assert "N·L" in hint
    rows = page.locator("#shader-terms tr.off th").all_text_contents()
    assert any("fattore diffuso" in r for r in rows), rows


def test_a_syntax_error_is_shown_on_the_students_own_line(shader_page):
    page = shader_page
    page.select_option("#shader-task", "diffuse")
    type_code(page, "float diffuseFactor(vec3 N, vec3 L) {\nfloat c = dot(N, L);\nreturn max(c 0.0);\n}")
    # the page compiles as it is typed: the list is the whole text's once it names line 3 (under load
    # a compile of the text half typed showed its own error first)
    page.wait_for_function("(document.querySelector('#shader-errors li') || {}).textContent?.startsWith('riga 3:')")
    errors = page.locator("#shader-errors li").all_text_contents()
    assert errors and errors[0].startswith("riga 3:"), errors
    assert "sintassi" in errors[0], errors
    assert page.text_content(".shader-lines").split("\n")[2].strip() == "✗3"
    verdict, text, _ = check(page)
    assert verdict == "compile"
    type_code(page, "float diffuseFactor(vec3 N, vec3 L) {\nreturn max(dot(N, L), 0.0) + k;\n}")
    page.wait_for_function("(document.querySelector('#shader-errors li') || {}).textContent?.includes('«k»')")
    errors = page.locator("#shader-errors li").all_text_contents()
    assert errors[0].startswith("riga 2:") and "«k» non è dichiarato" in errors[0], errors


def test_a_nan_gets_its_message_and_the_page_draws_again(shader_page):
    page = shader_page
    before = pixels(page)
    page.select_option("#shader-task", "diffuse")
    type_code(page, "float diffuseFactor(vec3 N, vec3 L) {\nfloat z = dot(N, L) - 2.0;\nreturn sqrt(z);\n}")
    verdict, text, _ = check(page)
    assert verdict == "nan" and "NaN" in text, text
    page.wait_for_timeout(300)
    assert np.array_equal(pixels(page), before)
    page.keyboard.press("Escape")
    page.locator("#view").focus()
    page.keyboard.press("d")                      # the diffuse term off: the view draws anew
    page.wait_for_timeout(300)
    assert state(page)["terms"]["diffuse"] is False
    assert not np.array_equal(pixels(page), before)
    page.keyboard.press("d")


# Code that is NaN at part of the surface only: per pixel where N.L < 0 (scene 1), and only at a
# vertex right at the light, d = 0 (the scene lit per vertex).
PARTIAL_NANS = [
    ("diffuse", "float diffuseFactor(vec3 N, vec3 L) {\nfloat c = dot(N, L);\nreturn sqrt(c) * sqrt(c);\n}"),
    ("attenuation", "float attenuation(float d, vec3 c) {\nfloat q = c.x + c.y * d + c.z * d * d;\nreturn min(1.0, d / (d * q));\n}"),
]


@pytest.mark.parametrize("task,code", PARTIAL_NANS, ids=[t for t, _ in PARTIAL_NANS])
def test_a_nan_names_a_pixel_where_the_table_shows_yours_nan_and_the_reference_not(shader_page, task, code):
    """The pixel the NaN message names is one where the table under it (the probe at that pixel,
    and for a scene lit per vertex the picture's colour there) shows NaN in yours, a number in the reference's."""
    page = shader_page
    page.select_option("#shader-task", task)
    type_code(page, code)
    verdict, text, _ = check(page)
    assert verdict == "nan", text
    xy = text.split("pixel (")[1].split(")")[0]
    assert page.text_content("#shader-terms caption") == f"Al pixel ({xy}), termine per termine"
    rows = page.eval_on_selector_all("#shader-terms tr", "rs => rs.map(r => [...r.cells].map(c => c.textContent))")
    assert any("NaN" in yours and "NaN" not in ref for _, yours, ref in rows[1:]), rows
    assert not any("NaN" in ref for _, _, ref in rows[1:]), rows
    # the picture of yours shows that pixel as a NaN (magenta), and its note says what magenta is
    x, y = (int(c) for c in xy.split(","))
    rgb = page.evaluate(f"Array.from(document.querySelector('#shader-diff').getContext('2d').getImageData({x}, {y}, 1, 1).data.slice(0, 3))")
    assert rgb == [255, 0, 255], rgb
    assert "magenta i NaN" in page.text_content("#shader-diff-note")


def test_a_long_loop_gets_its_message_and_the_page_draws_again(shader_page):
    page = shader_page
    before = pixels(page)
    page.select_option("#shader-task", "diffuse")
    type_code(page, "float diffuseFactor(vec3 N, vec3 L) {\nfloat s = 0.0;\n"
              "for (int k = 0; k < 2000000000; k++) { s += sin(s + float(k)); }\n"
              "return max(dot(N, L), 0.0) + (s == 12345.678 ? 1.0 : 0.0);\n}")
    verdict, text, _ = check(page)
    assert verdict == "loop" and "ciclo" in text, text
    page.wait_for_timeout(300)
    assert np.array_equal(pixels(page), before)
    type_code(page, RIGHT["diffuse"])             # and the exercise goes on: a check runs again
    assert check(page)[0] == "pass"


def test_a_lost_context_mid_exercise_comes_back_and_the_check_runs_again(shader_page):
    page = shader_page
    before = pixels(page)
    restored = page.evaluate("window.lightingExplorer.restored")
    page.evaluate("window.__lose = window.lightingExplorer.renderer.gl.getExtension('WEBGL_lose_context'); window.__lose.loseContext()")
    page.select_option("#shader-task", "diffuse")
    type_code(page, RIGHT["diffuse"])
    verdict, text, _ = check(page)
    assert verdict == "lost", text
    page.evaluate("window.__lose.restoreContext()")
    page.wait_for_function(f"window.lightingExplorer.restored === {restored + 1}")
    page.wait_for_timeout(300)
    assert np.array_equal(pixels(page), before)
    assert check(page)[0] == "pass"


def test_the_code_survives_a_reload_round_trips_through_its_file_and_a_link(browser, shader_page, tmp_path):
    page = shader_page
    page.select_option("#shader-task", "spot")
    mine = "float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent) {\n// mine\nreturn 0.5;\n}"
    type_code(page, mine)
    # the file: downloaded, the editor changed, loaded back
    with page.expect_download() as got:
        page.click("#shader-download")
    path = tmp_path / "mine.glsl"
    got.value.save_as(path)
    page.select_option("#shader-task", "diffuse")
    page.set_input_files("#shader-file", str(path))
    # the file is read asynchronously (File.text()): its task comes with it
    page.wait_for_function("document.querySelector('#shader-task').value === 'spot'", timeout=10000)
    assert page.input_value("#shader-code") == mine
    # the link: its address carries the code; opened, nothing of it runs before the button
    page.click("#shader-link")
    link = page.input_value("#shader-link-text")
    assert "shader=spot." in link
    type_code(page, "float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent) {\nreturn 1.0;\n}")
    page.goto("about:blank")
    page.goto(link)
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready", timeout=60000)
    if not page.locator("#shader-code").is_visible():
        page.click("#exercises-button")
        page.click("#exercise-tab-shader")
    page.wait_for_selector("#shader-link-load")
    # the reload kept the last code typed; the link's waits for its button
    assert page.input_value("#shader-code").endswith("return 1.0;\n}")
    page.click("#shader-link-load")
    assert page.input_value("#shader-code") == mine
    assert page.locator("#shader-link-box").is_hidden()


def test_a_link_over_the_limit_is_refused(shader_page):
    page = shader_page
    limit = page.evaluate("window.lightingExplorer.exercises.shader.LINK_LIMIT")
    type_code(page, "float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent) {\nreturn 1.0;\n}\n// ")
    page.keyboard.insert_text("x" * limit)       # a long comment, pasted
    page.click("#shader-link")
    assert "al massimo" in page.input_value("#shader-link-text")


WORDS = {lang: json.loads((WEB / "i18n" / f"{lang}.json").read_text()) for lang in ("it", "en")}


@pytest.mark.parametrize("lang", ["it", "en"])
def test_the_specular_starters_say_what_the_check_holds_them_to(lang):
    """The lecture writes (R·V)^n and (H·N)^n without the unlit side; the check holds a solution to
    the project's shader, which gives no highlight where N·L <= 0 (and Blinn-Phong none where
    L + V = 0). A student's trial wrote the lecture's formula and was refused for a rule no comment
    had stated: each specular starter says it."""
    assert "N·L ≤ 0" in WORDS[lang]["shaderStart.phong"]
    assert "N·L ≤ 0" in WORDS[lang]["shaderStart.blinn"] and "L + V = 0" in WORDS[lang]["shaderStart.blinn"]


def editor_geometry(page):
    """The editor's text box and its gutter: their boxes, how far the text reaches beyond the box,
    the scroll positions and the line height."""
    return page.evaluate("""() => {
        const code = document.getElementById('shader-code'), lines = code.parentElement.querySelector('.shader-lines');
        const box = (e) => { const r = e.getBoundingClientRect(); return { left: r.left, right: r.right, top: r.top }; };
        return { code: box(code), lines: box(lines), hidden: code.scrollWidth - code.clientWidth,
                 scrollLeft: code.scrollLeft, scrollTop: code.scrollTop, linesTop: lines.scrollTop,
                 linesReach: lines.scrollHeight - lines.clientHeight, codeReach: code.scrollHeight - code.clientHeight };
    }""")


@pytest.mark.parametrize("size", [(1366, 768), (1024, 768)], ids=["laptop", "tablet"])
def test_the_starter_code_fits_the_editor_and_speaks_the_pages_language(shader_page, size):
    """At a laptop's 1366x768 and a tablet's 1024x768, in Italian: every exercise's starter code
    is whole in the editor (no line cut at its right edge; on the laptop the shown answer too), its comments are Italian words from the
    word files (the code's identifiers stay GLSL's), and they follow the language."""
    page = shader_page
    page.set_viewport_size({"width": size[0], "height": size[1]})
    try:
        for task in RIGHT:
            page.select_option("#shader-task", task)
            page.click("#shader-reset")
            text = page.input_value("#shader-code")
            comments = [line.strip()[3:] for line in text.splitlines() if line.strip().startswith("//")]
            assert comments, task
            italian = WORDS["it"][f"shaderStart.{task}"].split("\n")
            assert comments == italian, (task, comments)
            geometry = editor_geometry(page)
            assert geometry["hidden"] <= 0, (task, geometry, text)
            if size[0] >= 1366:                        # on a laptop the shown answer is whole too
                page.click("#shader-answer")
                assert editor_geometry(page)["hidden"] <= 0, (task, page.input_value("#shader-code"))
                page.click("#shader-reset")
        # the starter untouched follows the language
        from conftest import drawer
        drawer(page).select_option("#language", "en")
        page.keyboard.press("Escape")
        page.wait_for_function("!document.getElementById('shader-code').value.includes('" + italian[0][:12] + "')")
        text = page.input_value("#shader-code")
        assert [line.strip()[3:] for line in text.splitlines() if line.strip().startswith("//")] == \
            WORDS["en"]["shaderStart.sum"].split("\n")
        drawer(page).select_option("#language", "it")
        page.keyboard.press("Escape")
    finally:
        page.set_viewport_size({"width": 1280, "height": 720})


def test_the_gutter_stays_put_and_aligned_as_the_text_scrolls(shader_page):
    """A long line scrolled to its end by the keyboard: the line numbers do not move sideways, stay
    left of the text, and follow the text up and down to its last line."""
    page = shader_page
    page.set_viewport_size({"width": 1366, "height": 768})
    try:
        page.select_option("#shader-task", "sum")
        long_line = "vec3 aVeryLongNameForTheColourOfThisPixel = u_emission + u_globalAmbientProduct + vec3(0.0);"
        code = "vec3 shade(vec3 P, vec3 N, vec3 V) {\n" + "\n".join(f"// {i}" for i in range(30)) + f"\n{long_line}\nreturn vec3(0.0);\n}}"
        type_code(page, code)
        before = editor_geometry(page)
        page.keyboard.press("ArrowUp")
        page.keyboard.press("ArrowUp")
        page.keyboard.press("End")                         # the caret at the long line's end
        after = editor_geometry(page)
        assert after["scrollLeft"] > 0                     # the text scrolled to reach the end
        assert after["lines"] == before["lines"]           # the gutter did not move
        assert after["lines"]["right"] <= after["code"]["left"] + 0.5
        assert after["linesTop"] == after["scrollTop"]     # and its numbers beside their lines
        assert after["linesReach"] >= after["codeReach"]   # to the last one
    finally:
        page.set_viewport_size({"width": 1280, "height": 720})
