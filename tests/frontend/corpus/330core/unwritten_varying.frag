// expect: reject 9
// The fragment shader reads texCoord; the vertex shader writes TexCoord.
// mesa-differs: Mesa links this below GLSL 4.20 with a warning and an undefined texCoord. GLSL
// 4.20 on, every GLSL ES and Apple's OpenGL refuse it; Pipette refuses it at every version, so
// that it never passes here and fails on a lab machine.
#version 330 core
out vec4 FragColor;
uniform sampler2D ourTexture;
in vec2 texCoord;
void main()
{
    FragColor = texture(ourTexture, texCoord);
}
