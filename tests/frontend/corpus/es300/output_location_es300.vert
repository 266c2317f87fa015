#version 300 es
// expect: reject 5
// ES 3.00 has no layout(location) on vertex outputs (ES 3.10 does).
layout(location = 0) in vec4 a_position;
layout(location = 0) out vec4 v_color;
void main() {
    v_color = a_position;
    gl_Position = a_position;
}
