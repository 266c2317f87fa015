// expect: reject 5
// The vertex shader's vertexColor is a vec3; the fragment shader must declare the same type.
#version 330 core
out vec4 FragColor;
in vec4 vertexColor;
void main()
{
    FragColor = vertexColor;
}
