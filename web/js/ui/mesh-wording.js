// ui/mesh-wording.js: a bad mesh file's one message in Italian or English, from the word files'
// "meshError.<code>" (reference/mesherrors.py formats the same codes from the same words;
// tests/test_meshfiles.py compares the two sides). Kept apart from mesh/errors.js, which the worker
// loads without the contract.
import { say } from "./i18n.js";

// The one-line message of a MeshFileError (or of its {code, data} as a worker posts it): the
// code's words "meshError.<code>", its {placeholders} filled from the data ({allowed_formats} and
// {what} from "meshWord.<kind>"), as reference/mesherrors.py fills them.
export function formatMeshError(err, lang = "en") {
  const data = err.data || {};
  const fields = { ...data, allowed_formats: say(lang, "meshWord.allowed_formats") };
  if (data.kind !== undefined) fields.what = say(lang, `meshWord.${data.kind}`);
  return say(lang, `meshError.${err.code}`, fields);
}
