#version 300 es
// lines.vert: the probe's vectors N, L, V, R, H as 3D segments, in world space.
precision highp float;

in vec3 a_position;              // world space
uniform mat4 u_viewProjection;   // world -> clip

void main() {
    gl_Position = u_viewProjection * vec4(a_position, 1.0);
}
