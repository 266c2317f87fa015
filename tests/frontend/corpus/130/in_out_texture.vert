// expect: accept
// GLSL 1.30: in/out, texture(), unsigned and bit operations, flat; the fixed-function matrices
// are still there (deprecated).
#version 130
in vec3 position;
in vec2 uv;
out vec2 vUv;
flat out uint vId;
void main()
{
    vUv = uv;
    vId = uint(gl_VertexID) & 3u;
    gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0);
}
