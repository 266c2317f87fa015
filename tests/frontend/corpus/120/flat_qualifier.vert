// expect: reject 4
// Interpolation qualifiers (flat, smooth, noperspective) are GLSL 1.30.
#version 120
flat varying vec4 faceColor;
void main()
{
    faceColor = gl_Color;
    gl_Position = ftransform();
}
