// expect: reject 8
// min() of two ints in WebGL 1: GLSL ES 1.00 has min for floats only.
// mesa-differs: Mesa 22.3 takes integer min, max, clamp, abs and sign in GLSL ES 1.00; the
// GLSL ES 1.00 specification does not have them, and glslang and WebGL 1 (ANGLE) refuse them.
precision mediump float;
uniform int u_count;
void main() {
    int n = min(u_count, 4);
    gl_FragColor = vec4(float(n) / 4.0);
}
