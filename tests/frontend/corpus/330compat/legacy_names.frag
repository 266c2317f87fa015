#version 330 compatibility
in vec3 eyePos;
uniform sampler2D tex;
void main()
{
    gl_FragColor = texture2D(tex, gl_TexCoord[0].st) * gl_Color * (1.0 / length(eyePos));
}
