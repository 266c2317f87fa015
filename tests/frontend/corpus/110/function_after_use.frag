// expect: reject 6
// C habit: calling a function defined further down. GLSL needs it declared before the call.
#version 110
void main()
{
    gl_FragColor = vec4(shade(0.5));
}
float shade(float x)
{
    return x * x;
}
