// expect: accept
// warning: 7
// Compiles, but gl_Position is never written: nothing will be drawn where the student expects.
#version 330 core
layout (location = 0) in vec3 aPos;
out vec3 vPos;
void main()
{
    vPos = aPos;
}
