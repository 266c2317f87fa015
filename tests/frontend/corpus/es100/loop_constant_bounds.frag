// expect: accept
// A blur with a constant loop: what GLSL ES 1.00's Appendix A allows everywhere.
precision mediump float;
uniform sampler2D u_image;
uniform vec2 u_texel;
varying vec2 v_uv;
void main() {
    vec4 sum = vec4(0.0);
    for (int i = -2; i <= 2; i++) {
        sum += texture2D(u_image, v_uv + float(i) * u_texel);
    }
    gl_FragColor = sum / 5.0;
}
