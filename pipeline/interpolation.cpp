// Plane evaluation at pixel centres. Perspective correction: an attribute a is affine in clip
// space, so after the divide a/w and 1/w (not a) are affine in window space. With screen-linear
// barycentrics l_i, the perspective-correct ones are p_i = (l_i / w_i) / sum_j (l_j / w_j),
// and a = sum p_i a_i. `noperspective` uses l_i directly; `flat` takes the provoking vertex.
#include "pipeline/interpolation.hpp"

namespace pipette::pipeline {
std::array<float, 2> pointCoord(const SetupTriangle& t, float fragX, float fragY) {
  // s = 1/2 + (x_f - x_w) / size, t = 1/2 - (y_f - y_w) / size (window y runs up, t down).
  return {0.5f + (fragX - t.pointX) / t.pointSize, 0.5f - (fragY - t.pointY) / t.pointSize};
}

}  // namespace pipette::pipeline
