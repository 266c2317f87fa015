// expect: reject 5
// GLSL ES has no implicit conversions at all: 1 is an int, the variable a float.
precision mediump float;
void main() {
    float brightness = 1;
    gl_FragColor = vec4(vec3(brightness), 1.0);
}
