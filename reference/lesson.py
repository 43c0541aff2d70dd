"""Lesson files (docs/lesson-format.md): a lecturer's steps, checked one by one. A step's mistakes
are structured errors as a scene's ({path, code, value, allowed}, reference/scene.py), their path
starting at the step's key; a step's scene is a file beside the lesson or the scene itself, and
its mistakes are the scene validator's, under "scene". web/js/lesson/lesson-check.js checks a step
the same way and words it with the same words ("lessonError.<code>", "error.<code>").
"""
import json
from pathlib import Path

from .contract import CONTRACT, load_words
from .scene import validate
from .scenetext import parse_text
from .wording import format_error, value_text, where_text

# A step's keys (lesson/lesson.js reads them), the figures a step may show beside its caption
# (lesson/lesson.js PANELS) and the languages of its words (web/i18n/).
STEP_KEYS = ["scene", "title", "caption", "notes", "ui", "panel", "controls", "probe", "teaches",
             "questions", "fragments"]
PANELS = ["tennis", "attenuation", "spot", "lobe", "equation", "probe", "materials"]
LANGUAGES = ["it", "en"]
FRAGMENT_KEYS = ["question", "show", "text"]


def _error(path, code, value, allowed):
    return {"path": path, "code": code, "value": value, "allowed": allowed}


def _check_words(step, key, required, errors):
    """title, caption, notes: {it, en} (one at least), each a non-empty text."""
    if key not in step:
        if required:
            errors.append(_error([key], "missing", None, {"kind": "words"}))
        return
    words = step[key]
    if not isinstance(words, dict) or not words:
        errors.append(_error([key], "not_words", words, {"kind": "words"}))
        return
    for lang, text in words.items():
        if lang not in LANGUAGES:
            errors.append(_error([key, lang], "unknown_key", text, {"kind": "keys", "values": LANGUAGES}))
        elif not isinstance(text, str) or not text.strip():
            errors.append(_error([key, lang], "not_string", text, {"kind": "string", "max_length": 100000}))


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def check_step(step):
    """(scene or None, errors) of one step whose scene is given as the scene itself: the file's
    reading is its caller's (check_lesson). The errors' paths start at the step's key."""
    if not isinstance(step, dict):
        return [_error([], "not_step", step, {"kind": "object"})]
    errors = []
    for key in step:
        if key not in STEP_KEYS:
            errors.append(_error([key], "unknown_key", step[key], {"kind": "keys", "values": STEP_KEYS}))
    if "scene" not in step:
        errors.append(_error(["scene"], "missing", None, {"kind": "scene"}))
    elif not isinstance(step["scene"], (str, dict)) or step["scene"] == "":
        errors.append(_error(["scene"], "not_scene", step["scene"], {"kind": "scene"}))
    _check_words(step, "title", True, errors)
    _check_words(step, "caption", True, errors)
    _check_words(step, "notes", False, errors)
    ui = step.get("ui", {})
    if not isinstance(ui, dict):
        errors.append(_error(["ui"], "not_object", ui, {"kind": "object"}))
    else:
        for key, values in (("view", CONTRACT["views"]), ("compare", CONTRACT["compares"])):
            if key in ui and ui[key] not in values:
                errors.append(_error(["ui", key], "not_allowed", ui[key], {"kind": "one_of", "values": values}))
    if step.get("panel") is not None and step["panel"] not in PANELS:
        errors.append(_error(["panel"], "not_allowed", step["panel"], {"kind": "one_of", "values": PANELS}))
    for key in ("controls", "teaches"):
        v = step.get(key, [])
        if not isinstance(v, list) or not all(isinstance(s, str) and s for s in v):
            errors.append(_error([key], "not_texts", v, {"kind": "texts"}))
    probe = step.get("probe")
    if probe is not None and not (isinstance(probe, list) and len(probe) == 2
                                  and all(_is_number(c) and 0 <= c <= 1 for c in probe)):
        errors.append(_error(["probe"], "not_pixel", probe, {"kind": "pixel"}))
    ids = []
    questions = step.get("questions", [])
    if not isinstance(questions, list):
        errors.append(_error(["questions"], "not_list", questions, {"kind": "list", "max_items": 100}))
        questions = []
    for i, q in enumerate(questions):
        choices = q.get("choices") if isinstance(q, dict) else None
        if not (isinstance(q, dict) and isinstance(q.get("id"), str) and isinstance(choices, list) and choices
                and isinstance(q.get("answer"), int) and not isinstance(q["answer"], bool)
                and 0 <= q["answer"] < len(choices) and isinstance(q.get("prompt"), dict)):
            errors.append(_error(["questions", i], "not_question", q, {"kind": "question"}))
        else:
            ids.append(q["id"])
    fragments = step.get("fragments", [])
    if not isinstance(fragments, list):
        errors.append(_error(["fragments"], "not_list", fragments, {"kind": "list", "max_items": 100}))
        fragments = []
    for i, f in enumerate(fragments):
        if not isinstance(f, dict) or not ("question" in f or "show" in f) or any(k not in FRAGMENT_KEYS for k in f):
            errors.append(_error(["fragments", i], "not_fragment", f, {"kind": "fragment"}))
        elif "question" in f and f["question"] not in ids:
            errors.append(_error(["fragments", i, "question"], "no_question", f["question"],
                                 {"kind": "one_of", "values": ids}))
    if isinstance(step.get("scene"), dict):
        errors += [{**e, "path": ["scene", *e["path"]]} for e in validate(step["scene"])[1]]
    return errors


