// expect: reject 9
// texture2D() is removed from the core profile in GLSL 4.20: use texture().
#version 420 core
layout (binding = 0) uniform sampler2D albedo;
in vec2 uv;
out vec4 color;
void main()
{
    color = texture2D(albedo, uv);
}
