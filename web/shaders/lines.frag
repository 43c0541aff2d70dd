#version 300 es
// lines.frag: one flat colour (the wireframe's edges; the renderer blends it over the shading).
precision highp float;

uniform vec3 u_lineColour;
out vec4 o_colour;

void main() {
    o_colour = vec4(u_lineColour, 1.0);
}
