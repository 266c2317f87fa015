// expect: accept
// GLSL 1.20 converts int to float implicitly (section 4.1.10): pow(x, 32) and `float a = 1;`.
#version 120
varying vec3 normal;
uniform vec3 halfVector;
uniform int shininess;
void main()
{
    float alpha = 1;
    float spec = pow(max(dot(normalize(normal), halfVector), 0.0), 32);
    float other = pow(spec, shininess);
    gl_FragColor = vec4(vec3(spec + other), alpha);
}
