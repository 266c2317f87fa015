// expect: accept
// ftransform() is deprecated in 1.30 but still there (removed in core profiles only).
#version 130
void main()
{
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
