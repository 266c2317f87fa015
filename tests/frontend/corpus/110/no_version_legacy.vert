// expect: accept
// No #version at all: GLSL 1.10.
attribute vec3 position;
varying vec3 color;
void main()
{
    color = position * 0.5 + 0.5;
    gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0);
}
