// shaders.js: fetch web/shaders/*.glsl and assemble them as reference/gl.py (shader_source)
// does: each `#include "file"` line replaced by that file, the defines after `#version`.

const INCLUDE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/m;

export async function shaderSource(name, defines = [], base = "shaders/") {
  const fetchText = async (file) => {
    const response = await fetch(base + file);
    if (!response.ok) throw new Error(`cannot load ${base}${file} (HTTP ${response.status})`);
    return response.text();
  };
  const expand = async (text) => {
    let m;
    while ((m = INCLUDE.exec(text)) !== null) {
      text = text.slice(0, m.index) + (await expand(await fetchText(m[1]))) + text.slice(m.index + m[0].length);
    }
    return text;
  };
  const text = await expand(await fetchText(name));
  const cut = text.indexOf("\n");
  return [text.slice(0, cut), ...defines.map((d) => `#define ${d}`), text.slice(cut + 1)].join("\n");
}
