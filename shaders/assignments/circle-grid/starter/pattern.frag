// Circle grid: tile the canvas 5 x 5 and draw a golden circle of radius 0.3 (in tile units)
// at the centre of every tile, on a dark blue background (see the picture on the course page).
// Hints: fract() repeats a coordinate; distance() and smoothstep() make a soft-edged disc.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
  vec2 st = gl_FragCoord.xy / u_resolution;
  // TODO: tile st, measure the distance to the tile's centre, mix the two colours.
  gl_FragColor = vec4(st, 0.0, 1.0);
}
