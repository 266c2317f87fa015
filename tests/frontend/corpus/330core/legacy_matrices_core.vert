// expect: reject 7
// The fixed-function matrices are compatibility-profile names; declare uniforms of your own.
#version 330 core
layout (location = 0) in vec3 aPos;
void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * vec4(aPos, 1.0);
}
