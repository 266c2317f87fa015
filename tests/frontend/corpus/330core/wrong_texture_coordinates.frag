// expect: reject 9
// A cube map is looked up with a direction (vec3), not with uv.
#version 330 core
uniform samplerCube skybox;
in vec2 uv;
out vec4 FragColor;
void main()
{
    FragColor = texture(skybox, uv);
}
