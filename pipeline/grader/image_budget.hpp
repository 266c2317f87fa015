// A running allowance of bytes for embedded images, so that a platform result with pictures
// stays inside the platform's size limit: each image is encoded once, taken while it fits,
// and left out (and counted) when it does not.
#pragma once
#include <optional>
#include <string>

#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

class ImageBudget {
 public:
  explicit ImageBudget(size_t bytes) : left_(bytes) {}
  // The image's data URL, or nullopt when it would not fit in what is left.
  std::optional<std::string> take(const LabeledImage& image);
  size_t leftOut() const { return leftOut_; }

 private:
  size_t left_;
  size_t leftOut_ = 0;
};

}  // namespace pipette::grader
