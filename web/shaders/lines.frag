#version 300 es
// lines.frag: one flat colour per vector.
precision highp float;

uniform vec3 u_lineColour;
out vec4 o_colour;

void main() {
    o_colour = vec4(u_lineColour, 1.0);
}
