// expect: accept
// GLSL 4.20: sampler and block bindings in the shader, and const arrays sized by their initializer.
#version 420 core
layout (binding = 0) uniform sampler2D albedo;
layout (std140, binding = 1) uniform Frame {
    vec4 tint;
};
in vec2 uv;
out vec4 color;
const float kernel[] = float[](0.25, 0.5, 0.25);
void main()
{
    color = texture(albedo, uv) * tint * kernel[1];
}
