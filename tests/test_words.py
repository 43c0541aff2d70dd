"""The page's words live in one file per language (web/i18n/<lang>.json) and nowhere else: every
key the code uses exists in every language, no key is unused, the files have the same keys and the
same {placeholders} per key, the code reads words only through say() with keys a reader can see,
and no visible text of the page comes from elsewhere (the lesson's own captions aside)."""
import csv
import json
import re

import pytest

from reference.paths import WEB

I18N = WEB / "i18n"
JS = WEB / "js"
SOURCES = {p.relative_to(JS).as_posix(): p.read_text() for p in sorted(JS.rglob("*.js"))}
HTML = (WEB / "index.html").read_text()
PARAMS = json.loads((WEB / "data" / "params.json").read_text())
CONTRACT = PARAMS["contract"]
LESSON = json.loads((WEB / "lesson" / "lesson.json").read_text())


def word_files():
    """{lang: {key: words}} of every word file."""
    files = {p.stem: json.loads(p.read_text()) for p in sorted(I18N.glob("*.json"))}
    assert files, "no word file in web/i18n/"
    return files


def fields(spec, path):
    """(path, field) of every parameter under `spec`, a list's item fields under the list's path."""
    for f in spec.get("fields", []):
        yield path + [f["key"]], f
        yield from fields(f, path + [f["key"]])
    if "item" in spec:
        yield from fields(spec["item"], path)


def materials():
    rows = (WEB / "data" / "materials.tsv").read_text().splitlines()
    return [r["name"] for r in csv.DictReader((r for r in rows if not r.startswith("#")), delimiter="\t")]


# The keys the code builds from a table, by the prefix it writes: prefix -> the table's keys.
def match_levels():
    """The match exercise's levels, "1" to "7": one entry of its LEVELS each."""
    levels = (WEB / "js" / "exercises" / "match.js").read_text().split("export const LEVELS = [", 1)[1].split("\n];", 1)[0]
    return {str(i) for i in range(1, 1 + len(re.findall(r"^  \{ scene: ", levels, re.M)))}


def table_keys():
    bench = json.loads((WEB / "bench" / "bench.json").read_text())
    messages_codes = json.loads((I18N / "en.json").read_text()) if (I18N / "en.json").is_file() else {}
    enums = {"type": CONTRACT["light_types"], "shading": CONTRACT["shading_methods"],
             "specular_model": CONTRACT["specular_models"]}
    return {
        "param.": {".".join(p) for p, _ in fields(PARAMS["scene"], [])},
        "group.": {f["group"] for f in PARAMS["scene"]["fields"]},
        "unit.": {f["unit"] for _, f in fields(PARAMS["scene"], []) if "unit" in f},
        "shape.": set(CONTRACT["shapes"]),
        "pitfall.": {p["key"] for p in CONTRACT["pitfalls"]},
        "pitfallExplain.": {p["key"] for p in CONTRACT["pitfalls"]},
        "view.": set(CONTRACT["views"]),
        "compare.": set(CONTRACT["compares"]),
        "exercise.": set(re.search(r"EXERCISES = (\[[^\]]*\])", (WEB / "js" / "exercises" / "kinds.js").read_text()).group(1)
                         .replace("[", "").replace("]", "").replace('"', "").replace(" ", "").split(",")),
        # the match exercise's levels (exercises/match.js LEVELS, one "{ scene:" each) and its points
        "match.name.": match_levels(), "match.goal.": match_levels(), "match.points.": {"0", "1", "2"},
        "term.": set(CONTRACT["terms"]),
        "method.": set(CONTRACT["shading_methods"]),
        "value.": {f"{k}.{v}" for k, vs in enums.items() for v in vs},
        "material.": set(materials()),
        "study.": set(bench["studies"]) | {"scaling"},
        # the validators' and the mesh reader's codes: those the reference makes (a test of
        # test_scene.py / test_meshfiles.py words each one on both sides)
        "error.": {k.split(".", 1)[1] for k in messages_codes if k.startswith("error.")},
        "allowed.": {k.split(".", 1)[1] for k in messages_codes if k.startswith("allowed.")},
        "meshError.": {k.split(".", 1)[1] for k in messages_codes if k.startswith("meshError.")},
        "meshWord.": {k.split(".", 1)[1] for k in messages_codes if k.startswith("meshWord.")},
        # a lecturer's lesson's own mistakes (lesson/lesson-check.js, reference/lesson.py)
        "lessonError.": {k.split(".", 1)[1] for k in messages_codes if k.startswith("lessonError.")},
    }


