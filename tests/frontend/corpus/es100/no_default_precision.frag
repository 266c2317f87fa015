// expect: reject 4
// A WebGL 1 fragment shader has no default precision for float: declare one.
#version 100
uniform vec4 u_color;
void main() {
    gl_FragColor = u_color;
}
