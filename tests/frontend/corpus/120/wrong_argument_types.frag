// expect: reject 7
// The function exists, but not for these arguments (dot of a vec3 and a vec4).
#version 120
varying vec3 normal;
void main()
{
    float d = dot(normal, vec4(1.0));
    gl_FragColor = vec4(d);
}
