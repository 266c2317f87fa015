// expect: accept
// warning: 6
// warning: 7
// `attribute` and `varying` still compile in 3.30 core, deprecated: Mesa takes them silently.
#version 330 core
attribute vec3 aPos;
varying vec3 vColor;
void main()
{
    vColor = aPos * 0.5 + 0.5;
    gl_Position = vec4(aPos, 1.0);
}
