// lighting.glsl: the local lighting model of the lecture, one routine for both paths.
// shade.vert calls it per vertex (Gouraud), shade.frag per pixel; everything is in world space.
//
//   colour = k_e + I_ga * k_a
//          + sum_i att_i * spot_i * (I_a,i * k_a + I_d,i * k_d * max(N.L, 0) + I_s,i * k_s * spec^n)
//   clamped to [0, 1].

// MAX_LIGHTS, LIGHT_*, SPECULAR_*, TERM_SLOT_* and PROBE_OUTPUT_* come from the contract
// (web/data/params.json), generated as #defines before this file by the page and the harness.

// Specialization: compiled with SPECIALIZED, the shader keeps only what the scene uses (the
// page and build.py define HAS_DIRECTIONAL / HAS_POINT / HAS_SPOT, TERM_AMBIENT / TERM_DIFFUSE /
// TERM_SPECULAR / TERM_EMISSION, USE_PHONG and LIGHT_COUNT n to match). Without it, the
// general shader handles every light type, term and model, switched by uniforms.
#ifndef SPECIALIZED
#define HAS_DIRECTIONAL
#define HAS_POINT
#define HAS_SPOT
#define TERM_AMBIENT
#define TERM_DIFFUSE
#define TERM_SPECULAR
#define TERM_EMISSION
#endif

// Material: k_a, k_d, k_s, k_e and the shininess exponent n.
uniform vec3 u_k_ambient;
uniform vec3 u_k_diffuse;
uniform vec3 u_k_specular;
uniform vec3 u_k_emission;
uniform float u_shininess;

// Scene-wide: the global ambient light I_ga, the switches of the four terms
// (x ambient, y diffuse, z specular, w emission; 1 on, 0 off) and the specular model.
uniform vec3 u_globalAmbient;
uniform vec4 u_terms;
uniform int u_specularModel;
uniform vec3 u_eyeWorldPosition;

// Lights, up to MAX_LIGHTS of them.
uniform int u_lightCount;
uniform int u_lightType[MAX_LIGHTS];
uniform vec3 u_lightWorldPosition[MAX_LIGHTS];   // point and spot lights
uniform vec3 u_lightWorldDirection[MAX_LIGHTS];  // the way the light travels (directional, spot)
uniform vec3 u_I_ambient[MAX_LIGHTS];
uniform vec3 u_I_diffuse[MAX_LIGHTS];
uniform vec3 u_I_specular[MAX_LIGHTS];
uniform vec3 u_attenuation[MAX_LIGHTS];          // c1, c2, c3
uniform float u_spotCosCutoff[MAX_LIGHTS];       // cos(cutoff); -1 (cutoff 180) means no cone
uniform float u_spotExponent[MAX_LIGHTS];

// Pitfalls: each PITFALL_* define switches one guard off, to show in class what it is for
// (the page's "pitfall" menu; build.py bench measures each against the correct shader).
//   PITFALL_NO_GATE        specular on the unlit side (no N.L > 0 gate)
//   PITFALL_RAW_POW        pow(0, 0) and pow of a negative base left to the GPU
//   PITFALL_NO_ZERO_CHECK  normalize(0) where L = -V (H) or the light sits on the point (L)
//   PITFALL_UNCAPPED       1 / (c1 + c2 d + c3 d^2) without the cap min(..., 1)
//   PITFALL_MODEL_NORMALS  (shade.vert) normals through the model matrix, not its inverse transpose
//   PITFALL_UNNORMALIZED   (shade.frag) the interpolated normal used without renormalizing

// x^n with 0^0 = 1: GLSL leaves pow(0, 0) undefined and pow(x < 0, n) too.
float powSafe(float x, float n) {
#ifdef PITFALL_RAW_POW
    return pow(x, n);
#else
    if (n == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, n);
#endif
}

// att = min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1.
float attenuation(float d, vec3 c) {
    float denominator = c.x + c.y * d + c.z * d * d;
#ifdef PITFALL_UNCAPPED
    return 1.0 / denominator;
#else
    if (denominator <= 1.0) return 1.0;   // 1/denominator >= 1, so the cap wins (and no 1/0)
    return 1.0 / denominator;
#endif
}

// Spot factor: 0 outside the cone, (cos of the angle from the axis)^exponent inside.
float spot(vec3 L, vec3 D, float cosCutoff, float exponent) {
    if (cosCutoff <= -1.0) return 1.0;     // cutoff 180: no cone at all
    float s = dot(-L, D);                  // cosine of the angle between the axis and the ray
    if (s < cosCutoff) return 0.0;         // outside the cone
    return powSafe(s, exponent);
}

// Lambert's cosine law.
float diffuseFactor(float NdotL) {
    return max(NdotL, 0.0);
}

