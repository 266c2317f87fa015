// Background for still_life.toml, Book-of-Shaders style: drawn on a full-screen quad
// (mesh = "fullscreen"), coloured by how far up the screen the pixel is.
#version 330 core

uniform vec2 u_resolution;  // the image size in pixels, fed by pipette render

out vec4 fragColor;

void main() {
  float height = gl_FragCoord.y / u_resolution.y;  // 0 at the bottom row, 1 at the top
  vec3 horizon = vec3(0.55, 0.50, 0.48);
  vec3 zenith = vec3(0.16, 0.22, 0.36);
  fragColor = vec4(mix(horizon, zenith, sqrt(height)), 1.0);
}
