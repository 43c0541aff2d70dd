"""Scene files and the material table."""
import json

import pytest

from reference.materials import load_materials
from reference.contract import load_words
from reference.scene import SceneError, load_params, load_scene, parse_scene

LECTURE = ["Emerald", "Jade", "Obsidian", "Pearl", "Ruby", "Turquoise", "Brass", "Bronze", "Chrome",
           "Polished Bronze", "Black Plastic", "Black Rubber"]


def test_material_table():
    table = load_materials()
    assert len(table) == 29
    assert [n for n, m in table.items() if m["lecture"]] == LECTURE
    assert sorted(load_params()["contract"]["material_table"]["slide"]) == sorted(LECTURE)   # the slide's order
    for name, m in table.items():
        for key in ("ambient", "diffuse", "specular"):
            assert len(m[key]) == 3 and all(0 <= v <= 1 for v in m[key]), name
        assert 0 < m["shininess"] <= 128 and 0 < m["alpha"] <= 1, name
    # the values of the cited source, not the lecture's transcription errors
    assert table["Ruby"]["ambient"][1] == 0.01175
    assert table["Jade"]["diffuse"] == [0.54, 0.89, 0.63]
    assert table["Chrome"]["specular"][0] == 0.774597
    # the coloured plastics and rubbers of the same set: a grey k_s (plastic), a coloured k_s (rubber)
    assert table["Red Plastic"]["diffuse"] == [0.5, 0, 0] and table["Red Plastic"]["specular"] == [0.7, 0.6, 0.6]
    assert table["Cyan Plastic"]["specular"] == [0.50196078] * 3 and table["Yellow Rubber"]["shininess"] == 10


def test_defaults():
    s = parse_scene({})
    assert s["image"] == {"width": 256, "height": 256, "background": [0, 0, 0]}
    assert s["camera"]["eye"] == [0, 0, 4] and s["camera"]["fov_y"] == 45
    assert s["mesh"] == {"shape": "sphere", "detail": 3, "file": None, "hash": None}
    assert s["material"]["ambient"] == [0.2, 0.2, 0.2] and s["material"]["shininess"] == 0
    assert s["lights"] == [{"type": "directional", "position": [0, 0, 4], "direction": [0, 0, -1],
                            "ambient": [0, 0, 0], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
                            "attenuation": [1, 0, 0], "cutoff": 180, "exponent": 0}]
    assert s["shading"] == "fragment" and s["specular_model"] == "blinn-phong"
    assert s["terms"] == {"ambient": True, "diffuse": True, "specular": True, "emission": True}
    assert parse_scene({"lights": []})["lights"] == []
    assert parse_scene({"mesh": {"shape": "teapot"}})["mesh"]["detail"] == 8


def test_preset_then_explicit_keys_override():
    s = parse_scene({"material": {"preset": "Gold", "specular": [0, 0, 0]}})
    assert s["material"]["diffuse"] == load_materials()["Gold"]["diffuse"]
    assert s["material"]["shininess"] == 51.2
    assert s["material"]["specular"] == [0, 0, 0]


def test_cutoff_180_is_allowed():
    assert parse_scene({"lights": [{"type": "spot", "cutoff": 180}]})["lights"][0]["cutoff"] == 180


BAD = [
    ({"colour": 1}, "colour: unknown key; allowed: image, camera"),
    ({"camera": {"eye": [0, 0]}}, "camera.eye: [0, 0] is not a list of 3 numbers"),
    ({"camera": {"fov_y": "wide"}}, 'camera.fov_y: "wide" is not a number; allowed: a number in [1, 179]'),
    ({"lights": [{"attenuation": [1, -0.5, 0]}]}, "lights[0].attenuation: [1, -0.5, 0] is out of range"),
    ({"lights": [{"type": "spot", "cutoff": 95}]},
     "lights[0].cutoff: 95 is out of range; allowed: a number in [0, 90], or exactly 180"),
    ({"lights": [{"direction": [0, 0, 0]}]}, "lights[0].direction: [0, 0, 0] has zero length"),
    ({"lights": [{"type": "laser"}]}, 'lights[0].type: "laser" is not allowed; allowed: "directional", "point", "spot"'),
    ({"lights": [{}] * 9}, "lights: 9 items; allowed: at most 8"),
    ({"material": {"preset": "Unobtainium"}}, 'material.preset: "Unobtainium" is not allowed; allowed: "Emerald"'),
    ({"material": {"diffuse": [0.5, 1.5, 0]}}, "material.diffuse: [0.5, 1.5, 0] is out of range"),
    ({"material": {"shininess": -1}}, "material.shininess: -1 is out of range"),
    ({"mesh": {"shape": "sphere", "detail": 2.5}}, "mesh.detail: 2.5 is not an integer"),
    ({"mesh": {"shape": "sphere", "detail": 12}}, "mesh.detail: 12 is out of range for a sphere"),
    ({"mesh": {"shape": "cone"}}, 'mesh.shape: "cone" is not allowed'),
    ({"mesh": {"shape": "sphere", "file": "a.obj"}}, "mesh: both 'shape' and 'file' given"),
    ({"transform": {"scale": [1, 0, 1]}}, "transform.scale: [1, 0, 1] has a component too close to zero"),
    ({"terms": {"specular": "no"}}, 'terms.specular: "no" is not a boolean'),
    ({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}}, "camera: eye and target are the same point"),
    ({"camera": {"up": [0, 0, 5]}}, "camera.up: parallel to the view direction"),
    ({"camera": {"near": 5, "far": 1}}, "camera: near 5 is not less than far 1"),
    ({"image": {"width": 0}}, "image.width: 0 is out of range"),
    ([1, 2], "scene: [1, 2] is not an object"),
]


