// expect: accept
// Constructors do convert: vec4(1) and float(i) are fine in GLSL ES.
precision mediump float;
uniform int u_mode;
void main() {
    vec4 c = vec4(1);
    gl_FragColor = c * float(u_mode);
}