def check_lesson(path):
    """[(step number or None, error)] of the lesson file at `path`, in the file's order: the file's
    own mistakes (step None), then each step's, its scene file read beside the lesson."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as e:
        return [(None, {"path": [], "code": "cannot_read", "raw": True, "value": f"{e.__class__.__name__}: {e}",
                        "allowed": {"kind": "file"}})]
    try:
        raw = json.loads(text)
    except ValueError as e:
        return [(None, {"path": [], "code": "not_json", "raw": True, "value": str(e), "allowed": {"kind": "json"}})]
    steps = raw.get("steps") if isinstance(raw, dict) else None
    if not isinstance(steps, list) or not steps:
        return [(None, _error(["steps"], "no_steps", steps, {"kind": "steps"}))]
    out = []
    for n, step in enumerate(steps, 1):
        errors = check_step(step)
        name = step.get("scene") if isinstance(step, dict) else None
        if isinstance(name, str) and name:
            scene_file = path.parent / name
            try:
                scene_text = scene_file.read_text(encoding="utf-8-sig")
            except (OSError, UnicodeDecodeError):
                errors.append({"path": ["scene"], "code": "no_scene_file", "raw": True, "value": str(scene_file),
                               "allowed": {"kind": "scene"}})
            else:
                raw_scene, scene_errors = parse_text(scene_text)
                if not scene_errors:
                    scene_errors = validate(raw_scene)[1]
                errors += [{**e, "path": ["scene", *e["path"]]} for e in scene_errors]
        out += [(n, e) for e in errors]
    return out


def format_lesson_error(step, error, lang="en"):
    """One line of a lesson's mistake: "step 2: panel: ..." in English or Italian; a scene's error
    in the scene validator's words, the lesson's own codes in "lessonError.<code>"."""
    words = load_words(lang)
    key = f"lessonError.{error['code']}"
    if key in words:
        value = error["value"] if error.get("raw") else value_text(error["value"])
        text = words[key].format(where=where_text(error["path"]) if error["path"] else "", value=value).lstrip(": ")
    else:
        text = format_error(error, lang)
    return text if step is None else words["lessonError.step"].format(n=step, what=text)


def lesson_check_lines(path, lang="en"):
    """(lines, fine): what `build.py lesson check` prints, one line per mistake, each starting with
    the file; `fine` the line it prints where there is none."""
    found = check_lesson(path)
    lines = [f"{path}: {format_lesson_error(step, e, lang)}" for step, e in found]
    fine = "" if found else f"{path}: " + load_words(lang)["lessonError.none"].format(
        n=len(json.loads(Path(path).read_text(encoding="utf-8-sig"))["steps"]))
    return lines, fine
