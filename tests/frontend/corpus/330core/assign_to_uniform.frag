// expect: reject 8
// A uniform is set by the application, not by the shader.
#version 330 core
uniform vec3 lightColor;
out vec4 FragColor;
void main()
{
    lightColor = vec3(1.0, 0.9, 0.8);
    FragColor = vec4(lightColor, 1.0);
}
