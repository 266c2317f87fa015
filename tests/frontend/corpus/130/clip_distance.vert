// expect: accept
// gl_ClipDistance replaces gl_ClipVertex in 1.30.
#version 130
uniform vec4 clipPlane;
in vec4 position;
void main()
{
    gl_ClipDistance[0] = dot(position, clipPlane);
    gl_Position = position;
}
