"""No input breaks it (issue 11): the cases of tests/fuzz_cases.py (the project's scene files
mutated by fixed operators from a fixed seed) through the Python validator, the command line, both
validators side by side, and the page's URL state and import control; the bounds of every number
through the reference, the EGL app and the page. A failing case is written to output/fuzz/
(replay: see tests/fuzz_cases.py)."""
import json
import subprocess
import sys
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from urllib.parse import quote

import numpy as np
import pytest

from helpers import run_here
from tests.fuzz_cases import EXTREMES, ROOT, bound_cases, cases, python_answer, write_failure
from reference.scene import format_error, parse_text, validate

CASES = cases()
BOUNDS = bound_cases()


def check_all(channel, items, check):
    """Run check(case) on each; write each failure to output/fuzz/<channel>/; fail naming them."""
    failed = []
    for case in items:
        try:
            check(case)
        except Exception as e:          # noqa: BLE001 - the failure is the finding
            failed.append(f"{write_failure(channel, case, f'{type(e).__name__}: {e}')}: {type(e).__name__}: {str(e)[:200]}")
    print(f"{channel}: {len(items)} cases, {dict(Counter(c['kind'] for c in items))}")
    assert not failed, f"{len(failed)} of {len(items)} cases failed:\n" + "\n".join(failed)


def one_line(text):
    assert text and "\n" not in text and "\r" not in text and "Traceback" not in text, repr(text[:300])


def test_every_case_kind_is_tried():
    kinds = Counter(c["kind"] for c in CASES)
    assert len(kinds) == 16 and min(kinds.values()) == 16, kinds


def test_python_validator_answers_every_case_in_one_line():
    def check(case):
        scene, errors = python_answer(case["data"])
        for e in errors:
            one_line(format_error(e, "en"))
            one_line(format_error(e, "it"))
        if scene is not None:
            json.dumps(scene, allow_nan=False)      # complete and finite, whatever came in
    check_all("python", CASES, check)


# ---------------------------------------------------------------------------------------------
# The command line: a sample (each run starts Python)

CLI_KINDS = ("drop_key", "non_finite", "huge", "deep", "non_utf8", "truncated", "too_many_lights", "markup")
CLI_SAMPLE = [next(c for c in CASES if c["kind"] == kind) for kind in CLI_KINDS]


# Two run as a user runs them, a process of their own; the rest through build.main in this process.
AS_PROCESS = {"non_utf8", "deep"}


@pytest.mark.gl
def test_command_line_refuses_in_one_line_and_writes_nothing(tmp_path, capsys):
    def args(case):
        scene_file = tmp_path / f"{case['name']}.json"
        scene_file.write_bytes(case["data"])
        return ["render", str(scene_file), "--engine", "reference", "--out", str(tmp_path / f"{case['name']}.png")]

    def run(case):
        p = subprocess.run([sys.executable, str(ROOT / "build.py"), *args(case)],
                           capture_output=True, text=True, errors="replace", timeout=60, cwd=ROOT)
        return case, p, tmp_path / f"{case['name']}.png"

    with ThreadPoolExecutor(2) as pool:
        runs = {case["name"]: (p, out) for case, p, out in pool.map(run, [c for c in CLI_SAMPLE if c["kind"] in AS_PROCESS])}
    for case in CLI_SAMPLE:
        if case["kind"] not in AS_PROCESS:
            runs[case["name"]] = (run_here(capsys, *args(case)), tmp_path / f"{case['name']}.png")

    def check(case):
        p, out = runs[case["name"]]
        refused = python_answer(case["data"])[1]
        if refused:
            assert p.returncode == 2 and not out.exists(), (p.returncode, p.stderr[-300:])
            one_line(p.stderr.strip())
            assert p.stderr.startswith("build.py: error: ")
        else:
            assert p.returncode == 0 and out.exists(), p.stderr[-300:]
    check_all("cli", CLI_SAMPLE, check)


# ---------------------------------------------------------------------------------------------
# Both validators on the same cases: the same structured answers (path, code, allowed)

JS_VALIDATE = """async (items) => {
  const m = await import('./js/scene/scene.js');
  const ctx = await m.loadContext();
  return items.map(({text, raw, byRaw}) => {
    const read = byRaw ? {raw, errors: []} : m.parseText(text);
    if (read.errors.length) return {scene: null, errors: read.errors};
    return m.validate(read.raw, ctx);
  });
}"""


