// gl/shaders.js: fetch web/shaders/*.glsl once, then assemble them as reference/tools/egl_app.py
// (shader_source) does: each `#include "file"` line replaced by that file, then right after the
// `#version` line the contract's generated #defines (data/params.json) and the scene's own
// (gl/uniforms.js shaderDefines: the specialized terms, SPECULAR_MODEL, ADD_EACH_LIGHT).
import { glslDefines } from "../scene/contract.js";

export const SHADER_FILES = ["lighting.glsl", "shade.vert", "shade.frag", "lines.vert", "lines.frag"];
const INCLUDE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/m;

export async function loadShaderFiles(base = "shaders/") {
  const texts = await Promise.all(SHADER_FILES.map(async (file) => {
    const response = await fetch(base + file);
    if (!response.ok) throw new Error(`cannot load ${base}${file} (HTTP ${response.status})`);
    return response.text();
  }));
  return Object.fromEntries(SHADER_FILES.map((f, i) => [f, texts[i]]));
}

// {name: location} of a vertex shader's attributes, as its `layout(location = N) in` lines say
// (the one place that numbers them; reference/tools/egl_app.py attribute_locations reads them too).
export function attributeLocations(source) {
  const found = source.matchAll(/^[ \t]*layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+\w+\s+(\w+)\s*;/gm);
  return Object.fromEntries(Array.from(found, (m) => [m[2], Number(m[1])]));
}

export function assemble(files, name, defines = []) {
  const expand = (text) => {
    let m;
    while ((m = INCLUDE.exec(text)) !== null) {
      text = text.slice(0, m.index) + expand(files[m[1]]) + text.slice(m.index + m[0].length);
    }
    return text;
  };
  const text = expand(files[name]);
  const cut = text.indexOf("\n");
  return [text.slice(0, cut), ...[...glslDefines(), ...defines].map((d) => `#define ${d}`), text.slice(cut + 1)].join("\n");
}
