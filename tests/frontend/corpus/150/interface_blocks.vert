// expect: accept
// GLSL 1.50 (core by default): interface blocks between the stages and a uniform block.
#version 150
in vec3 position;
in vec3 normal;
layout(std140) uniform Matrices {
    mat4 projection;
    mat4 view;
};
uniform mat4 model;
out VS_OUT {
    vec3 normal;
    vec3 worldPos;
} vs_out;
void main()
{
    vec4 world = model * vec4(position, 1.0);
    vs_out.worldPos = world.xyz;
    vs_out.normal = mat3(model) * normal;
    gl_Position = projection * view * world;
}
