// expect: reject 4
// layout(binding = N) on a sampler is GLSL 4.20; in 3.30 set it with glUniform1i.
#version 330 core
layout (binding = 0) uniform sampler2D tex;
in vec2 uv;
out vec4 color;
void main()
{
    color = texture(tex, uv);
}
