#version 300 es
// lines.vert: the mesh's triangle edges (the wireframe overlay), object to world to clip space,
// pulled a hair toward the eye so that the surface they lie on does not hide them.
precision highp float;

layout(location = 0) in vec3 a_position;   // object space (the same location as in shade.vert)
uniform mat4 u_model;            // object -> world
uniform mat4 u_viewProjection;   // world -> clip

void main() {
    gl_Position = u_viewProjection * (u_model * vec4(a_position, 1.0));
    gl_Position.z -= 0.0005 * gl_Position.w;   // in front of its own surface, behind any other
}
