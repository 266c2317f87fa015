// expect: reject 7
// Implicit conversions go int -> float only; a float never becomes an int.
#version 120
uniform float level;
void main()
{
    int steps = level * 4.0;
    gl_FragColor = vec4(float(steps) / 4.0);
}
