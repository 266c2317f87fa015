// The expression evaluator: GLSL expressions over given values, with GLSL's types and rules,
// computed by the engine; its results equal, bit for bit, what a shader computed from the
// same values; and its errors say what is wrong, with a did-you-mean.
#include <gtest/gtest.h>

#include <bit>
#include <map>

#include "frontend/closest_name.hpp"
#include "frontend/uniform_data.hpp"
#include "interpreter/debug/expression.hpp"
#include "tests/interpreter/debug/debug_fixture.hpp"

namespace pipette::test {
namespace {

using interp::ScalarKind;
using interp::debug::GlslType;
using interp::debug::Value;

class MapScope : public interp::debug::NameScope {
 public:
  MapScope() {
    values_["zero"] = {GlslType::vectorOf(ScalarKind::Float, 3), floatWords({0, 0, 0})};
    values_["normal"] = {GlslType::vectorOf(ScalarKind::Float, 3), floatWords({0.3f, 0.4f, 0.5f})};
    values_["m"] = {GlslType::matrixOf(2, 2), floatWords({1, 2, 3, 4})};  // columns (1,2) and (3,4)
    values_["i"] = {GlslType::scalarOf(ScalarKind::Int), {2}};
    values_["u"] = {GlslType::scalarOf(ScalarKind::UInt), {7}};
    values_["x"] = {GlslType::scalarOf(ScalarKind::Float), floatWords({1.5f})};
    values_["flag"] = {GlslType::scalarOf(ScalarKind::Bool), {1}};
    values_["weights"] = {GlslType::arrayOf(GlslType::scalarOf(ScalarKind::Float), 3), floatWords({0.25f, 0.5f, 0.75f})};
    std::vector<uint32_t> light = floatWords({1, 2, 3, 4});
    values_["light"] = {lightStructType(), light};
    GlslType sampler;
    sampler.kind = GlslType::Kind::Opaque;
    sampler.name = "sampler2D";
    sampler.words = 1;
    values_["tex"] = {sampler, {0}};
  }
  std::optional<Value> valueOf(std::string_view name) const override {
    auto it = values_.find(std::string(name));
    return it == values_.end() ? std::nullopt : std::optional<Value>(it->second);
  }
  std::vector<std::string> names() const override {
    std::vector<std::string> out;
    for (const auto& [name, v] : values_) out.push_back(name);
    return out;
  }
  const GlslType* structType(std::string_view name) const override {
    static const GlslType light = lightStructType();
    return name == "Light" ? &light : nullptr;
  }

