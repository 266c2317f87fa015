// expect: reject 9
// A misspelt varying: the vertex shader's is `normal`.
#version 120
varying vec3 normal;
uniform vec3 lightDir;
void main()
{
    vec3 n = normalize(normal);
    float d = max(dot(n, normalize(lightDir)), 0.0) * dot(normall, n);
    gl_FragColor = vec4(vec3(d), 1.0);
}
