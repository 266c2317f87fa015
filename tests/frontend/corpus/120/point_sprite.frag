// expect: accept
// gl_PointCoord is new in 1.20: a round point sprite.
#version 120
void main()
{
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25)
        discard;
    gl_FragColor = vec4(1.0, 0.8, 0.2, 1.0);
}
