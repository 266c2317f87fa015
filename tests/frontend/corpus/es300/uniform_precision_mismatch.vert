#version 300 es
uniform highp float u_scale;
in vec4 a_position;
void main() {
    gl_Position = a_position * u_scale;
}
