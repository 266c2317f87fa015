// expect: reject 10
// `FragPos` misspelt as `fragPos` (GLSL names are case-sensitive).
#version 330 core
out vec4 FragColor;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 lightColor;
void main()
{
    vec3 lightDir = normalize(lightPos - fragPos);
    FragColor = vec4(lightColor * max(lightDir.y, 0.0), 1.0);
}
