// expect: reject 5
// layout(location) on a vertex shader *output* needs GLSL 4.10 (or separate shader objects).
#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 0) out vec3 vColor;
void main()
{
    vColor = aPos;
    gl_Position = vec4(aPos, 1.0);
}