 private:
  std::map<std::string, Value> values_;
};

std::string eval(const std::string& text) {
  MapScope scope;
  auto r = interp::debug::evaluateExpression(text, scope, frontend::closestName);
  return r.ok ? interp::debug::formatValue(r.value) : "error: " + r.error;
}

// Each expression with the value (or "error: ...") it must give.
void expectAll(std::initializer_list<std::pair<const char*, const char*>> cases) {
  for (const auto& [expression, expected] : cases) EXPECT_EQ(eval(expression), expected) << expression;
}

TEST(Expression, NamesMembersSwizzlesAndIndices) {
  expectAll({
      {"normal", "vec3(0.3, 0.4, 0.5)"},
      {"normal.zyx", "vec3(0.5, 0.4, 0.3)"},
      {"normal.b", "0.5"},
      {"light.position.y", "2.0"},
      {"light", "Light(position: vec3(1.0, 2.0, 3.0), power: 4.0)"},
      {"weights[1]", "0.5"},
      {"weights[i]", "0.75"},  // a computed index
      {"weights[i - 2]", "0.25"},
      {"m[1]", "vec2(3.0, 4.0)"},
      {"m[1][0]", "3.0"},
      {"normal[i]", "0.5"},
      {"weights.length()", "3"},
      {"x.xx", "vec2(1.5, 1.5)"},
      {"tex", "sampler2D(slot 0)"},
  });
}

TEST(Expression, ArithmeticWithGlslsTypeRules) {
  expectAll({
      {"normal * 2.0", "vec3(0.6, 0.8, 1.0)"},
      {"2 * normal", "vec3(0.6, 0.8, 1.0)"},  // int converts to float
      {"normal + 1.0", "vec3(1.3, 1.4, 1.5)"},
      {"1.0 - normal.xy", "vec2(0.7, 0.6)"},
      {"i / 4", "0"},  // integer division
      {"i / 4.0", "0.5"},
      {"7 % 3", "1"},
      {"u + 1", "8u"},
      {"-i", "-2"},
      {"m * vec2(1.0, 0.0)", "vec2(1.0, 2.0)"},  // the first column
      {"vec2(1.0, 0.0) * m", "vec2(1.0, 3.0)"},  // dotted with each column
      {"m * m", "mat2(vec2(7.0, 10.0), vec2(15.0, 22.0))"},
      {"m + m", "mat2(vec2(2.0, 4.0), vec2(6.0, 8.0))"},
      {"m * 0.5", "mat2(vec2(0.5, 1.0), vec2(1.5, 2.0))"},
      {"(1 << 4) | 3", "19"},
      {"1.0 / 0.0", "inf"},
  });
}

TEST(Expression, ComparisonsLogicAndChoice) {
  expectAll({
      {"x > 1", "true"},
      {"i == 2 && !flag", "false"},
      {"i == 2 || flag", "true"},
      {"normal == normal", "true"},
      {"normal != vec3(0.3, 0.4, 0.5)", "false"},
      {"light == light", "true"},
      {"x < 1.0 ? normal : zero", "vec3(0.0, 0.0, 0.0)"},
      {"flag ? 1 : 2.5", "1.0"},
      {"lessThan(normal, vec3(0.35))", "bvec3(true, false, false)"},
      {"any(greaterThan(normal, vec3(0.45)))", "true"},
      {"all(equal(ivec2(1, 2), ivec2(1, 3)))", "false"},
      {"isnan(normalize(zero))", "bvec3(true, true, true)"},
  });
}

TEST(Expression, Constructors) {
  expectAll({
      {"vec4(normal.xy, 1, 2)", "vec4(0.3, 0.4, 1.0, 2.0)"},
      {"vec3(1)", "vec3(1.0, 1.0, 1.0)"},
      {"vec2(normal)", "vec2(0.3, 0.4)"},
      {"ivec2(2.7, -2.7)", "ivec2(2, -2)"},
      {"float(i)", "2.0"},
      {"int(x)", "1"},
      {"uint(i)", "2u"},
      {"bool(0.0)", "false"},
      {"float(flag)", "1.0"},
      {"mat2(2.0)", "mat2(vec2(2.0, 0.0), vec2(0.0, 2.0))"},
      {"mat3(m)", "mat3(vec3(1.0, 2.0, 0.0), vec3(3.0, 4.0, 0.0), vec3(0.0, 0.0, 1.0))"},
      {"mat2(1, 2, 3, 4) == m", "true"},
      {"mat2x3(normal, normal * 2.0)[1]", "vec3(0.6, 0.8, 1.0)"},
      {"Light(vec3(0), 1.0).power", "1.0"},
      {"float[3](1, 2, 3)[2]", "3.0"},
      {"float[](1, 2).length()", "2"},
  });
}

TEST(Expression, BuiltInFunctions) {
  expectAll({
      {"dot(normal, vec3(1, 0, 0))", "0.3"},
      {"cross(vec3(1, 0, 0), vec3(0, 1, 0))", "vec3(0.0, 0.0, 1.0)"},
      {"length(vec2(3, 4))", "5.0"},
      {"distance(vec2(0), vec2(3, 4))", "5.0"},
      {"max(x, 0.0)", "1.5"},
      {"max(normal, 0.45)", "vec3(0.45, 0.45, 0.5)"},
      {"min(i, 1)", "1"},
      {"clamp(normal, 0.35, 0.45)", "vec3(0.35, 0.4, 0.45)"},
      {"mix(0.0, 10.0, 0.25)", "2.5"},
      {"mix(vec2(0), vec2(1, 2), bvec2(false, true))", "vec2(0.0, 2.0)"},
      {"step(0.45, normal)", "vec3(0.0, 0.0, 1.0)"},
      {"smoothstep(0.0, 1.0, 0.5)", "0.5"},
      {"pow(2.0, 10.0)", "1024.0"},
      {"sqrt(16)", "4.0"},  // sqrt(int) takes the float overload
      {"inversesqrt(4.0)", "0.5"},
      {"abs(-i)", "2"},
      {"sign(-x)", "-1.0"},
      {"floor(-x)", "-2.0"},
      {"ceil(x)", "2.0"},
      {"fract(x)", "0.5"},
      {"mod(-x, 1.0)", "0.5"},
      {"reflect(vec2(1, -1), vec2(0, 1))", "vec2(1.0, 1.0)"},
      {"refract(vec2(0, -1), vec2(0, 1), 1.0)", "vec2(0.0, -1.0)"},
      {"degrees(radians(90.0))", "90.0"},
      {"exp(0.0) + log(1.0)", "1.0"},
      {"cos(0.0)", "1.0"},
      {"abs(atan(1.0, 1.0) * 4.0 - 3.14159265) < 1e-6", "true"},
      {"transpose(m)", "mat2(vec2(1.0, 3.0), vec2(2.0, 4.0))"},
      {"determinant(m)", "-2.0"},
      {"inverse(m) * m", "mat2(vec2(1.0, 0.0), vec2(0.0, 1.0))"},
      {"outerProduct(vec3(1, 2, 3), vec2(1, 10))", "mat2x3(vec3(1.0, 2.0, 3.0), vec3(10.0, 20.0, 30.0))"},
      {"matrixCompMult(m, m)", "mat2(vec2(1.0, 4.0), vec2(9.0, 16.0))"},
      {"floatBitsToUint(1.0)", "1065353216u"},
      {"normalize(zero)", "vec3(nan, nan, nan)"},
  });
}

TEST(Expression, ErrorsSayWhatIsWrong) {
  expectAll({
      {"nromal", "error: no variable 'nromal' here; did you mean 'normal'?"},
      {"light.positon", "error: Light has no member 'positon'; did you mean 'position'?"},
      {"normal.q", "error: vec3 has no component 'q'"},
      {"normal.xq", "error: '.xq' is not a swizzle (use x y z w, r g b a or s t p q)"},
      {"weights[3]", "error: index 3 is out of range for float[3]"},
      {"weights[x]", "error: an index must be an int or a uint, not float"},
      {"cross(normal.xy, normal.xy)", "error: cross(vec2, vec2): cross() takes two vec3"},
      {"dot(normal, 1.0)", "error: dot(vec3, float): no such overload"},
      {"normal * m", "error: cannot multiply vec3 by mat2"},
      {"normal + vec2(1)", "error: '+' needs vectors of one size, not vec3 and vec2"},
      {"flag + 1", "error: '+' needs numbers, not bool and int"},
      {"x % 2.0", "error: '%' is for integers; use mod() for floats"},
      {"x = 2.0", "error: an expression to print cannot assign ('=')"},
      {"i++", "error: an expression to print cannot change a variable ('++')"},
      {"(x + 1", "error: expected ')' at the end"},
      {"x +", "error: the expression ends too early"},
      {"vec3(1, 2)", "error: vec3() needs 3 components, the arguments have 2"},
      {"texture(tex, vec2(0))",
       "error: texture() needs the quad or a texture, which print does not have (see `info quad`)"},
      {"normalise(normal)",
       "error: no function 'normalise' to call here (print computes with GLSL's built-in functions, not the "
       "shader's own); did you mean 'normalize'?"},
      {"max(normal)", "error: max() does not take 1 argument"},
      {"tex + 1", "error: 'tex' is a sampler2D: it can be printed, not computed with"},
      {"", "error: empty expression"},
  });
}

// What print computes from the recorded values is, bit for bit, what the shader computed
// from the same values: the same instructions run on the same engine.
TEST(Expression, ResultsEqualWhatTheShaderComputed) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in vec3 vNormal;
in vec3 vLight;
uniform float uShininess;
out vec4 color;
void main() {
  vec3 n = normalize(vNormal);
  vec3 l = normalize(vLight);
  float d = pow(max(dot(n, l), 0.0), uShininess);
  float w = sin(d * 3.7) + exp(-d) * inversesqrt(d + 0.1);
  vec3 r = reflect(-l, n);
  color = vec4(r * w, d);
}
)");
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  frontend::UniformData uniforms(p.compiled.reflection);
  const float shininess = 24.0f;
  ASSERT_TRUE(uniforms.set("uShininess", std::span<const float>(&shininess, 1)));
  bindUniforms(runner, uniforms);
  runner.resize(4);
  for (uint32_t i = 0; i < 4; ++i) {
    const float normal[3] = {0.2f + 0.1f * float(i), 0.9f, 0.37f}, light[3] = {0.31f, 0.77f, 0.55f - 0.2f * float(i)};
    ASSERT_TRUE(runner.setInput("vNormal", i, normal));
    ASSERT_TRUE(runner.setInput("vLight", i, light));
  }
  auto rec = recordRun(p, runner, 2);
  const auto& l = rec.lane();
  const uint32_t last = uint32_t(l.steps.size() - 1);
  auto same = [&](const char* expression, const char* variable) {
    auto r = interp::debug::evaluateAt(expression, l, last);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.value.words, l.valueAt(uint32_t(l.resolveName(variable, last)), last)->words) << expression;
  };
  same("normalize(vNormal)", "n");
  same("pow(max(dot(n, l), 0.0), uShininess)", "d");
  EXPECT_EQ(interp::debug::formatValue(interp::debug::evaluateAt("uShininess", l, last).value), "24.0");
  same("sin(d * 3.7) + exp(-d) * inversesqrt(d + 0.1)", "w");
  same("reflect(-l, n)", "r");
  same("vec4(r * w, d)", "color");
}

}  // namespace
}  // namespace pipette::test
