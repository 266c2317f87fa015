#version 300 es
precision mediump float;
in vec3 v_normal;
flat in int v_instance;
layout(location = 0) out vec4 fragColor;
void main() {
    float shade = v_instance % 2 == 0 ? 1.0 : 0.5;
    fragColor = vec4(normalize(v_normal) * 0.5 * shade + 0.5, 1.0);
}
