// expect: accept
// gl_FragData[0] is the other way to write the colour in GLSL ES 1.00.
#version 100
precision highp float;
void main() {
    gl_FragData[0] = vec4(0.0, 1.0, 0.0, 1.0);
}
