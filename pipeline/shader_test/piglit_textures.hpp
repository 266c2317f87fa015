// The textures shader_runner's `texture` commands make (piglit-util-gl.c: rgbw quadrants,
// checkerboard, the r/g/b/w miptree, depth gradients for shadow samplers) bound to texture
// units, and `texparameter` on the active unit's texture.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "interpreter/image_interface.hpp"
#include "pipeline/shader_test/test_command.hpp"
#include "pipeline/texture.hpp"

namespace pipette::shader_test {

class PiglitTextures {
 public:
  // `texture ...`: error message when the command is malformed or names a kind Pipette lacks.
  std::optional<std::string> create(const TestCommand& command);
  // `texparameter TARGET PARAM VALUE`.
  std::optional<std::string> setParameter(const TestCommand& command);

  // The texture bound to `target` (dim + arrayed) on `unit`, or nullptr.
  const pipeline::Texture* find(int unit, interp::ImageDim dim, bool arrayed) const;

 private:
  struct Target {
    interp::ImageDim dim;
    bool arrayed;
    auto operator<=>(const Target&) const = default;
  };
  void bind(int unit, Target target, std::unique_ptr<pipeline::Texture> texture);

  std::map<std::pair<int, Target>, std::unique_ptr<pipeline::Texture>> bound_;
  int activeUnit_ = 0;  // glActiveTexture: the unit of the last `texture` command
};

}  // namespace pipette::shader_test
