// expect: accept
// A const initialized by a built-in of constants is a constant expression in GLSL 1.20 (4.3.3);
// glslang 12 does not fold transpose() or matrixCompMult() and would refuse it; Mesa folds it.
#version 120
void main()
{
    const mat2 m = transpose(mat2(1.0, 2.0, 3.0, 4.0));
    const mat2 p = matrixCompMult(m, m);
    gl_FragColor = vec4(m[0], m[1].x, p[1].y);
}
