// expect: reject 7
// A vec4 does not shrink to a vec3 by itself: write .rgb or .xyz.
#version 120
uniform sampler2D diffuseMap;
void main()
{
    vec3 albedo = texture2D(diffuseMap, gl_TexCoord[0].st);
    gl_FragColor = vec4(albedo, 1.0);
}
