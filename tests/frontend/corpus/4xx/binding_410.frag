// expect: reject 4
// layout(binding) needs GLSL 4.20; in 4.10 it is not a layout qualifier yet.
#version 410 core
layout (binding = 0) uniform sampler2D albedo;
in vec2 uv;
out vec4 color;
void main()
{
    color = texture(albedo, uv);
}
