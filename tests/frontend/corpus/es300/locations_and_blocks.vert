#version 300 es
// expect: accept
// ES 3.00 allows layout(location) on vertex inputs and uniform blocks with std140.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(std140) uniform Camera {
    mat4 u_view;
    mat4 u_projection;
};
out vec3 v_normal;
flat out int v_instance;
void main() {
    v_normal = a_normal;
    v_instance = gl_InstanceID;
    gl_Position = u_projection * u_view * vec4(a_position, 1.0);
}
