// Legacy GLSL 1.20 fragment stage: gl_Color is the interpolated gl_FrontColor (gl_BackColor for
// back faces when two-sided lighting is on); the result goes to gl_FragColor.
#version 120

void main() {
  gl_FragColor = gl_Color;
}
