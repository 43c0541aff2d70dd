// ui/mesh-wording.js: a bad mesh file's one message in Italian or English, from the words in
// params.json "messages" (reference/mesherrors.py formats the same codes from the same words;
// tests/test_meshfiles.py compares the two sides). Kept apart from mesh/errors.js, which the worker
// loads without the contract.
import { PARAMS } from "../scene/contract.js";

const WORDS = PARAMS.messages;

// The one-line message of a MeshFileError (or of its {code, data} as a worker posts it): the
// code's template in params.json "messages"."mesh_errors", its {placeholders} filled from the data
// ({allowed_formats} and {what} from "mesh_words"), as reference/mesherrors.py fills them.
export function formatMeshError(err, lang = "en") {
  const l = lang === "it" ? "it" : "en";
  const template = (WORDS.mesh_errors[err.code] || {})[l];
  if (!template) return String(err.message || err.code);
  const data = err.data || {};
  const fields = { ...data, allowed_formats: WORDS.mesh_words.allowed_formats[l] };
  if (data.kind !== undefined) fields.what = WORDS.mesh_words[data.kind][l];
  return template.replace(/\{(\w+)\}/g, (_, name) => String(fields[name]));
}
