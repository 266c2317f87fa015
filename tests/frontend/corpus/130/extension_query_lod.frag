// expect: accept
// GL_ARB_texture_query_lod under 1.30, on a shadow and an integer sampler.
#version 130
#extension GL_ARB_texture_query_lod : require
uniform sampler2DShadow t;
uniform isampler3D u;
out vec4 c;
void main() { c = vec4(textureQueryLOD(t, gl_FragCoord.xy), textureQueryLOD(u, gl_FragCoord.xyz)); }
