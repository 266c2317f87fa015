// expect: reject 7
// `%` is reserved in GLSL 1.10 (section 5.1); mod() is the 1.10 way.
#version 110
uniform int frame;
void main()
{
    int phase = frame % 2;
    gl_FragColor = vec4(float(phase));
}
