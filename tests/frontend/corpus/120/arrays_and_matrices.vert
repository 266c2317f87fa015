// expect: accept
// 1.20's additions: array constructors, .length(), non-square matrices, transpose, invariant.
#version 120
invariant gl_Position;
uniform mat3x2 warp;
void main()
{
    float weights[3] = float[3](0.25, 0.5, 0.25);
    float sum = 0.0;
    for (int i = 0; i < weights.length(); ++i)
        sum += weights[i];
    vec2 w = warp * gl_Vertex.xyz;
    mat2 t = transpose(mat2(w, w.yx));
    gl_FrontColor = vec4(t[0], sum, 1.0);
    gl_Position = ftransform();
}
