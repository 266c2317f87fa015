// expect: accept
// A toon shader from a GL 2.1 lab: thresholds on the diffuse term, a loop over fixed levels.
#version 110
uniform vec3 lightDir;
varying vec3 normal;
void main()
{
    float intensity = dot(normalize(lightDir), normalize(normal));
    vec4 color = vec4(0.2, 0.1, 0.1, 1.0);
    float levels[4];
    levels[0] = 0.95; levels[1] = 0.5; levels[2] = 0.25; levels[3] = 0.0;
    for (int i = 0; i < 4; i++)
    {
        if (intensity > levels[i])
        {
            color = vec4(1.0 - float(i) * 0.25, 0.5 - float(i) * 0.1, 0.5 - float(i) * 0.1, 1.0);
            break;
        }
    }
    gl_FragColor = color;
}
