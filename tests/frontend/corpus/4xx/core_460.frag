// expect: accept
// 4.60 core: a toon shader.
// mesa-differs: llvmpipe in Mesa 22.3 stops at GLSL 4.50. 4.60 is a GLSL version that current
// desktop drivers (Mesa's hardware drivers among them) take, so Pipette takes it.
#version 460 core
layout (location = 0) in vec3 normal;
layout (location = 0) out vec4 color;
uniform vec3 lightDir;
void main()
{
    float d = max(dot(normalize(normal), normalize(lightDir)), 0.0);
    float level = d > 0.95 ? 1.0 : d > 0.5 ? 0.6 : d > 0.25 ? 0.4 : 0.2;
    color = vec4(vec3(level), 1.0);
}
