// expect: reject 6
// gl_Vertex is a vertex attribute; the fragment shader has no such input.
#version 110
void main()
{
    gl_FragColor = gl_Vertex;
}
