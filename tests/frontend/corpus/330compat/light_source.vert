// expect: accept
// Per-vertex lighting from the fixed-function light state, as GL 2.x course notes teach it.
#version 330 compatibility
out vec4 lit;
void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    float d = max(dot(n, l), 0.0);
    lit = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * d + gl_FrontMaterial.ambient;
    gl_Position = ftransform();
}
