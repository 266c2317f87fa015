#version 150
in vec3 position;
out Data {
    vec3 color;
} vsOut;
void main()
{
    vsOut.color = position;
    gl_Position = vec4(position, 1.0);
}
