#version 300 es
// expect: reject 8
// An integer output must be flat in GLSL ES 3.00.
// mesa-differs: Mesa 22.3 applies the rule only to fragment inputs, as GLSL 1.50 moved it on
// the desktop; GLSL ES 3.00 section 4.3.6 makes it a vertex-output rule, and glslang and WebGL 2
// (ANGLE) refuse the shader. Pipette refuses it.
in vec4 a_position;
out int v_id;
void main() {
    v_id = gl_VertexID;
    gl_Position = a_position;
}
