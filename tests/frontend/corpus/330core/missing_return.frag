// expect: accept
// A non-void function that can end without `return`: undefined, but no driver refuses it.
#version 330 core
out vec4 FragColor;
in float d;
float falloff(float x)
{
    if (x > 0.0)
        return 1.0 / (x * x);
}
void main()
{
    FragColor = vec4(vec3(falloff(d)), 1.0);
}
