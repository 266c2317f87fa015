// expect: reject 4
// layout(location) on vertex inputs is GLSL 3.30 (or an extension) — not 1.50.
#version 150
layout(location = 0) in vec3 aPos;
void main()
{
    gl_Position = vec4(aPos, 1.0);
}
