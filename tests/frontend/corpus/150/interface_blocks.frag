#version 150
in VS_OUT {
    vec3 normal;
    vec3 worldPos;
} fs_in;
uniform vec3 lightPos;
out vec4 fragColor;
void main()
{
    vec3 l = normalize(lightPos - fs_in.worldPos);
    fragColor = vec4(vec3(max(dot(normalize(fs_in.normal), l), 0.0)), 1.0);
}
