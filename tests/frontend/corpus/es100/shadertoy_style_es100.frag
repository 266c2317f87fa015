// expect: reject 6
// A misplaced ternary type: in GLSL ES both branches must have the same type (no int -> float).
precision mediump float;
uniform float u_time;
void main() {
    float v = u_time > 1.0 ? 1 : 0.5;
    gl_FragColor = vec4(v);
}
