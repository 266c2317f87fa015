// expect: reject 6
// The fixed-function attributes exist only in the compatibility profile.
#version 450
void main()
{
    gl_Position = gl_Vertex;
}