def has_constants(text):
    """Whether the JSON text holds NaN, Infinity or -Infinity (which Python's json reads)."""
    found = []
    json.loads(text, parse_int=float, parse_constant=lambda c: found.append(c) or 0)
    return bool(found)


def comparable(errors):
    return [(e["path"], e["code"], e["allowed"]) for e in errors]


def test_python_and_javascript_validators_agree(browser, page):
    items, compared = [], []
    for case in CASES:
        try:
            text = case["data"].decode("utf-8").removeprefix("\ufeff")
        except UnicodeDecodeError:
            continue            # the file's bytes: Python refuses them, the page reads U+FFFD; tried below
        raw, errors = parse_text(text)
        by_raw = not errors and has_constants(text)   # JSON.parse refuses NaN: both get the decoded value
        items.append({"text": text, "raw": raw if by_raw else None, "byRaw": by_raw})
        compared.append(case)
    answers = dict(zip((c["name"] for c in compared), page.evaluate(JS_VALIDATE, items)))

    def check(case):
        text = case["data"].decode("utf-8").removeprefix("\ufeff")
        raw, read_errors = parse_text(text)
        scene, errors = (None, read_errors) if read_errors else validate(raw)
        js = answers[case["name"]]
        assert comparable(js["errors"]) == comparable(errors), (comparable(js["errors"])[:3], comparable(errors)[:3])
        assert js["scene"] == scene
    check_all("validators", compared, check)
    assert len(compared) > 0.9 * len(CASES)


# ---------------------------------------------------------------------------------------------
# The page: mutated URL states (typed into the address bar) and imported files

PAGE_STATE = """() => ({scene: window.lightingExplorer.scene, messages: window.lightingExplorer.messages.length,
  status: document.querySelector('#status').classList.contains('error') ? document.querySelector('#status').textContent : null,
  injected: document.querySelectorAll('[onerror], [onload], img[src=x], script:not([type=module]):not(#file-note-script)').length + (window.hacked ? 1 : 0)})"""
WAIT_FOR_CHANGE = """([scene, messages]) => window.lightingExplorer.scene !== window.__before
  || window.lightingExplorer.messages.length > messages"""


PAGE_PER_KIND = 2       # the page is slow (SwiftShader, a shared machine): a fixed sample per kind
PAGE_SAMPLE = [c for kind in sorted({c["kind"] for c in CASES}) for c in [c for c in CASES if c["kind"] == kind][:PAGE_PER_KIND]]


def drawn(browser):
    """The page draws now: its canvas read back whole, some pixel covered by the object."""
    px = browser.pixels()
    return px.shape[0] > 0 and (px[..., 3] == 255).mean() > 0.0


def page_check(browser, page, case, act, keep_state):
    page.evaluate("window.__before = window.lightingExplorer.scene")
    before = page.evaluate(PAGE_STATE)
    act()
    page.wait_for_function(WAIT_FOR_CHANGE, arg=[None, before["messages"]], timeout=5000)
    after = page.evaluate(PAGE_STATE)
    new = page.evaluate("(n) => window.lightingExplorer.messages.slice(n)", before["messages"])
    for text in new:
        one_line(text)
    assert after["injected"] == 0, "markup injected"
    assert after["status"] is None, after["status"]
    assert browser.console_errors == [], browser.console_errors
    try:
        utf8 = case["data"].decode("utf-8")
    except UnicodeDecodeError:
        utf8 = None
    if utf8 is not None and python_answer(case["data"])[1]:
        assert new, "refused without a word"
    if keep_state and new and parse_text(utf8 or "")[1] and utf8 is not None:
        assert after["scene"] == before["scene"], "an unreadable import changed the state"
    page.evaluate("window.lightingExplorer.draw()")


def reset(browser, page):
    page.goto("about:blank")
    page.goto(browser.url + "index.html#lang=en")
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    browser.console_errors.clear()


@pytest.mark.opens_page
def test_page_survives_every_url_state(browser, page):
    page.set_default_timeout(10000)
    reset(browser, page)

    def check(case):
        browser.console_errors.clear()
        url_hash = "#s=" + quote(case["data"], safe="") + "&lang=en"
        page_check(browser, page, case, lambda: page.evaluate("(h) => { location.hash = h; }", url_hash), keep_state=False)
    try:
        check_all("url", PAGE_SAMPLE, check)
    finally:
        reset(browser, page)
    assert drawn(browser)


