// expect: reject 7
// Even with compatibility, a vertex shader has no gl_FragColor.
#version 330 compatibility
void main()
{
    gl_Position = ftransform();
    gl_FragColor = vec4(1.0);
}
