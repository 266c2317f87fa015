#version 330 core
layout (location = 0) in vec3 aPos;
uniform mat4 transform;
uniform vec3 tint;
out vec3 color;
void main()
{
    color = tint;
    gl_Position = transform * vec4(aPos, 1.0);
}
