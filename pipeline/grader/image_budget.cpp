// The image allowance.
#include "pipeline/grader/image_budget.hpp"

#include "pipeline/grader/data_url.hpp"

namespace pipette::grader {

std::optional<std::string> ImageBudget::take(const LabeledImage& image) {
  std::string url = pngDataUrl(image.image);
  if (url.size() > left_) {
    ++leftOut_;
    return std::nullopt;
  }
  left_ -= url.size();
  return url;
}

}  // namespace pipette::grader
