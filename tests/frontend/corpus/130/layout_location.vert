// expect: reject 5
// layout(location = N) on vertex inputs needs GLSL 1.50 with GL_ARB_explicit_attrib_location,
// or 3.30 (a LearnOpenGL shader pasted into a 1.30 course file).
#version 130
layout(location = 0) in vec3 aPos;
void main()
{
    gl_Position = vec4(aPos, 1.0);
}
