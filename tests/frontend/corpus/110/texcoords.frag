#version 110
uniform sampler2D texture;  // `texture` is an ordinary name before GLSL 1.30
void main()
{
    gl_FragColor = texture2D(texture, gl_TexCoord[0].st) * gl_Color;
}
