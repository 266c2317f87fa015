// expect: reject 7
// A mat3 from a mat4 (the usual normal-matrix shortcut) needs GLSL 1.20's matrix constructors.
#version 110
varying vec3 normal;
void main()
{
    mat3 upperLeft = mat3(gl_ModelViewMatrix);
    normal = upperLeft * gl_Normal;
    gl_Position = ftransform();
}