# say(lang, KEY, ...) and words(KEY, ...) (a say bound to a language); KEY a literal or a template.
CALL = re.compile(r'\b(?:say\(\s*(?:[^,()]|\(\))+?,|words\()\s*(?:"([^"]*)"|`([^`]*)`|([^,)\s][^,)]*))')
MESSAGE = re.compile(r'\bkey:\s*"([^"]+)"\s*(?:,\s*args\b|\})')   # a notice {key, args} (ui/messages.js says it)
# a function that says a key it is given; index.html's data-t* keys (read below from index.html)
FORWARDS = {"key", "message.key", "e.dataset.t", "e.dataset.tTitle", "e.dataset.tLabel", "row.words", "row.label"}
# the key table's rows name their words (ui/keys.js: words, label), said by the help


def used_keys():
    """The keys the code names literally, the templates' prefixes, and any key it cannot show."""
    literal, prefixes, hidden = set(), set(), []
    for name, text in SOURCES.items():
        for m in CALL.finditer(text):
            if m.group(1) is not None:
                literal.add(m.group(1))
            elif m.group(2) is not None:
                prefix = m.group(2).split("${", 1)[0]
                if "${" not in m.group(2):
                    literal.add(prefix)
                else:
                    prefixes.add(prefix)
            elif m.group(3).strip() not in FORWARDS:
                hidden.append((name, m.group(0)))
        literal |= set(MESSAGE.findall(text))
    literal |= set(re.findall(r'data-t(?:-title|-label)?="([^"]+)"', HTML))
    literal |= set(re.findall(r'\b(?:words|label):\s*"([^"]+)"', SOURCES["ui/keys.js"]))
    return literal, prefixes, hidden


def test_the_word_files_have_the_same_keys_and_placeholders():
    files = word_files()
    assert {"it", "en"} <= set(files)
    keys = {lang: set(w) for lang, w in files.items()}
    for lang, k in keys.items():
        assert k == keys["en"], (lang, sorted(k ^ keys["en"]))
    holes = lambda text: sorted(set(re.findall(r"\{(\w+)\}", text)))
    for lang, words in files.items():
        for key, text in words.items():
            assert isinstance(text, str) and text, (lang, key)
            assert holes(text) == holes(files["en"][key]), (lang, key, text)


def test_every_key_the_code_uses_is_a_key_it_can_show():
    literal, prefixes, hidden = used_keys()
    assert not hidden, f"keys a reader cannot see (say a literal key, or a table's prefix): {hidden}"
    tables = table_keys()
    assert prefixes <= set(tables), sorted(prefixes - set(tables))


def test_every_key_used_exists_in_every_language():
    literal, prefixes, _ = used_keys()
    tables = table_keys()
    wanted = literal | {p + k for p in prefixes for k in tables.get(p, ())}
    for lang, words in word_files().items():
        missing = sorted(wanted - set(words))
        assert not missing, (lang, missing)


def test_no_key_is_unused():
    literal, prefixes, _ = used_keys()
    tables = table_keys()
    wanted = literal | {p + k for p in prefixes for k in tables.get(p, ())} | {"languageName"}
    unused = sorted(set(word_files()["en"]) - wanted)
    assert not unused, unused
    # the four the maintainer found, each once built at run time and never shown
    assert not {"atPixel", "globalAmbientT", "measuring", "keyHandles"} & set(word_files()["en"])


