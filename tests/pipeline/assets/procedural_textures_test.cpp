// The procedural checkerboard as piglit makes it: black tile at the bottom-left (t = 0).
#include <gtest/gtest.h>

#include "pipeline/assets/procedural_textures.hpp"

namespace pipette::pipeline {
namespace {

TEST(ProceduralTextures, CheckerboardStartsBlackAtTheBottomLeft) {
  TextureLevel board = makeCheckerboardImage(4, 4, 2, 2, {0, 0, 0, 1}, {1, 1, 1, 1});
  EXPECT_EQ(board.texel(0, 0, 0)[0], 0.0f);  // black bottom-left
  EXPECT_EQ(board.texel(2, 0, 0)[0], 1.0f);
  EXPECT_EQ(board.texel(2, 2, 0)[0], 0.0f);
}

}  // namespace
}  // namespace pipette::pipeline
