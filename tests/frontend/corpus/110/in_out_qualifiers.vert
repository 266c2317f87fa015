// expect: reject 4
// `in` and `out` at global scope arrived in GLSL 1.30; 1.10 has attribute and varying.
#version 110
in vec3 aPosition;
void main()
{
    gl_Position = vec4(aPosition, 1.0);
}
