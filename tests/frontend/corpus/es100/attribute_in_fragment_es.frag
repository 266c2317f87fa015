// expect: reject 4
// attribute in a fragment shader.
precision mediump float;
attribute vec4 a_color;
void main() {
    gl_FragColor = a_color;
}
