// expect: accept
// Desktop GLSL converts ivec3 to vec3 too (an implicit conversion per component).
#version 330 compatibility
uniform ivec3 cell;
void main()
{
    vec3 c = cell;
    gl_FragColor = vec4(c / 8.0, 1.0);
}
