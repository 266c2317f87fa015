// expect: reject 6
// fwidth() without `#extension GL_OES_standard_derivatives : enable` in WebGL 1.
precision mediump float;
varying vec2 v_uv;
void main() {
    float w = fwidth(v_uv.x);
    gl_FragColor = vec4(w);
}
