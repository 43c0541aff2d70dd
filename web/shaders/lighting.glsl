// lighting.glsl: the local lighting model of the lecture, one routine for both paths.
// shade.vert calls it per vertex (Gouraud), shade.frag per pixel; everything is in world space.
//
//   colour = k_e + I_ga k_a
//          + sum_i att_i spot_i (I_a,i k_a + I_d,i k_d max(N.L, 0) + I_s,i k_s max(R.V, 0)^n)
//   clamped to [0, 1]          (Blinn-Phong: max(N.H, 0)^n in place of max(R.V, 0)^n)
//
// One name per quantity, what arrives apart from what is reflected:
//   I_a,i  I_d,i  I_s,i     light i's intensities (the scene's; times k, the u_*Product uniforms)
//   incidentLight           what arrives at P from light i: L, att_i, spot_i
//   reflectedLight          what P reflects of it: att_i spot_i I_a,i k_a, ... (.ambient, .diffuse, .specular)
//
// It reads in the lecture's order: 1. what arrives at P from light i (L, the attenuation, the spot
// factor), 2. what the surface does with it (the ambient, diffuse and specular terms), 3. what
// needs no light (emission and the global ambient), then the sum.
//
// MAX_LIGHTS, LIGHT_*, SPECULAR_* and PROBE_OUTPUT_* are the contract
// (web/data/params.json): web/js/gl/shaders.js and reference/tools/egl_app.py write them as #defines
// before this file. Specialized (as the page always draws; web/js/gl/uniforms.js and
// reference/transforms.py write the defines), the shader keeps only the terms the scene uses
// (TERM_AMBIENT, ...), fixes SPECULAR_MODEL, and ADD_EACH_LIGHT calls lightColour once per light
// with its index and type as constants, so the compiler drops every branch the scene never takes.
#ifndef SPECIALIZED
#define TERM_AMBIENT
#define TERM_DIFFUSE
#define TERM_SPECULAR
#define TERM_EMISSION
#endif
#ifndef SPECULAR_MODEL
#define SPECULAR_MODEL u_specularModel
#endif

// The products of a light's intensity and the material's coefficient (I_a k_a, I_d k_d, I_s k_s),
// times the term's switch (1 on, 0 off), are the same for every pixel: the page and the reference
// multiply them once, on the CPU (web/js/gl/uniforms.js, reference/transforms.py), and the shader
// receives the products, as in the classic textbooks' "ambientProduct".

// Material: the shininess exponent n; emission k_e and the global ambient I_ga k_a (each times
// its term's switch).
uniform float u_shininess;
uniform vec3 u_emission;                           // k_e
uniform vec3 u_globalAmbientProduct;               // I_ga k_a

// Scene-wide: the specular model and the eye.
uniform int u_specularModel;
uniform vec3 u_eyeWorldPosition;

// Lights, up to MAX_LIGHTS of them.
uniform int u_lightCount;
uniform int u_lightType[MAX_LIGHTS];
uniform vec3 u_lightWorldPosition[MAX_LIGHTS];   // point and spot lights
uniform vec3 u_lightWorldDirection[MAX_LIGHTS];  // unit: the way the light travels (directional, spot)
uniform vec3 u_ambientProduct[MAX_LIGHTS];       // I_a k_a
uniform vec3 u_diffuseProduct[MAX_LIGHTS];       // I_d k_d
uniform vec3 u_specularProduct[MAX_LIGHTS];      // I_s k_s
uniform vec3 u_attenuation[MAX_LIGHTS];          // c1, c2, c3
uniform float u_spotCosCutoff[MAX_LIGHTS];       // cos(cutoff); -1 (cutoff 180) means no cone
uniform float u_spotExponent[MAX_LIGHTS];

// Pitfalls: each PITFALL_* define switches one guard off, to show in class what it is for
// (the page's "pitfall" menu; contract.pitfalls; build.py bench measures each one).
//   PITFALL_NO_GATE        specular on the unlit side (no N.L > 0 gate)
//   PITFALL_RAW_POW        pow(0, 0) and pow of a negative base left to the GPU
//   PITFALL_NO_ZERO_CHECK  normalize(0) where L = -V (H) or the light sits on the point (L)
//   PITFALL_UNCAPPED       1 / (c1 + c2 d + c3 d^2) without the cap min(..., 1)
//   PITFALL_MODEL_NORMALS  (shade.vert) normals through the model matrix, not its inverse transpose
//   PITFALL_UNNORMALIZED   (shade.frag) the interpolated normal used without renormalizing

