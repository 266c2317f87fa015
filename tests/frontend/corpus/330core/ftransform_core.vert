// expect: reject 7
// ftransform() does not exist in the core profile; compute projection * view * model * position.
#version 330 core
layout (location = 0) in vec3 aPos;
void main()
{
    gl_Position = ftransform();
}
