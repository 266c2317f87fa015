// expect: reject 6
// A missing `;`: the error belongs at the end of line 6, not on line 7.
#version 110
void main()
{
    vec4 color = vec4(1.0, 0.5, 0.0, 1.0)
    gl_FragColor = color;
}
