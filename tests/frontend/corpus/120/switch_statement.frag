// expect: reject 7
// switch came with GLSL 1.30.
#version 120
uniform int mode;
void main()
{
    switch (mode) {
    case 0: gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); break;
    default: gl_FragColor = vec4(1.0);
    }
}
