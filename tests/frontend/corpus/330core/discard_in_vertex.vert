// expect: reject 7
// discard is a fragment shader statement.
#version 330 core
layout (location = 0) in vec3 aPos;
void main()
{
    if (aPos.z < 0.0) discard;
    gl_Position = vec4(aPos, 1.0);
}
