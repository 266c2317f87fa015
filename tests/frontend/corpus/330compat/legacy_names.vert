// expect: accept
// 3.30 with the compatibility profile: explicit locations next to the fixed-function state.
#version 330 compatibility
layout (location = 0) in vec3 aPos;
out vec3 eyePos;
void main()
{
    vec4 eye = gl_ModelViewMatrix * vec4(aPos, 1.0);
    eyePos = eye.xyz;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_FrontColor = gl_Color;
    gl_Position = gl_ProjectionMatrix * eye;
}