// Phong (R.V)^n or Blinn-Phong (N.H)^n; never a highlight on the unlit side.
float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {
#ifndef PITFALL_NO_GATE
    if (NdotL <= 0.0) return 0.0;
#endif
#if defined(SPECIALIZED) && defined(USE_PHONG)
    if (true) {
#elif defined(SPECIALIZED)
    if (false) {
#else
    if (u_specularModel == SPECULAR_PHONG) {
#endif
        vec3 R = 2.0 * NdotL * N - L;          // L mirrored about N
#ifdef PITFALL_RAW_POW
        return powSafe(dot(R, V), u_shininess);
#else
        return powSafe(max(dot(R, V), 0.0), u_shininess);
#endif
    }
    vec3 LplusV = L + V;
    float lengthLV = length(LplusV);
#ifndef PITFALL_NO_ZERO_CHECK
    if (lengthLV == 0.0) return 0.0;           // L = -V: the halfway vector is undefined
#endif
    vec3 H = LplusV / lengthLV;                // halfway between the light and the viewer
#ifdef PITFALL_RAW_POW
    return powSafe(dot(N, H), u_shininess);
#else
    return powSafe(max(dot(N, H), 0.0), u_shininess);
#endif
}

// Everything one light does at P: the vectors, the factors and its three terms.
struct LightTerms {
    vec3 L;            // unit, from P towards the light
    vec3 R;            // L mirrored about N (Phong)
    vec3 H;            // halfway between L and V (Blinn-Phong)
    float NdotL;
    float att;         // distance attenuation
    float spot;        // spotlight cone
    float diffuse;     // max(N.L, 0)
    float specular;    // (R.V)^n or (N.H)^n, gated by N.L > 0
    vec3 I_ambient;    // att * spot * I_a * k_a
    vec3 I_diffuse;    // att * spot * I_d * k_d * diffuse
    vec3 I_specular;   // att * spot * I_s * k_s * specular
};

LightTerms shadeLight(int i, vec3 P, vec3 N, vec3 V) {
    LightTerms t;
    t.att = 1.0;
    t.spot = 1.0;
    t.L = N;
#ifdef HAS_DIRECTIONAL
    if (u_lightType[i] == LIGHT_DIRECTIONAL) {
        t.L = -normalize(u_lightWorldDirection[i]);
    } else
#endif
    {
#if defined(HAS_POINT) || defined(HAS_SPOT)
        vec3 toLight = u_lightWorldPosition[i] - P;
        float d = length(toLight);
#ifdef PITFALL_NO_ZERO_CHECK
        t.L = toLight / d;
#else
        t.L = d > 0.0 ? toLight / d : N;   // a light at P itself: take it as straight above
#endif
        t.att = attenuation(d, u_attenuation[i]);
#endif
#ifdef HAS_SPOT
        if (u_lightType[i] == LIGHT_SPOT) {
            t.spot = spot(t.L, normalize(u_lightWorldDirection[i]), u_spotCosCutoff[i], u_spotExponent[i]);
        }
#endif
    }
    t.NdotL = dot(N, t.L);
    t.R = 2.0 * t.NdotL * N - t.L;
    vec3 LplusV = t.L + V;
    t.H = length(LplusV) > 0.0 ? normalize(LplusV) : vec3(0.0);
    t.diffuse = diffuseFactor(t.NdotL);
    float w = t.att * t.spot;
#ifdef TERM_AMBIENT
    t.I_ambient = w * u_terms.x * u_I_ambient[i] * u_k_ambient;
#else
    t.I_ambient = vec3(0.0);
#endif
#ifdef TERM_DIFFUSE
    t.I_diffuse = w * u_terms.y * u_I_diffuse[i] * u_k_diffuse * t.diffuse;
#else
    t.I_diffuse = vec3(0.0);
#endif
#ifdef TERM_SPECULAR
    t.specular = specularFactor(N, t.L, V, t.NdotL);
    t.I_specular = w * u_terms.z * u_I_specular[i] * u_k_specular * t.specular;
#else
    t.specular = 0.0;
    t.I_specular = vec3(0.0);
#endif
    return t;
}

// The part that needs no light: emission and the global ambient.
vec3 shadeBase() {
    vec3 base = vec3(0.0);
#ifdef TERM_EMISSION
    base += u_terms.w * u_k_emission;                  // emission
#endif
#ifdef TERM_AMBIENT
    base += u_terms.x * u_globalAmbient * u_k_ambient; // global ambient
#endif
    return base;
}

// The colour at world point P with unit normal N, seen along V (unit, towards the eye).
vec3 shade(vec3 P, vec3 N, vec3 V) {
    vec3 colour = shadeBase();
#ifdef LIGHT_COUNT
    for (int i = 0; i < LIGHT_COUNT; ++i) {    // a constant: the compiler may unroll it
#else
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_lightCount) break;
#endif
        LightTerms t = shadeLight(i, P, N, V);
        colour += t.I_ambient + t.I_diffuse + t.I_specular;
    }
    return clamp(colour, 0.0, 1.0);
}
