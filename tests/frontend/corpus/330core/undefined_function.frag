// expect: reject 9
// calcLighting is called but never written (the student meant their calcLight).
#version 330 core
out vec4 FragColor;
in vec3 Normal;
vec3 calcLight(vec3 n) { return max(n, vec3(0.0)); }
void main()
{
    vec3 c = calcLighting(normalize(Normal));
    FragColor = vec4(c, 1.0);
}