// A note on the guards. A test that differs from pixel to pixel (x <= 0, N.L <= 0) computes the
// value first and then chooses (`test ? value : 0.0`) rather than branching around it: software
// WebGL (SwiftShader) pays for every branch that neighbouring pixels take differently, once per
// light. A test on a uniform, the same for every pixel (n == 0, a cutoff of 180), stays an `if`.

// x^n with 0^0 = 1: GLSL leaves pow(0, 0) undefined and pow(x < 0, n) too.
float powSafe(float x, float n) {
#ifdef PITFALL_RAW_POW
    return pow(x, n);
#else
    if (n == 0.0) return 1.0;
    float p = pow(x, n);
    return x > 0.0 ? p : 0.0;             // whatever pow made of x <= 0 is not used
#endif
}

// max(cos, 0): past 90 degrees nothing is reflected (Lambert's max(N.L, 0), the specular cosines).
float positive(float cosine) {
    return max(cosine, 0.0);
}

// max(cos, 0)^n, the specular factor's power (the raw-pow pitfall: pow(cos, n) as it is).
float positivePow(float cosine, float n) {
#ifdef PITFALL_RAW_POW
    return pow(cosine, n);
#else
    return powSafe(positive(cosine), n);
#endif
}

// ---------------------------------------------------------------------------------------------
// 1. What arrives at P from light i

// att = min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1.
float attenuation(float d, vec3 c) {
    float denominator = c.x + c.y * d + c.z * d * d;
#ifdef PITFALL_UNCAPPED
    return 1.0 / denominator;
#else
    return 1.0 / max(denominator, 1.0);   // the cap, and no 1/0: below 1, 1/denominator > 1
#endif
}

// The spot factor: 0 outside the cone, (cos of the angle from the axis D)^exponent inside.
float spotFactor(vec3 L, vec3 D, float cosCutoff, float exponent) {
    if (cosCutoff <= -1.0) return 1.0;     // cutoff 180: no cone at all
    float s = dot(-L, D);                  // cosine of the angle between the axis and the ray
    float inside = powSafe(s, exponent);
    return s >= cosCutoff ? inside : 0.0;  // 0 outside the cone
}

// What arrives at P from light i: its direction and how much of it.
struct IncidentLight {
    vec3 L;         // unit, from P towards the light
    float att;      // distance attenuation (1 for a directional light)
    float spot;     // spotlight cone (1 for the other lights)
};

IncidentLight incidentLight(int i, int type, vec3 P, vec3 N) {
    IncidentLight light = IncidentLight(N, 1.0, 1.0);
    if (type == LIGHT_DIRECTIONAL) {                      // the sun: the same L everywhere
        light.L = -u_lightWorldDirection[i];
        return light;
    }
    vec3 toLight = u_lightWorldPosition[i] - P;           // a bulb: L varies over the surface
    float d = length(toLight);
#ifdef PITFALL_NO_ZERO_CHECK
    light.L = toLight / d;
#else
    vec3 L = toLight / d;
    light.L = d > 0.0 ? L : N;                            // a light at P itself: straight above
#endif
    light.att = attenuation(d, u_attenuation[i]);
    if (type == LIGHT_SPOT) {                             // a spot: a bulb inside a cone
        light.spot = spotFactor(light.L, u_lightWorldDirection[i], u_spotCosCutoff[i], u_spotExponent[i]);
    }
    return light;
}

// ---------------------------------------------------------------------------------------------
// 2. What the surface does with it

// R: L mirrored about N (Phong).
vec3 reflected(vec3 N, vec3 L, float NdotL) {
    return 2.0 * NdotL * N - L;
}

// H: halfway between L and V (Blinn-Phong); 0 where L = -V, since there is none.
vec3 halfway(vec3 L, vec3 V) {
    vec3 LplusV = L + V;
    float lengthLV = length(LplusV);
    vec3 H = LplusV / lengthLV;
#ifdef PITFALL_NO_ZERO_CHECK
    return H;
#else
    return lengthLV > 0.0 ? H : vec3(0.0);
#endif
}

