// expect: accept
// GLSL 4.10: layout(location) on the varyings themselves, matched by location, not name.
#version 410 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 0) out vec3 vNormal;
uniform mat4 mvp;
void main()
{
    vNormal = aNormal;
    gl_Position = mvp * vec4(aPos, 1.0);
}
