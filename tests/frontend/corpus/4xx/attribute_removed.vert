// expect: reject 4
// `attribute` is removed from the 4.20 core profile.
#version 420 core
attribute vec3 aPos;
void main()
{
    gl_Position = vec4(aPos, 1.0);
}
