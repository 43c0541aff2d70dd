#version 300 es
// shade.vert: object to world to clip space; with SHADING_VERTEX defined, the lighting too
// (Gouraud: the colour is computed here and interpolated across the triangle); with SHADING_FLAT
// the lighting once per triangle (geometry's flatMesh gives every corner the triangle's centroid
// and geometric normal, so all three compute the same colour, passed on uninterpolated).
precision highp float;
precision highp int;

// Each attribute's location is written here once; the page and the harness read it from here.
layout(location = 0) in vec3 a_position;   // object space
layout(location = 1) in vec3 a_normal;     // object space (flat: the triangle's geometric normal)
#ifdef SHADING_FLAT
layout(location = 2) in vec3 a_centroid;   // object space: the triangle's centroid (a + b + c) / 3
#endif

uniform mat4 u_model;          // object -> world
uniform mat3 u_normalMatrix;   // inverse transpose of u_model's 3x3: right under non-uniform scale
uniform mat4 u_viewProjection; // world -> clip

#include "lighting.glsl"

#if defined(SHADING_FLAT)
flat out vec3 v_colour;            // one colour over the triangle
flat out vec3 v_worldPosition;     // the centroid, for the probe
flat out vec3 v_worldNormal;       // the geometric normal, for the probe
#elif defined(SHADING_VERTEX)
out vec3 v_colour;
#else
out vec3 v_worldPosition;
out vec3 v_worldNormal;
#endif

void main() {
    vec4 worldPosition = u_model * vec4(a_position, 1.0);
#ifdef PITFALL_MODEL_NORMALS
    vec3 worldNormal = normalize(mat3(u_model) * a_normal);   // wrong under non-uniform scale
#else
    vec3 worldNormal = normalize(u_normalMatrix * a_normal);
#endif
    gl_Position = u_viewProjection * worldPosition;
#if defined(SHADING_FLAT)
    vec3 P = (u_model * vec4(a_centroid, 1.0)).xyz;           // the equation at the centroid
    vec3 V = normalize(u_eyeWorldPosition - P);
    v_colour = shade(P, worldNormal, V);
    v_worldPosition = P;
    v_worldNormal = worldNormal;
#elif defined(SHADING_VERTEX)
    vec3 V = normalize(u_eyeWorldPosition - worldPosition.xyz);   // towards the eye
    v_colour = shade(worldPosition.xyz, worldNormal, V);          // clamped at the vertex
#else
    v_worldPosition = worldPosition.xyz;
    v_worldNormal = worldNormal;
#endif
}
