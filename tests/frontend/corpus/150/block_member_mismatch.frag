// expect: reject 5
// The same interface block with different members in the two stages is a link error.
#version 150
in Data {
    vec4 color;
} fsIn;
out vec4 fragColor;
void main()
{
    fragColor = fsIn.color;
}
