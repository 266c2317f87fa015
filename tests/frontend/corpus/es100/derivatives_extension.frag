// expect: accept
// Derivatives in WebGL 1 need the OES_standard_derivatives extension.
#extension GL_OES_standard_derivatives : enable
precision mediump float;
varying vec2 v_uv;
void main() {
    vec2 grid = abs(fract(v_uv * 10.0 - 0.5) - 0.5) / fwidth(v_uv * 10.0);
    float line = min(grid.x, grid.y);
    gl_FragColor = vec4(vec3(1.0 - min(line, 1.0)), 1.0);
}
