"""The one error a bad mesh file gets: a code, the data its message needs, and that message in
Italian and English, from the word files' "meshError.<code>" (web/i18n/<lang>.json, as web/js/mesh/errors.js
makes it; codes listed there).
The limits are the contract's ("mesh_file")."""
import re

from .contract import CONTRACT, load_words
from .scene import SceneError

# The formats and limits (web/data/params.json "mesh_file", where their reasons are written).
LIMITS = CONTRACT["mesh_file"]

# {lang: {code: template}}: the word files' "meshError.<code>", as the page has them.
MESSAGES = {lang: {key.split(".", 1)[1]: w for key, w in load_words(lang).items() if key.startswith("meshError.")}
            for lang in ("it", "en")}


def format_mesh_error(code, data, lang="en"):
    """The one-line message of a mesh file error, as web/js/mesh/errors.js formatMeshError says it:
    the code's template with {placeholders} from data, {allowed_formats} and {what} from
    the word files' "meshWord.<kind>"."""
    lang = lang if lang in MESSAGES else "en"
    words = load_words(lang)
    fields = {**data, "allowed_formats": words["meshWord.allowed_formats"]}
    if "kind" in data:
        fields["what"] = words[f"meshWord.{data['kind']}"]
    return re.sub(r"\{(\w+)\}", lambda m: str(fields[m.group(1)]), MESSAGES[lang][code])


class MeshFileError(SceneError):
    """A bad mesh file: .code and .data as the page has them; str() is the build.py line."""

    def __init__(self, code, data=None, path=None):
        self.code, self.data = code, dict(data or {})
        where = f"mesh.file: {path}: " if path else ""
        super().__init__(f"{where}cannot read the mesh file: {format_mesh_error(code, self.data)}")
