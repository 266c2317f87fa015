// expect: accept
// With `compatibility` the fixed-function names are back.
#version 150 compatibility
out vec3 eyeNormal;
void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
