// expect: accept
// gl_FragColor and texture2D are deprecated but still in 3.30 core (both go in 4.20).
#version 330 core
uniform sampler2D tex;
in vec2 uv;
void main()
{
    gl_FragColor = texture2D(tex, uv);
}
