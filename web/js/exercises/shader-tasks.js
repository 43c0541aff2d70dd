// exercises/shader-tasks.js: the six functions of the lighting routine (web/shaders/lighting.glsl)
// the student writes in "write the shader", in the lecture's order. Each task says where the
// student's function goes in the project's shader: `cut` the project's own function it replaces
// (from its signature to its closing brace) or `at` the line it goes before, and `calls` the
// project's lines that then call it. `answer` is one right solution (what the page shows after
// "show the answer"); `pitfalls` the contract's pitfalls (contract.pitfalls keys) a student's
// result is compared with, each written as that task's function with the guard left out.

// The project's clamp at the end of shade(), which the check leaves out (tasks 1-5) so that a NaN
// the student's function makes reaches the float image instead of being clamped away.
export const CLAMP = "return clamp(colour, 0.0, 1.0);";

const DIFFUSE_SIG = "float diffuseFactor(vec3 N, vec3 L)";
const SPECULAR_SIG = "float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL)";
const ATT_SIG = "float attenuation(float d, vec3 c)";
const SPOT_SIG = "float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent)";
const SHADE_SIG = "vec3 shade(vec3 P, vec3 N, vec3 V)";

const fn = (sig, ...body) => `${sig} {\n${body.map((l) => `    ${l}`).join("\n")}\n}\n`;
// A starter: its signature broken after the comma at `cut` (so that no line is longer than a
// tablet's editor shows, ~48 characters), its comment lines (the page's words, in its language:
// exercises/shader.js), then its code. comments: [line] -> the starter's text.
const wrap = (sig, cut) => (cut ? sig.replace(`${cut}, `, `${cut},\n        `) : sig);
const starter = (sig, cut, ...code) => (comments) => fn(wrap(sig, cut), ...comments.map((c) => `// ${c}`), ...code);

export const TASKS = [
  { id: "diffuse", at: "// What P reflects of light i, term by term.",
    calls: [["t.diffuseFactor = positive(t.NdotL);", "t.diffuseFactor = diffuseFactor(N, t.incidentLight.L);"]],
    start: starter(DIFFUSE_SIG, "", "return 0.0;"),
    answer: fn(DIFFUSE_SIG, "return max(dot(N, L), 0.0);"),
    pitfalls: {} },
  { id: "phong", cut: SPECULAR_SIG, model: "phong",
    start: starter(SPECULAR_SIG, "vec3 V", "return 0.0;"),
    answer: fn(wrap(SPECULAR_SIG, "vec3 V"), "if (NdotL <= 0.0) return 0.0;", "vec3 R = 2.0 * NdotL * N - L;", "return positivePow(dot(R, V), u_shininess);"),
    pitfalls: {
      "no-gate": fn(SPECULAR_SIG, "vec3 R = 2.0 * NdotL * N - L;", "return positivePow(dot(R, V), u_shininess);"),
      "raw-pow": fn(SPECULAR_SIG, "if (NdotL <= 0.0) return 0.0;", "vec3 R = 2.0 * NdotL * N - L;", "return pow(dot(R, V), u_shininess);"),
    } },
  { id: "blinn", cut: SPECULAR_SIG, model: "blinn-phong",
    start: starter(SPECULAR_SIG, "vec3 V", "return 0.0;"),
    answer: fn(wrap(SPECULAR_SIG, "vec3 V"), "vec3 LplusV = L + V;", "if (NdotL <= 0.0 || length(LplusV) == 0.0) return 0.0;",
      "vec3 H = LplusV / length(LplusV);", "return positivePow(dot(N, H), u_shininess);"),
    pitfalls: {
      "no-gate": fn(SPECULAR_SIG, "vec3 LplusV = L + V;", "if (length(LplusV) == 0.0) return 0.0;",
        "return positivePow(dot(N, LplusV / length(LplusV)), u_shininess);"),
      "raw-pow": fn(SPECULAR_SIG, "vec3 LplusV = L + V;", "if (NdotL <= 0.0 || length(LplusV) == 0.0) return 0.0;",
        "return pow(dot(N, LplusV / length(LplusV)), u_shininess);"),
      "no-zero-check": fn(SPECULAR_SIG, "if (NdotL <= 0.0) return 0.0;", "return pow(dot(N, normalize(L + V)), u_shininess);"),
    } },
  { id: "attenuation", cut: ATT_SIG,
    start: starter(ATT_SIG, "", "return 1.0;"),
    answer: fn(ATT_SIG, "return min(1.0 / (c.x + c.y * d + c.z * d * d), 1.0);"),
    pitfalls: { uncapped: fn(ATT_SIG, "return 1.0 / (c.x + c.y * d + c.z * d * d);") } },
  { id: "spot", cut: SPOT_SIG,
    start: starter(SPOT_SIG, "vec3 D", "return 1.0;"),
    answer: fn(wrap(SPOT_SIG, "vec3 D"), "if (cosCutoff <= -1.0) return 1.0;", "float s = dot(-L, D);", "return s >= cosCutoff ? powSafe(s, exponent) : 0.0;"),
    pitfalls: {} },
  { id: "sum", cut: SHADE_SIG, unnormalized: true, keepClamp: true,
    start: starter(SHADE_SIG, "", "vec3 colour = u_emission", "            + u_globalAmbientProduct;", "return clamp(colour, 0.0, 1.0);"),
    answer: fn(SHADE_SIG, "vec3 n = normalize(N);", "vec3 colour = u_emission + u_globalAmbientProduct;",
      "for (int i = 0; i < MAX_LIGHTS; ++i) {", "    if (i >= u_lightCount) break;",
      "    IncidentLight light =", "        incidentLight(i, u_lightType[i], P, n);", "    float NdotL = dot(n, light.L);",
      "    vec3 terms = u_ambientProduct[i]", "               + max(NdotL, 0.0) * u_diffuseProduct[i]",
      "               + specularFactor(n, light.L, V, NdotL)", "                 * u_specularProduct[i];",
      "    colour += light.att * light.spot * terms;", "}", "return clamp(colour, 0.0, 1.0);"),
    pitfalls: {} },
];
TASKS[5].pitfalls.unnormalized = TASKS[5].answer.replace("vec3 n = normalize(N);", "vec3 n = N;");

