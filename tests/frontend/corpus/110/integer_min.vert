// expect: accept
// min() of two ints: GLSL 1.10 declares min for floats only, but Mesa (and piglit's
// vs-loop-variable-iteration-limit-unroll) take integer min, max, clamp, abs and sign.
#version 110
uniform int loop_count;
void main()
{
    vec4 colour = vec4(1.0);
    for (int i = 0; i < min(loop_count, 4); i++)
        colour.g -= 0.25;
    gl_FrontColor = colour * float(abs(-1) * clamp(loop_count, 0, 1));
    gl_Position = gl_Vertex;
}
