// expect: reject 6
// Array constructors came with GLSL 1.20.
#version 110
void main()
{
    float weights[3] = float[3](0.25, 0.5, 0.25);
    gl_FragColor = vec4(weights[1]);
}