// The specular factor: Phong max(R.V, 0)^n or Blinn-Phong max(N.H, 0)^n; no highlight on the unlit side.
float specularFactor(vec3 N, vec3 L, vec3 V, float NdotL) {
    bool lit = true;
#ifndef PITFALL_NO_GATE
    lit = NdotL > 0.0;                     // the unlit side has no highlight
#endif
    float spec;                            // the cosine raised to n
    if (SPECULAR_MODEL == SPECULAR_PHONG) {
        spec = positivePow(dot(reflected(N, L, NdotL), V), u_shininess);
    } else {
        vec3 H = halfway(L, V);
        spec = positivePow(dot(N, H), u_shininess);
#ifndef PITFALL_NO_ZERO_CHECK
        bool hasH = H != vec3(0.0);        // L = -V: no halfway vector, no highlight
        lit = lit && hasH;
#endif
    }
    return lit ? spec : 0.0;
}

// What P reflects of light i, term by term.
struct ReflectedLight {
    vec3 ambient;       // att spot I_a k_a
    vec3 diffuse;       // att spot I_d k_d max(N.L, 0)
    vec3 specular;      // att spot I_s k_s specularFactor
};

// Everything light i does at P, step by step (the probe reads each part).
struct LightTerms {
    IncidentLight incidentLight;     // what arrives: L, att, spot
    float NdotL;                     // N.L
    float diffuseFactor;             // max(N.L, 0)
    float specularFactor;            // max(R.V, 0)^n or max(N.H, 0)^n (raised to n), 0 where N.L <= 0
    ReflectedLight reflectedLight;   // what P reflects of it
};

// What the surface at P reflects of the light that arrives there (light i's `incidentLight`).
LightTerms surfaceTerms(int i, IncidentLight incident, vec3 N, vec3 V) {
    ReflectedLight none = ReflectedLight(vec3(0.0), vec3(0.0), vec3(0.0));
    LightTerms t = LightTerms(incident, 0.0, 0.0, 0.0, none);
    t.NdotL = dot(N, t.incidentLight.L);
    t.diffuseFactor = positive(t.NdotL);                                    // Lambert: max(N.L, 0)
    float w = t.incidentLight.att * t.incidentLight.spot;                   // how much of light i arrives
#ifdef TERM_AMBIENT
    t.reflectedLight.ambient = w * u_ambientProduct[i];                     // att spot I_a k_a
#endif
#ifdef TERM_DIFFUSE
    t.reflectedLight.diffuse = (w * t.diffuseFactor) * u_diffuseProduct[i]; // att spot I_d k_d max(N.L, 0)
#endif
#ifdef TERM_SPECULAR
    t.specularFactor = specularFactor(N, t.incidentLight.L, V, t.NdotL);
    t.reflectedLight.specular = (w * t.specularFactor) * u_specularProduct[i];   // att spot I_s k_s max(R.V, 0)^n
#endif
    return t;
}

// Light i at P, everything the probe reads (the picture adds lightColour, which skips what it can).
LightTerms shadeLight(int i, int type, vec3 P, vec3 N, vec3 V) {
    return surfaceTerms(i, incidentLight(i, type, P, N), N, V);
}

// The three reflected terms added.
vec3 lightSum(LightTerms t) {
    return t.reflectedLight.ambient + t.reflectedLight.diffuse + t.reflectedLight.specular;
}

// Light i's share of the colour at P. Outside a spot's cone nothing of it arrives and the rest is
// skipped: a test whole regions of pixels answer alike, so a branch that is cheap even in software.
vec3 lightColour(int i, int type, vec3 P, vec3 N, vec3 V) {
    IncidentLight incident = incidentLight(i, type, P, N);
    if (type == LIGHT_SPOT && incident.spot == 0.0) return vec3(0.0);
    return lightSum(surfaceTerms(i, incident, N, V));
}

// ---------------------------------------------------------------------------------------------
// 3. What needs no light: emission and the global ambient

vec3 shadeBase() {
    vec3 base = vec3(0.0);
#ifdef TERM_EMISSION
    base += u_emission;                  // k_e
#endif
#ifdef TERM_AMBIENT
    base += u_globalAmbientProduct;      // I_ga k_a
#endif
    return base;
}

// The colour at world point P with unit normal N, seen along V (unit, towards the eye).
vec3 shade(vec3 P, vec3 N, vec3 V) {
    vec3 colour = shadeBase();
#ifdef ADD_EACH_LIGHT
    ADD_EACH_LIGHT(colour, P, N, V)          // specialized: colour += lightColour(0, LIGHT_..., P, N, V); ...
#else
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_lightCount) break;
        colour += lightColour(i, u_lightType[i], P, N, V);
    }
#endif
    return clamp(colour, 0.0, 1.0);
}
