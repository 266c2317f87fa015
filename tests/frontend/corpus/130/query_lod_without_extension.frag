// expect: reject 6
// textureQueryLOD is GL_ARB_texture_query_lod's (core 4.00 as textureQueryLod).
#version 130
uniform sampler2D t;
out vec4 c;
void main() { c = vec4(textureQueryLOD(t, gl_FragCoord.xy), 0, 1); }
