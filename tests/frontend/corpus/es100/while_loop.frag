// expect: accept
// A while loop: GLSL ES 1.00 allows it, though WebGL 1 implementations may refuse it
// (Appendix A); Mesa and Pipette take it.
precision mediump float;
uniform float u_time;
void main() {
    float t = u_time;
    while (t > 1.0) t -= 1.0;
    gl_FragColor = vec4(t);
}
