#version 300 es
// shade.frag: with SHADING_VERTEX the interpolated vertex colour, with SHADING_FLAT the triangle's
// one colour; otherwise the lighting per pixel. The probe asks the equation at the pixel, or, flat,
// at the triangle's centroid on its geometric normal (what the flat colour was computed from).
precision highp float;
precision highp int;

#include "lighting.glsl"

#if defined(SHADING_FLAT)
flat in vec3 v_colour;
flat in vec3 v_worldPosition;
flat in vec3 v_worldNormal;
#elif defined(SHADING_VERTEX)
in vec3 v_colour;
#else
in vec3 v_worldPosition;
in vec3 v_worldNormal;
#endif

out vec4 o_colour;

#ifdef PROBE
// The probe: the page clicks a pixel and asks, one quantity per pass, what this very routine
// computed there; the answer goes to a float framebuffer, so the numbers are the shader's own.
uniform int u_probeOutput;   // which quantity: PROBE_OUTPUT_* (contract.probe_outputs)
uniform int u_probeLight;    // of which light

vec4 probe(vec3 P, vec3 N, vec3 V) {
    if (u_probeOutput == PROBE_OUTPUT_P) return vec4(P, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_N) return vec4(N, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_V) return vec4(V, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_EMISSION) return vec4(u_emission, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_GLOBAL_AMBIENT) return vec4(u_globalAmbientProduct, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_COLOUR) return vec4(shade(P, N, V), 1.0);
    LightTerms t = shadeLight(u_probeLight, u_lightType[u_probeLight], P, N, V);
    vec3 L = t.incidentLight.L;
    if (u_probeOutput == PROBE_OUTPUT_L) return vec4(L, t.NdotL);
    vec3 R = reflected(N, L, t.NdotL), H = halfway(L, V);   // both, whichever the model uses
    if (u_probeOutput == PROBE_OUTPUT_R) return vec4(R, dot(R, V));
    if (u_probeOutput == PROBE_OUTPUT_H) return vec4(H, dot(N, H));
    IncidentLight incident = t.incidentLight;
    if (u_probeOutput == PROBE_OUTPUT_FACTORS) return vec4(incident.att, incident.spot, t.diffuseFactor, t.specularFactor);
    // what P reflects of light i (the contract's I_ambient, I_diffuse, I_specular)
    if (u_probeOutput == PROBE_OUTPUT_I_AMBIENT) return vec4(t.reflectedLight.ambient, 1.0);
    if (u_probeOutput == PROBE_OUTPUT_I_DIFFUSE) return vec4(t.reflectedLight.diffuse, 1.0);
    return vec4(t.reflectedLight.specular, 1.0);             // PROBE_OUTPUT_I_SPECULAR
}
#endif

void main() {
#if defined(SHADING_FLAT) && defined(PROBE)
    o_colour = probe(v_worldPosition, v_worldNormal, normalize(u_eyeWorldPosition - v_worldPosition));
#elif defined(SHADING_VERTEX) || defined(SHADING_FLAT)
    o_colour = vec4(v_colour, 1.0);
#else
#ifdef PITFALL_UNNORMALIZED
    vec3 N = v_worldNormal;                                     // shorter than 1 inside triangles
#else
    vec3 N = normalize(v_worldNormal);                          // interpolation shortens it
#endif
    vec3 V = normalize(u_eyeWorldPosition - v_worldPosition);   // towards the eye
#ifdef PROBE
    o_colour = probe(v_worldPosition, N, V);                    // the same N and V as the pixel's
#else
    o_colour = vec4(shade(v_worldPosition, N, V), 1.0);
#endif
#endif
}
