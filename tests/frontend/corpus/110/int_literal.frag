// expect: reject 6
// A student used to C writes 1 for 1.0; in GLSL 1.10 that is an int and is not converted.
#version 110
void main()
{
    float alpha = 1;
    gl_FragColor = vec4(0.2, 0.4, 0.8, alpha);
}
