// expect: reject 7
// texture() is GLSL 1.30; 1.10 has texture2D().
#version 110
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture(tex, gl_TexCoord[0].xy);
}
