// GLSL values printed as GLSL writes them, and as JSON: scalars of each kind, vectors,
// matrices by column, structs with member names, arrays, NaN and infinities.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "interpreter/debug/glsl_value.hpp"
#include "tests/interpreter/debug/debug_fixture.hpp"

namespace pipette::test {
namespace {

using interp::ScalarKind;
using interp::debug::formatScalar;
using interp::debug::formatValue;
using interp::debug::GlslType;
using interp::debug::toJson;

std::vector<uint32_t> floats(std::initializer_list<float> values) { return floatWords(values); }

TEST(GlslValue, ScalarsAsGlslWritesThem) {
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(0.5f)), "0.5");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(1.0f)), "1.0");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(0.1f)), "0.1");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(-0.0f)), "-0.0");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(1e30f)), "1e+30");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(NAN)), "nan");
  EXPECT_EQ(formatScalar(ScalarKind::Float, std::bit_cast<uint32_t>(-INFINITY)), "-inf");
  EXPECT_EQ(formatScalar(ScalarKind::Int, std::bit_cast<uint32_t>(-3)), "-3");
  EXPECT_EQ(formatScalar(ScalarKind::UInt, 3u), "3u");
  EXPECT_EQ(formatScalar(ScalarKind::Bool, 1u), "true");
  EXPECT_EQ(formatScalar(ScalarKind::Bool, 0u), "false");
}

TEST(GlslValue, CompositesAsGlslWritesThem) {
  EXPECT_EQ(formatValue(GlslType::vectorOf(ScalarKind::Float, 3), floats({0.5f, 0.25f, 1.0f})), "vec3(0.5, 0.25, 1.0)");
  EXPECT_EQ(formatValue(GlslType::vectorOf(ScalarKind::UInt, 2), std::vector<uint32_t>{1, 2}), "uvec2(1u, 2u)");
  EXPECT_EQ(formatValue(GlslType::vectorOf(ScalarKind::Bool, 2), std::vector<uint32_t>{1, 0}), "bvec2(true, false)");
  // Matrices by column: mat2x3 has two columns of three.
  EXPECT_EQ(formatValue(GlslType::matrixOf(2, 2), floats({1, 0, 0, 1})), "mat2(vec2(1.0, 0.0), vec2(0.0, 1.0))");
  EXPECT_EQ(GlslType::matrixOf(2, 3).name, "mat2x3");
  EXPECT_EQ(formatValue(GlslType::matrixOf(2, 3), floats({1, 2, 3, 4, 5, 6})),
            "mat2x3(vec3(1.0, 2.0, 3.0), vec3(4.0, 5.0, 6.0))");
  EXPECT_EQ(formatValue(lightStructType(), floats({1, 2, 3, 7})), "Light(position: vec3(1.0, 2.0, 3.0), power: 7.0)");
  const GlslType array = GlslType::arrayOf(GlslType::scalarOf(ScalarKind::Float), 3);
  EXPECT_EQ(array.name, "float[3]");
  EXPECT_EQ(formatValue(array, floats({1, 2, 3})), "float[3](1.0, 2.0, 3.0)");
  EXPECT_EQ(formatValue(array, floats({1, 2, 3}), 2), "float[3](1.0, 2.0, ...)");
  EXPECT_EQ(GlslType::arrayOf(array, 2).name, "float[2][3]");
}

TEST(GlslValue, JsonNumbersArraysAndObjects) {
  EXPECT_EQ(toJson(GlslType::vectorOf(ScalarKind::Float, 3), floats({0.1f, 0.25f, 1.0f})).dump(), "[0.1,0.25,1.0]");
  EXPECT_EQ(toJson(GlslType::matrixOf(2, 2), floats({1, 0, 0, 1})).dump(), "[[1.0,0.0],[0.0,1.0]]");
  EXPECT_EQ(toJson(lightStructType(), floats({1, 2, 3, -7})).dump(), R"({"position":[1.0,2.0,3.0],"power":-7.0})");
  EXPECT_EQ(toJson(GlslType::vectorOf(ScalarKind::Int, 2), std::vector<uint32_t>{std::bit_cast<uint32_t>(-7), 3}).dump(),
            "[-7,3]");
  EXPECT_EQ(toJson(GlslType::vectorOf(ScalarKind::Float, 2), floats({NAN, INFINITY})).dump(), R"(["NaN","Infinity"])");
  EXPECT_EQ(toJson(GlslType::scalarOf(ScalarKind::Bool), std::vector<uint32_t>{1}).dump(), "true");
  EXPECT_EQ(toJson(GlslType::scalarOf(ScalarKind::UInt), std::vector<uint32_t>{4000000000u}).dump(), "4000000000");
  // A float goes through JSON and back unchanged.
  const float f = 0.3f;
  EXPECT_EQ(float(toJson(GlslType::scalarOf(ScalarKind::Float), floats({f})).get<double>()), f);
}

TEST(GlslValue, PartsForAVariablesView) {
  auto parts = interp::debug::partsOf(lightStructType());
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].name, "power");
  EXPECT_EQ(parts[1].offset, 3u);
  auto components = interp::debug::partsOf(GlslType::vectorOf(ScalarKind::Float, 4));
  ASSERT_EQ(components.size(), 4u);
  EXPECT_EQ(components[3].name, "w");
  auto columns = interp::debug::partsOf(GlslType::matrixOf(3, 2));
  ASSERT_EQ(columns.size(), 3u);
  EXPECT_EQ(columns[2].name, "[2]");
  EXPECT_EQ(columns[2].offset, 4u);
  EXPECT_EQ(columns[2].type->name, "vec2");
  EXPECT_TRUE(interp::debug::hasNanOrInf(lightStructType(), floats({1, INFINITY, 0, 0})));
  EXPECT_FALSE(interp::debug::hasNanOrInf(lightStructType(), floats({1, 2, 0, 0})));
  EXPECT_FALSE(interp::debug::hasNanOrInf(GlslType::vectorOf(ScalarKind::Int, 2), floats({NAN, 1})));  // NaN bits in an int
}

TEST(GlslValue, AccessPathsIntoTypes) {
  const GlslType lights = GlslType::arrayOf(lightStructType(), 2);
  auto p = interp::debug::pathOf(lights, 5, 1);
  EXPECT_EQ(p.path, "[1].position.y");
  EXPECT_EQ(p.type->name, "float");
  p = interp::debug::pathOf(lights, 4, 3);
  EXPECT_EQ(p.path, "[1].position");
  p = interp::debug::pathOf(lights, 2, 4);  // spans two elements: the whole array
  EXPECT_EQ(p.path, "");
  EXPECT_EQ(p.words, 8u);
  p = interp::debug::pathOf(GlslType::matrixOf(3, 3), 4, 1);
  EXPECT_EQ(p.path, "[1].y");
}

}  // namespace
}  // namespace pipette::test
