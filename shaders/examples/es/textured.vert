// WebGL 1 style (GLSL ES 1.00): `attribute` in, `varying` out, no #version needed but allowed.
#version 100

attribute vec3 aPosition;
attribute vec2 aTexCoord;

uniform mat4 uModelViewProjection;

varying vec2 vTexCoord;

void main() {
  vTexCoord = aTexCoord;
  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
