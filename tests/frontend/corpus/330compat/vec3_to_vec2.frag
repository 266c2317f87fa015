// expect: reject 6
// No implicit conversion shortens a vector.
#version 330 compatibility
void main()
{
    vec2 uv = gl_TexCoord[0].xyz;
    gl_FragColor = vec4(uv, 0.0, 1.0);
}
