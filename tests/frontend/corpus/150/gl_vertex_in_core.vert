// expect: reject 6
// #version 150 without a profile is the core profile: gl_Vertex and the matrices are gone.
#version 150
void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
