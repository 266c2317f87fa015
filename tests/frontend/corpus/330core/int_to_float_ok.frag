// expect: accept
// 3.30 converts int to float where a float is needed.
#version 330 core
out vec4 FragColor;
uniform int steps;
void main()
{
    float level = steps;
    float spec = pow(level, 2);
    FragColor = vec4(spec / 10, 0.5, 1, 1);
}