def test_page_survives_every_imported_file(browser, page):
    page.set_default_timeout(10000)

    def check(case):
        browser.console_errors.clear()
        files = {"name": f"{case['kind']}.json", "mimeType": "application/json", "buffer": case["data"]}
        page_check(browser, page, case, lambda: page.set_input_files("#import-scene", files=files), keep_state=True)
    try:
        check_all("import", PAGE_SAMPLE, check)
    finally:
        reset(browser, page)
    assert drawn(browser)


# ---------------------------------------------------------------------------------------------
# The bounds: each number at its limits draws, finite, in the reference, the app and the page

def test_bounds_draw_finite_in_the_reference_and_the_app(app_renderer):
    from reference.geometry import build_mesh
    from reference.render import render

    def check(case):
        scene, errors = validate(case["raw"])
        assert errors == [], errors
        ref = render(scene)
        for key in ("colour", "point", "normal"):
            assert np.isfinite(ref[key]).all(), key
        app = app_renderer.render(scene, build_mesh(scene["mesh"]))
        covered_ref, covered_app = ref["triangle"] >= 0, app[..., 3] == 255
        assert abs(covered_ref.mean() - covered_app.mean()) <= 0.05, (covered_ref.mean(), covered_app.mean())
    items = [{"kind": "bounds", "name": name, "raw": raw, "data": json.dumps(raw).encode()} for name, raw in BOUNDS]
    check_all("bounds", items, check)


@pytest.mark.opens_page
def test_page_draws_every_bound(browser, page):
    reset(browser, page)

    def check(case):
        page.evaluate("window.__before = window.lightingExplorer.scene")
        page.evaluate("(h) => { location.hash = h; }", "#s=" + quote(json.dumps(case["raw"])) + "&lang=en")
        page.wait_for_function("window.lightingExplorer.scene !== window.__before", timeout=5000)
        assert page.evaluate("window.lightingExplorer.messages") == []
        assert page.evaluate("window.lightingExplorer.scene.camera") == validate(case["raw"])[0]["camera"]
        assert browser.pixels().shape[0] > 0 and browser.console_errors == [], browser.console_errors
    items = [{"kind": "bounds", "name": name, "raw": raw, "data": json.dumps(raw).encode()} for name, raw in BOUNDS
             if name in EXTREMES or name.endswith(("=[-10000, -10000, -10000]-spot", "=1", "=179", "=4096", "=1e-06", "=10000000.0"))]
    try:
        check_all("page-bounds", items, check)
    finally:
        reset(browser, page)


# ---------------------------------------------------------------------------------------------
# Every case the fuzz found, as a named regression test

NESTED = "[" * 10_000 + "]" * 10_000
DEEP_PLACES = {"material.ambient": '{"material": {"ambient": %s}}', "lights[0].type": '{"lights": [{"type": %s}]}',
               "camera.eye": '{"camera": {"eye": %s}}'}


def cli(tmp_path, text):
    scene_file, out = tmp_path / "case.json", tmp_path / "case.png"
    scene_file.write_text(text, encoding="utf-8")
    p = subprocess.run([sys.executable, str(ROOT / "build.py"), "render", str(scene_file), "--engine", "reference",
                        "--out", str(out)], capture_output=True, text=True, timeout=60, cwd=ROOT)
    return p, out


def test_regression_eye_1e308_is_refused_by_name_not_in_pyrender(tmp_path):
    p, out = cli(tmp_path, '{"camera": {"eye": [1e308, 0, 4]}}')
    assert p.returncode == 2 and not out.exists() and "Traceback" not in p.stderr
    one_line(p.stderr.strip())
    assert "camera.eye: [1e+308, 0, 4] is out of range; allowed: a list of 3 numbers [x, y, z], each in [-10000, 10000]" in p.stderr


@pytest.mark.parametrize("literal, shown", [("NaN", "NaN"), ("Infinity", "Infinity"), ("-Infinity", "-Infinity")])
def test_regression_nan_and_infinity_are_named_not_null(literal, shown):
    raw, errors = parse_text('{"material": {"shininess": %s}}' % literal)
    e = validate(raw)[1][0]
    assert (e["path"], e["code"]) == (["material", "shininess"], "not_finite")
    assert format_error(e) == f"material.shininess: {shown} is not a finite number; allowed: a number in [0, 10000]"
    assert "null" not in format_error(e, "it")


