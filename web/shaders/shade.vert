#version 300 es
// shade.vert: object to world to clip space; with SHADING_VERTEX defined, the lighting too
// (Gouraud: the colour is computed here and interpolated across the triangle).
precision highp float;
precision highp int;

in vec3 a_position;        // object space
in vec3 a_normal;          // object space

uniform mat4 u_model;          // object -> world
uniform mat3 u_normalMatrix;   // inverse transpose of u_model's 3x3: right under non-uniform scale
uniform mat4 u_viewProjection; // world -> clip

#include "lighting.glsl"

#ifdef SHADING_VERTEX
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
#ifdef SHADING_VERTEX
    vec3 V = normalize(u_eyeWorldPosition - worldPosition.xyz);   // towards the eye
    v_colour = shade(worldPosition.xyz, worldNormal, V);          // clamped at the vertex
#else
    v_worldPosition = worldPosition.xyz;
    v_worldNormal = worldNormal;
#endif
}
