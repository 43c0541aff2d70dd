#version 300 es
// shade.frag: with SHADING_VERTEX the interpolated vertex colour; otherwise the lighting per pixel.
precision highp float;
precision highp int;

#include "lighting.glsl"

#ifdef SHADING_VERTEX
in vec3 v_colour;
#else
in vec3 v_worldPosition;
in vec3 v_worldNormal;
#endif

out vec4 o_colour;

void main() {
#ifdef SHADING_VERTEX
    o_colour = vec4(v_colour, 1.0);
#else
    vec3 N = normalize(v_worldNormal);                          // interpolation shortens it
    vec3 V = normalize(u_eyeWorldPosition - v_worldPosition);   // towards the eye
    o_colour = vec4(shade(v_worldPosition, N, V), 1.0);
#endif
}
