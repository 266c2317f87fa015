// expect: reject 9
// pow(x, 32) compiles in 1.20 and later; in 1.10 there is no pow(float, int).
#version 110
varying vec3 normal;
uniform vec3 halfVector;
void main()
{
    vec3 n = normalize(normal);
    float spec = pow(max(dot(n, halfVector), 0.0), 32);
    gl_FragColor = vec4(vec3(spec), 1.0);
}
