// expect: reject 6
// gl_FragColor is gone from the 4.20 core profile: declare `out vec4 color;`.
#version 420 core
void main()
{
    gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);
}