// The function that starts at `sig` in `text`: [start, end) up to its closing brace.
function span(text, sig) {
  const start = text.indexOf(sig);
  if (start < 0) throw new Error(`lighting.glsl has no ${sig}`);
  let depth = 0;
  for (let i = text.indexOf("{", start); i < text.length; i++) {
    if (text[i] === "{") depth += 1;
    else if (text[i] === "}" && --depth === 0) return [start, i + 1];
  }
  throw new Error(`${sig} has no closing brace`);
}

// Where the student's function goes: lighting.glsl with it removed, as [before, after] (the
// student's code goes between them), the project's calls already made to call it.
export function slot(lighting, task) {
  let text = lighting;
  for (const [from, to] of task.calls || []) text = text.replace(from, to);
  if (!task.keepClamp) text = text.replace(CLAMP, "return colour;");
  if (task.cut) { const [a, b] = span(text, task.cut); return [text.slice(0, a), text.slice(b)]; }
  const at = text.indexOf(task.at);
  return [text.slice(0, at), text.slice(at)];
}

// The project's own function of the task (what the check compares with), cut from lighting.glsl;
// the diffuse factor, which the project writes inline, as its answer.
export function projectFunction(lighting, task) {
  if (!task.cut) return task.answer;
  const [a, b] = span(lighting, task.cut);
  return lighting.slice(a, b) + "\n";
}

// The loop guard: every loop of the student's code also stops after LOOP_LIMIT turns in all (per
// vertex or pixel), so a loop that would run for ever cannot hang the GPU, and the drawn colour
// then says so (LOOP_MARK, far below any colour). The rewrite keeps the student's lines where they are.
export const LOOP_LIMIT = 1024;
export const LOOP_MARK = -1.0e6;
export const GUARD_DECLARATION = `int studentLoopGuard = 0;   // the loop guard (exercises/shader-tasks.js)\n`;
const GUARD = `(++studentLoopGuard < ${LOOP_LIMIT})`;

// The index just past the parenthesis that closes the one at text[open].
function closing(text, open) {
  let depth = 0;
  for (let i = open; i < text.length; i++) {
    if (text[i] === "(") depth += 1;
    else if (text[i] === ")" && --depth === 0) return i;
  }
  return -1;
}

// `code` with each for's and while's condition ANDed with the guard.
export function guardLoops(code) {
  let out = "", at = 0;
  const loop = /\b(for|while)\s*\(/g;
  let m;
  while ((m = loop.exec(code)) !== null) {
    const open = m.index + m[0].length - 1, close = closing(code, open);
    if (close < 0) break;
    const inside = code.slice(open + 1, close);
    let guarded;
    if (m[1] === "while") guarded = `(${inside}) && ${GUARD}`;
    else {
      const parts = inside.split(";");
      if (parts.length !== 3) continue;
      guarded = `${parts[0]}; (${parts[1].trim() || "true"}) && ${GUARD};${parts[2]}`;
    }
    out += code.slice(at, open + 1) + guarded;
    at = close;
    loop.lastIndex = close;
  }
  return out + code.slice(at);
}

// The shader files' lines where a colour is made, and the same with the guard's mark after them.
export const GUARD_MARKS = {
  "shade.frag": ["o_colour = vec4(shade(v_worldPosition, N, V), 1.0);",
    `o_colour = vec4(shade(v_worldPosition, N, V), 1.0); if (studentLoopGuard >= ${LOOP_LIMIT}) o_colour = vec4(${LOOP_MARK.toExponential()});`],
  "shade.vert": ["v_colour = shade(worldPosition.xyz, worldNormal, V);          // clamped at the vertex",
    `v_colour = shade(worldPosition.xyz, worldNormal, V); if (studentLoopGuard >= ${LOOP_LIMIT}) v_colour = vec3(${LOOP_MARK.toExponential()});`],
};