@pytest.mark.parametrize("raw, message", BAD, ids=[m.split(":")[0] for _, m in BAD])
def test_bad_scenes_name_the_key_and_what_is_allowed(raw, message):
    with pytest.raises(SceneError) as e:
        parse_scene(raw, "x.json")
    assert str(e.value).startswith("x.json: " + message), str(e.value)


def test_bad_json_and_missing_file(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"image": {"width": 10,}}')
    with pytest.raises(SceneError, match=r"bad.json: not valid JSON \(line 1, column 24"):
        load_scene(bad)
    with pytest.raises(SceneError, match="cannot read the scene file"):
        load_scene(tmp_path / "nope.json")


def test_mesh_file_relative_to_the_scene(tmp_path):
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (tmp_path / "s.json").write_text(json.dumps({"mesh": {"file": "tri.obj"}}))
    s = load_scene(tmp_path / "s.json")
    assert s["mesh"]["file"] == str(tmp_path / "tri.obj") and s["mesh"]["shape"] is None


def test_every_parameter_has_labels_in_both_languages():
    def walk(spec):
        for f in spec.get("fields", []) + ([spec["item"]] if "item" in spec else []):
            yield f
            yield from walk(f)
    def paths(spec, path):
        for f in spec.get("fields", []):
            yield path + [f["key"]]
            yield from paths(f, path + [f["key"]])
        if "item" in spec:
            yield from paths(spec["item"], path)
    fields = [f for f in walk(load_params()["scene"]) if "key" in f]
    assert len(fields) > 30
    for lang in ("it", "en"):               # the words are web/i18n/<lang>.json's "param.<path>"
        for path in paths(load_params()["scene"], []):
            assert load_words(lang)["param." + ".".join(path)], (lang, path)


def readme_table(heading, first_column):
    """{key: text} of the table in docs/scene-format.md (linked from the README) under `heading`
    whose first column is `first_column`."""
    import re
    from reference.paths import ROOT
    text = (ROOT / "docs" / "scene-format.md").read_text(encoding="utf-8").split(heading, 1)[1]
    table = text.split(f"| {first_column} |", 1)[1].split("\n\n", 1)[0]
    return {m[1]: m[2] for m in re.finditer(r"^\| `([^`]+)` \| (.*) \|$", table, re.M)}


def numbers_in(text):
    import re
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e[+-]?\d+)?", text)]


def test_readme_states_every_range_and_limit_as_params_json_does():
    params = load_params()
    contract = params["contract"]
    expected = {}

    def walk(spec, prefix):
        for f in spec["fields"]:
            key = f"{prefix}{f['key']}"
            if f["type"] == "object":
                walk(f, key + ".")
            elif f["type"] == "list":
                expected[key] = [contract[f["max_items_from"]]]
                walk(f["item"], key + "[].")
            elif f["type"] == "rgb":
                expected[key] = [0, 1]
            elif key == "mesh.detail":
                expected[key] = [0] + [s["max_detail"] for s in contract["shapes"].values()]
            elif "min" in f:
                expected[key] = ([f["min"], f["max"]] + f.get("also", []) + ([f["min_abs"]] if "min_abs" in f else [])
                                 + ([contract["geometry_limits"]["min_length"]] if f.get("nonzero") else []))
    walk(params["scene"], "")
    stated = readme_table("## Ranges and limits", "key")
    assert set(stated) == set(expected)
    for key, text in stated.items():
        assert numbers_in(text) == expected[key], (key, text)
    limits = readme_table("## Ranges and limits", "limit")
    given = {**contract["input_limits"], **contract["geometry_limits"]}
    assert set(limits) == {k for k in given if k != "about"}
    for key, text in limits.items():
        assert numbers_in(text)[0] == given[key], (key, text)
