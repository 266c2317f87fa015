// expect: reject 7
// texture() is GLSL ES 3.00 (WebGL 2); WebGL 1 has texture2D().
precision mediump float;
uniform sampler2D u_image;
varying vec2 v_texCoord;
void main() {
    gl_FragColor = texture(u_image, v_texCoord);
}
