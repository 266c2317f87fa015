// expect: reject 5
// Uniform blocks are GLSL 1.40.
#version 130
out vec4 color;
uniform Material {
    vec4 diffuse;
};
void main()
{
    color = diffuse;
}
