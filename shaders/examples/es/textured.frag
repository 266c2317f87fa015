// GLSL ES 1.00 fragment stage: a default float precision is required; texture2D samples the
// texture at the interpolated coordinate and gl_FragColor is the output.
#version 100
precision mediump float;

uniform sampler2D uTexture;

varying vec2 vTexCoord;

void main() {
  gl_FragColor = texture2D(uTexture, vTexCoord);
}
