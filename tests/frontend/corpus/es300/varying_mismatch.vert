#version 300 es
in vec4 a_position;
out vec2 v_uv;
void main() {
    v_uv = a_position.xy;
    gl_Position = a_position;
}
