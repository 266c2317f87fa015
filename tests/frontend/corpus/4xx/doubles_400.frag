// expect: accept
// GLSL 4.00: doubles and their vectors.
#version 400
uniform dvec3 origin;
out vec4 color;
void main()
{
    dvec3 p = origin * 2.0lf;
    double d = length(p);
    color = vec4(float(d), 0.0, 0.0, 1.0);
}
