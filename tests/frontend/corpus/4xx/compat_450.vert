// expect: accept
// 4.50 compatibility keeps every legacy name.
#version 450 compatibility
void main()
{
    gl_FrontColor = gl_Color;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
