// lighting.glsl: the local lighting model of the lecture, one routine for both paths.
// shade.vert calls it per vertex (Gouraud), shade.frag per pixel; everything is in world space.
//
//   colour = k_e + I_ga * k_a
//          + sum_i att_i * spot_i * (I_a,i * k_a + I_d,i * k_d * max(N.L, 0) + I_s,i * k_s * spec^n)
//   clamped to [0, 1].

#define MAX_LIGHTS 8
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2
#define SPECULAR_BLINN_PHONG 0
#define SPECULAR_PHONG 1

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

// x^n with 0^0 = 1: GLSL leaves pow(0, 0) undefined and pow(x < 0, n) too.
float powSafe(float x, float n) {
    if (n == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, n);
}

// att = min(1 / (c1 + c2 d + c3 d^2), 1); a zero denominator gives 1.
float attenuation(float d, vec3 c) {
    float denominator = c.x + c.y * d + c.z * d * d;
    if (denominator <= 1.0) return 1.0;   // 1/denominator >= 1, so the cap wins (and no 1/0)
    return 1.0 / denominator;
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
    if (NdotL <= 0.0) return 0.0;
    if (u_specularModel == SPECULAR_PHONG) {
        vec3 R = 2.0 * NdotL * N - L;          // L mirrored about N
        return powSafe(max(dot(R, V), 0.0), u_shininess);
    }
    vec3 LplusV = L + V;
    float lengthLV = length(LplusV);
    if (lengthLV == 0.0) return 0.0;           // L = -V: the halfway vector is undefined
    vec3 H = LplusV / lengthLV;                // halfway between the light and the viewer
    return powSafe(max(dot(N, H), 0.0), u_shininess);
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
    if (u_lightType[i] == LIGHT_DIRECTIONAL) {
        t.L = -normalize(u_lightWorldDirection[i]);
    } else {
        vec3 toLight = u_lightWorldPosition[i] - P;
        float d = length(toLight);
        t.L = d > 0.0 ? toLight / d : N;   // a light at P itself: take it as straight above
        t.att = attenuation(d, u_attenuation[i]);
        if (u_lightType[i] == LIGHT_SPOT) {
            t.spot = spot(t.L, normalize(u_lightWorldDirection[i]), u_spotCosCutoff[i], u_spotExponent[i]);
        }
    }
    t.NdotL = dot(N, t.L);
    t.R = 2.0 * t.NdotL * N - t.L;
    vec3 LplusV = t.L + V;
    t.H = length(LplusV) > 0.0 ? normalize(LplusV) : vec3(0.0);
    t.diffuse = diffuseFactor(t.NdotL);
    t.specular = specularFactor(N, t.L, V, t.NdotL);
    float w = t.att * t.spot;
    t.I_ambient = w * u_terms.x * u_I_ambient[i] * u_k_ambient;
    t.I_diffuse = w * u_terms.y * u_I_diffuse[i] * u_k_diffuse * t.diffuse;
    t.I_specular = w * u_terms.z * u_I_specular[i] * u_k_specular * t.specular;
    return t;
}

// The part that needs no light: emission and the global ambient.
vec3 shadeBase() {
    return u_terms.w * u_k_emission                    // emission
         + u_terms.x * u_globalAmbient * u_k_ambient;  // global ambient
}

// The colour at world point P with unit normal N, seen along V (unit, towards the eye).
vec3 shade(vec3 P, vec3 N, vec3 V) {
    vec3 colour = shadeBase();
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_lightCount) break;
        LightTerms t = shadeLight(i, P, N, V);
        colour += t.I_ambient + t.I_diffuse + t.I_specular;
    }
    return clamp(colour, 0.0, 1.0);
}
