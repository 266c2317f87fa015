// expect: reject 8
// British spelling: GLSL's function is normalize().
#version 120
varying vec3 normal;
void main()
{
    vec3 n = normalize(normal);
    vec3 l = normalise(vec3(1.0, 1.0, 0.0));
    gl_FragColor = vec4(vec3(max(dot(n, l), 0.0)), 1.0);
}
