// expect: reject 7
// float * int: fine on desktop GLSL 1.20+, an error in WebGL.
precision mediump float;
uniform float u_time;
void main() {
    int steps = 4;
    float t = u_time * steps;
    gl_FragColor = vec4(fract(t));
}
