// expect: reject 7
// texture2DLod in a WebGL 1 fragment shader needs the EXT_shader_texture_lod extension.
precision mediump float;
uniform sampler2D u_image;
varying vec2 v_uv;
void main() {
    gl_FragColor = texture2DLod(u_image, v_uv, 2.0);
}
