// expect: reject 8
// A fragment shader may write gl_FragColor or its own outputs, not both (GLSL 1.30 7.2).
#version 130
out vec4 color;
void main()
{
    color = vec4(1.0);
    gl_FragColor = vec4(0.5);
}