def test_words_live_only_in_the_word_files():
    """No module holds or indexes a table of words; params.json keeps no labels nor messages."""
    for name, text in SOURCES.items():
        assert "STRINGS" not in text, name
        assert not re.search(r"\.label\[|\.explain\[", text), name
        assert not re.search(r'\bit:\s*"', text), name       # inline {it, en} words
    def walk(o, path):
        if isinstance(o, dict):
            for k, v in o.items():
                assert k not in ("label", "explain"), path + [k]
                walk(v, path + [k])
        elif isinstance(o, list):
            for i, v in enumerate(o):
                walk(v, path + [i])
    walk(PARAMS, [])
    assert "messages" not in PARAMS
    # index.html's menus of views and comparisons are built from the contract, not typed
    for menu in ("view-mode", "compare", "language"):
        assert re.search(rf'<select id="{menu}"[^>]*></select>', HTML), menu


def test_a_missing_key_is_an_error(page):
    said = page.evaluate("""async () => {
      const { say } = await import('./js/ui/i18n.js');
      try { say('en', 'noSuchKey'); return 'no error'; } catch (e) { return e.message; }
    }""")
    assert "noSuchKey" in said


TOKEN = re.compile(r"[A-Za-zÀ-ÿ]{2,}")


def vocabulary(lang):
    """The words a text in `lang` may be made of: its word file's, the lesson's, the languages' names
    and codes (the top bar's switch shows each language in its own words)."""
    files = word_files()
    texts = list(files[lang].values()) + [w[k] for w in files.values() for k in ("languageName", "languageCode")]
    texts += [s[part][lang] for s in LESSON["steps"] for part in ("title", "caption")]
    texts += [f["symbol"] for _, f in fields(PARAMS["scene"], []) if "symbol" in f]   # the equation's symbols
    texts += ["att"]    # the equation's att_k (panels/equation.js), a symbol as spot_k, N or L
    # the keys' own names in the help, as the key table writes them (ui/keys.js: keys, NAMES)
    keys = SOURCES["ui/keys.js"]
    texts += re.findall(r'"([^"]+)"', " ".join(re.findall(r"keys: \[([^\]]*)\]", keys)))
    texts += re.findall(r'"([^"]+)"', keys.split("const NAMES = ", 1)[1].split(";", 1)[0])
    return {t for text in texts for t in TOKEN.findall(text)}


@pytest.mark.parametrize("lang", ["it", "en"])
def test_no_visible_text_comes_from_elsewhere(lesson_texts, lang):
    known = vocabulary(lang)
    bench = json.loads((WEB / "bench" / "bench.json").read_text())["machine"]["renderer_full"]
    strays = {}
    for seen in lesson_texts(lang):
        for text in seen["labelled"]:
            text = text.replace(seen["device"], "").replace(bench, "")
            for t in TOKEN.findall(text):
                if t not in known:
                    strays.setdefault(t, text)
    assert not strays, strays


# Italian a lecturer would not say (issue 17), each with what the lecture's Italian says instead.
NOT_ITALIAN = {
    "scegli da solo": "scelta automatica",              # "auto" read as "choose by yourself"
    "trappol": "errore tipico / insidia",               # "pitfall"
    "sonda": "ispeziona",                               # "probe the pixel"
    "sondat": "ispezionato",
    "a vari dettagli contro": "a vari livelli di dettaglio, rispetto a",
    "a metà strada": "vettore half-way (H)",            # a calque of "half-way"
    "muovili": "variali",                               # parameters are varied, not moved
    "modo grezzo": "grossolanamente",                   # the lecture: «modella (grossolanamente)»
    "cala": "l'intensità diminuisce",                   # light does not "fall"
    "grafico accanto": "il grafico dove davvero sta (qui sotto)",
    "si fa ombra da solo": "oggetto in ombra di se stesso",   # the lecture's words
}


def italian_texts():
    """{where: text} of every Italian word the page shows: the word file's and the lesson's."""
    lesson = json.loads((WEB / "lesson" / "lesson.json").read_text())["steps"]
    out = dict(word_files()["it"])
    for i, step in enumerate(lesson, 1):
        out.update({f"lesson step {i} {part}": step[part]["it"] for part in ("title", "caption")})
    return out


def test_the_italian_labels_are_a_lecturers_italian():
    found = [(key, phrase) for key, text in italian_texts().items() for phrase in NOT_ITALIAN
             if re.search(r"\b" + re.escape(phrase), text.lower())]
    assert found == [], "; ".join(f"{k}: «{p}» (say {NOT_ITALIAN[p]})" for k, p in found)
