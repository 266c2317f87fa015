// expect: accept
// gl_FragColor is deprecated, but core profiles keep it until GLSL 4.20.
#version 150
uniform vec4 tint;
void main()
{
    gl_FragColor = tint;
}
