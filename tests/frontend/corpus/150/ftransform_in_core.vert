// expect: reject 7
// ftransform() is compatibility-profile only.
#version 150
in vec4 position;
void main()
{
    gl_Position = ftransform();
}