@pytest.mark.parametrize("where", DEEP_PLACES)
def test_regression_deep_nesting_in_a_file_is_one_line(tmp_path, where):
    from reference.scene import SceneError, load_scene
    path = tmp_path / "deep.json"
    path.write_text(DEEP_PLACES[where] % NESTED)
    with pytest.raises(SceneError) as e:
        load_scene(path)
    assert e.value.errors[0]["code"] == "too_deep"
    one_line(str(e.value))


@pytest.mark.parametrize("where", DEEP_PLACES)
def test_regression_deep_nesting_in_an_imported_file(browser, page, where):
    before = page.evaluate("window.lightingExplorer.scene")
    page.set_input_files("#import-scene", files={"name": "deep.json", "mimeType": "application/json",
                                                 "buffer": (DEEP_PLACES[where] % NESTED).encode()})
    page.wait_for_function("window.lightingExplorer.messages.length > 0")
    shown = page.evaluate("window.lightingExplorer.messages")
    assert len(shown) == 1 and shown[0].startswith("deep.json: ") and "8" in shown[0], shown
    one_line(shown[0])
    assert page.evaluate("window.lightingExplorer.scene") == before          # the state kept
    assert drawn(browser)


@pytest.mark.parametrize("where", DEEP_PLACES)
def test_regression_deep_nesting_in_the_url(browser, where):
    browser.console_errors.clear()
    page = browser.page
    page.goto("about:blank")
    page.goto(browser.url + "index.html#lang=en&s=" + quote(DEEP_PLACES[where] % NESTED, safe=""))
    page.wait_for_function("window.lightingExplorer && window.lightingExplorer.ready")
    shown = page.evaluate("window.lightingExplorer.messages")
    assert len(shown) == 1 and shown[0].startswith("URL: ") and "Maximum call stack" not in shown[0], shown
    one_line(shown[0])
    assert drawn(browser) and browser.console_errors == []


@pytest.mark.parametrize("digits", ["1" + "0" * 400, "9" * 5000, "-" + "1" * 400])
def test_regression_huge_integer_literal_is_not_finite(browser, kept_page, digits):
    page = kept_page()          # the page's modules only: one page for these and the odd keys below
    text = '{"camera": {"fov_y": %s}}' % digits
    raw, read = parse_text(text)
    errors = validate(raw)[1]
    assert read == [] and [(e["path"], e["code"]) for e in errors] == [(["camera", "fov_y"], "not_finite")]
    one_line(format_error(errors[0]))
    js = page.evaluate(JS_VALIDATE, [{"text": text, "raw": None, "byRaw": False}])[0]
    assert comparable(js["errors"]) == comparable(errors)


@pytest.mark.parametrize("key", ["a\nb", "", "\u2028", "\t"])
def test_regression_odd_key_keeps_the_message_on_one_line(browser, kept_page, key):
    page = kept_page()
    raw = {"material": {key: 1}}
    e = validate(raw)[1][0]
    assert format_error(e).startswith(f"material.{json.dumps(key, ensure_ascii=False)}: unknown key")
    js = page.evaluate("""async (raw) => { const m = await import('./js/scene/scene.js');
        return m.formatError(m.validate(raw, await m.loadContext()).errors[0]); }""", raw)
    assert js == format_error(e)
    one_line(js)


def test_regression_page_json_error_is_one_line(browser, page):
    page.set_input_files("#import-scene", files={"name": "cut.json", "mimeType": "application/json",
                                                 "buffer": b'{\n  "camera": {\n    "fov_y": \xff 30\n  }\n}\n'})
    page.wait_for_function("window.lightingExplorer.messages.length > 0")
    one_line(page.evaluate("window.lightingExplorer.messages[0]"))


def test_regression_byte_order_mark_is_read(tmp_path):
    from reference.scene import load_scene
    path = tmp_path / "bom.json"
    path.write_bytes(b"\xef\xbb\xbf" + b'{"camera": {"fov_y": 30}}')
    assert load_scene(path)["camera"]["fov_y"] == 30
