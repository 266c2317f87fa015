// expect: accept
// Desktop GLSL 1.30 accepts precision qualifiers (they do nothing), so ES-style code compiles.
#version 130
precision mediump float;
in vec2 uv;
out vec4 color;
void main()
{
    color = vec4(uv, 0.0, 1.0);
}
