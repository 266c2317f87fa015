// The circles are centred on the tiles' corners.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;

void main() {
  vec2 st = gl_FragCoord.xy / u_resolution;  // 0..1 across the canvas
  vec2 tile = fract(st * 5.0);               // 0..1 inside each of the 5 x 5 tiles
  float d = distance(tile, vec2(0.0));
  float circle = 1.0 - smoothstep(0.3, 0.32, d);
  vec3 color = mix(vec3(0.1, 0.15, 0.3), vec3(0.95, 0.75, 0.3), circle);
  gl_FragColor = vec4(color, 1.0);
}
