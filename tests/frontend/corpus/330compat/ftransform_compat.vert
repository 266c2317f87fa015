// expect: accept
// ftransform() is there in the compatibility profile.
#version 330 compatibility
void main()
{
    gl_Position = ftransform();
}
