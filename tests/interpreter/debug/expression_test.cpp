// The expression evaluator: GLSL expressions over given values, with GLSL's types and rules,
// computed by the engine; its results equal, bit for bit, what a shader computed from the
// same values; and its errors say what is wrong, with a did-you-mean.
#include <gtest/gtest.h>

#include <bit>
#include <map>

#include "frontend/closest_name.hpp"
#include "interpreter/debug/expression.hpp"
#include "tests/interpreter/debug/debug_fixture.hpp"

namespace pipette::test {
namespace {

using interp::ScalarKind;
using interp::debug::GlslType;
using interp::debug::Value;

std::vector<uint32_t> floats(std::initializer_list<float> values) {
  std::vector<uint32_t> words;
  for (float f : values) words.push_back(std::bit_cast<uint32_t>(f));
  return words;
}

GlslType lightType() {
  GlslType t;
  t.kind = GlslType::Kind::Struct;
  t.name = "Light";
  t.members = {GlslType::vectorOf(ScalarKind::Float, 3), GlslType::scalarOf(ScalarKind::Float)};
  t.memberNames = {"position", "power"};
  t.memberOffsets = {0, 3};
  t.words = 4;
  t.count = 2;
  return t;
}

class MapScope : public interp::debug::NameScope {
 public:
  MapScope() {
    values_["zero"] = {GlslType::vectorOf(ScalarKind::Float, 3), floats({0, 0, 0})};
    values_["normal"] = {GlslType::vectorOf(ScalarKind::Float, 3), floats({0.3f, 0.4f, 0.5f})};
    values_["m"] = {GlslType::matrixOf(2, 2), floats({1, 2, 3, 4})};  // columns (1,2) and (3,4)
    values_["i"] = {GlslType::scalarOf(ScalarKind::Int), {2}};
    values_["u"] = {GlslType::scalarOf(ScalarKind::UInt), {7}};
    values_["x"] = {GlslType::scalarOf(ScalarKind::Float), floats({1.5f})};
    values_["flag"] = {GlslType::scalarOf(ScalarKind::Bool), {1}};
    values_["weights"] = {GlslType::arrayOf(GlslType::scalarOf(ScalarKind::Float), 3), floats({0.25f, 0.5f, 0.75f})};
    std::vector<uint32_t> light = floats({1, 2, 3, 4});
    values_["light"] = {lightType(), light};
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
    static const GlslType light = lightType();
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

TEST(Expression, NamesMembersSwizzlesAndIndices) {
  EXPECT_EQ(eval("normal"), "vec3(0.3, 0.4, 0.5)");
  EXPECT_EQ(eval("normal.zyx"), "vec3(0.5, 0.4, 0.3)");
  EXPECT_EQ(eval("normal.b"), "0.5");
  EXPECT_EQ(eval("light.position.y"), "2.0");
  EXPECT_EQ(eval("light"), "Light(position: vec3(1.0, 2.0, 3.0), power: 4.0)");
  EXPECT_EQ(eval("weights[1]"), "0.5");
  EXPECT_EQ(eval("weights[i]"), "0.75");  // a computed index
  EXPECT_EQ(eval("weights[i - 2]"), "0.25");
  EXPECT_EQ(eval("m[1]"), "vec2(3.0, 4.0)");
  EXPECT_EQ(eval("m[1][0]"), "3.0");
  EXPECT_EQ(eval("normal[i]"), "0.5");
  EXPECT_EQ(eval("weights.length()"), "3");
  EXPECT_EQ(eval("x.xx"), "vec2(1.5, 1.5)");
  EXPECT_EQ(eval("tex"), "sampler2D(slot 0)");
}

TEST(Expression, ArithmeticWithGlslsTypeRules) {
  EXPECT_EQ(eval("normal * 2.0"), "vec3(0.6, 0.8, 1.0)");
  EXPECT_EQ(eval("2 * normal"), "vec3(0.6, 0.8, 1.0)");  // int converts to float
  EXPECT_EQ(eval("normal + 1.0"), "vec3(1.3, 1.4, 1.5)");
  EXPECT_EQ(eval("1.0 - normal.xy"), "vec2(0.7, 0.6)");
  EXPECT_EQ(eval("i / 4"), "0");  // integer division
  EXPECT_EQ(eval("i / 4.0"), "0.5");
  EXPECT_EQ(eval("7 % 3"), "1");
  EXPECT_EQ(eval("u + 1"), "8u");
  EXPECT_EQ(eval("-i"), "-2");
  EXPECT_EQ(eval("m * vec2(1.0, 0.0)"), "vec2(1.0, 2.0)");  // the first column
  EXPECT_EQ(eval("vec2(1.0, 0.0) * m"), "vec2(1.0, 3.0)");  // dotted with each column
  EXPECT_EQ(eval("m * m"), "mat2(vec2(7.0, 10.0), vec2(15.0, 22.0))");
  EXPECT_EQ(eval("m + m"), "mat2(vec2(2.0, 4.0), vec2(6.0, 8.0))");
  EXPECT_EQ(eval("m * 0.5"), "mat2(vec2(0.5, 1.0), vec2(1.5, 2.0))");
  EXPECT_EQ(eval("(1 << 4) | 3"), "19");
  EXPECT_EQ(eval("1.0 / 0.0"), "inf");
}

TEST(Expression, ComparisonsLogicAndChoice) {
  EXPECT_EQ(eval("x > 1"), "true");
  EXPECT_EQ(eval("i == 2 && !flag"), "false");
  EXPECT_EQ(eval("i == 2 || flag"), "true");
  EXPECT_EQ(eval("normal == normal"), "true");
  EXPECT_EQ(eval("normal != vec3(0.3, 0.4, 0.5)"), "false");
  EXPECT_EQ(eval("light == light"), "true");
  EXPECT_EQ(eval("x < 1.0 ? normal : zero"), "vec3(0.0, 0.0, 0.0)");
  EXPECT_EQ(eval("flag ? 1 : 2.5"), "1.0");
  EXPECT_EQ(eval("lessThan(normal, vec3(0.35))"), "bvec3(true, false, false)");
  EXPECT_EQ(eval("any(greaterThan(normal, vec3(0.45)))"), "true");
  EXPECT_EQ(eval("all(equal(ivec2(1, 2), ivec2(1, 3)))"), "false");
  EXPECT_EQ(eval("isnan(normalize(zero))"), "bvec3(true, true, true)");
}

TEST(Expression, Constructors) {
  EXPECT_EQ(eval("vec4(normal.xy, 1, 2)"), "vec4(0.3, 0.4, 1.0, 2.0)");
  EXPECT_EQ(eval("vec3(1)"), "vec3(1.0, 1.0, 1.0)");
  EXPECT_EQ(eval("vec2(normal)"), "vec2(0.3, 0.4)");
  EXPECT_EQ(eval("ivec2(2.7, -2.7)"), "ivec2(2, -2)");
  EXPECT_EQ(eval("float(i)"), "2.0");
  EXPECT_EQ(eval("int(x)"), "1");
  EXPECT_EQ(eval("uint(i)"), "2u");
  EXPECT_EQ(eval("bool(0.0)"), "false");
  EXPECT_EQ(eval("float(flag)"), "1.0");
  EXPECT_EQ(eval("mat2(2.0)"), "mat2(vec2(2.0, 0.0), vec2(0.0, 2.0))");
  EXPECT_EQ(eval("mat3(m)"), "mat3(vec3(1.0, 2.0, 0.0), vec3(3.0, 4.0, 0.0), vec3(0.0, 0.0, 1.0))");
  EXPECT_EQ(eval("mat2(1, 2, 3, 4) == m"), "true");
  EXPECT_EQ(eval("mat2x3(normal, normal * 2.0)[1]"), "vec3(0.6, 0.8, 1.0)");
  EXPECT_EQ(eval("Light(vec3(0), 1.0).power"), "1.0");
  EXPECT_EQ(eval("float[3](1, 2, 3)[2]"), "3.0");
  EXPECT_EQ(eval("float[](1, 2).length()"), "2");
}

TEST(Expression, BuiltInFunctions) {
  EXPECT_EQ(eval("dot(normal, vec3(1, 0, 0))"), "0.3");
  EXPECT_EQ(eval("cross(vec3(1, 0, 0), vec3(0, 1, 0))"), "vec3(0.0, 0.0, 1.0)");
  EXPECT_EQ(eval("length(vec2(3, 4))"), "5.0");
  EXPECT_EQ(eval("distance(vec2(0), vec2(3, 4))"), "5.0");
  EXPECT_EQ(eval("max(x, 0.0)"), "1.5");
  EXPECT_EQ(eval("max(normal, 0.45)"), "vec3(0.45, 0.45, 0.5)");
  EXPECT_EQ(eval("min(i, 1)"), "1");
  EXPECT_EQ(eval("clamp(normal, 0.35, 0.45)"), "vec3(0.35, 0.4, 0.45)");
  EXPECT_EQ(eval("mix(0.0, 10.0, 0.25)"), "2.5");
  EXPECT_EQ(eval("mix(vec2(0), vec2(1, 2), bvec2(false, true))"), "vec2(0.0, 2.0)");
  EXPECT_EQ(eval("step(0.45, normal)"), "vec3(0.0, 0.0, 1.0)");
  EXPECT_EQ(eval("smoothstep(0.0, 1.0, 0.5)"), "0.5");
  EXPECT_EQ(eval("pow(2.0, 10.0)"), "1024.0");
  EXPECT_EQ(eval("sqrt(16)"), "4.0");  // sqrt(int) takes the float overload
  EXPECT_EQ(eval("inversesqrt(4.0)"), "0.5");
  EXPECT_EQ(eval("abs(-i)"), "2");
  EXPECT_EQ(eval("sign(-x)"), "-1.0");
  EXPECT_EQ(eval("floor(-x)"), "-2.0");
  EXPECT_EQ(eval("ceil(x)"), "2.0");
  EXPECT_EQ(eval("fract(x)"), "0.5");
  EXPECT_EQ(eval("mod(-x, 1.0)"), "0.5");
  EXPECT_EQ(eval("reflect(vec2(1, -1), vec2(0, 1))"), "vec2(1.0, 1.0)");
  EXPECT_EQ(eval("refract(vec2(0, -1), vec2(0, 1), 1.0)"), "vec2(0.0, -1.0)");
  EXPECT_EQ(eval("degrees(radians(90.0))"), "90.0");
  EXPECT_EQ(eval("exp(0.0) + log(1.0)"), "1.0");
  EXPECT_EQ(eval("cos(0.0)"), "1.0");
  EXPECT_EQ(eval("abs(atan(1.0, 1.0) * 4.0 - 3.14159265) < 1e-6"), "true");
  EXPECT_EQ(eval("transpose(m)"), "mat2(vec2(1.0, 3.0), vec2(2.0, 4.0))");
  EXPECT_EQ(eval("determinant(m)"), "-2.0");
  EXPECT_EQ(eval("inverse(m) * m"), "mat2(vec2(1.0, 0.0), vec2(0.0, 1.0))");
  EXPECT_EQ(eval("outerProduct(vec3(1, 2, 3), vec2(1, 10))"), "mat2x3(vec3(1.0, 2.0, 3.0), vec3(10.0, 20.0, 30.0))");
  EXPECT_EQ(eval("matrixCompMult(m, m)"), "mat2(vec2(1.0, 4.0), vec2(9.0, 16.0))");
  EXPECT_EQ(eval("floatBitsToUint(1.0)"), "1065353216u");
  EXPECT_EQ(eval("normalize(zero)"), "vec3(nan, nan, nan)");
}

TEST(Expression, ErrorsSayWhatIsWrong) {
  EXPECT_EQ(eval("nromal"), "error: no variable 'nromal' here; did you mean 'normal'?");
  EXPECT_EQ(eval("light.positon"), "error: Light has no member 'positon'; did you mean 'position'?");
  EXPECT_EQ(eval("normal.q"), "error: vec3 has no component 'q'");
  EXPECT_EQ(eval("normal.xq"), "error: '.xq' is not a swizzle (use x y z w, r g b a or s t p q)");
  EXPECT_EQ(eval("weights[3]"), "error: index 3 is out of range for float[3]");
  EXPECT_EQ(eval("weights[x]"), "error: an index must be an int or a uint, not float");
  EXPECT_EQ(eval("cross(normal.xy, normal.xy)"), "error: cross(vec2, vec2): cross() takes two vec3");
  EXPECT_EQ(eval("dot(normal, 1.0)"), "error: dot(vec3, float): no such overload");
  EXPECT_EQ(eval("normal * m"), "error: cannot multiply vec3 by mat2");
  EXPECT_EQ(eval("normal + vec2(1)"), "error: '+' needs vectors of one size, not vec3 and vec2");
  EXPECT_EQ(eval("flag + 1"), "error: '+' needs numbers, not bool and int");
  EXPECT_EQ(eval("x % 2.0"), "error: '%' is for integers; use mod() for floats");
  EXPECT_EQ(eval("x = 2.0"), "error: an expression to print cannot assign ('=')");
  EXPECT_EQ(eval("i++"), "error: an expression to print cannot change a variable ('++')");
  EXPECT_EQ(eval("(x + 1"), "error: expected ')' at the end");
  EXPECT_EQ(eval("x +"), "error: the expression ends too early");
  EXPECT_EQ(eval("vec3(1, 2)"), "error: vec3() needs 3 components, the arguments have 2");
  EXPECT_EQ(eval("texture(tex, vec2(0))"), "error: texture() needs the quad or a texture, which print does not have (see `info quad`)");
  EXPECT_EQ(eval("normalise(normal)"),
            "error: no function 'normalise' to call here (print computes with GLSL's built-in functions, not the "
            "shader's own); did you mean 'normalize'?");
  EXPECT_EQ(eval("max(normal)"), "error: max() does not take 1 argument");
  EXPECT_EQ(eval("tex + 1"), "error: 'tex' is a sampler2D: it can be printed, not computed with");
  EXPECT_EQ(eval(""), "error: empty expression");
}

// What print computes from the recorded values is, bit for bit, what the shader computed
// from the same values: the same instructions run on the same engine.
TEST(Expression, ResultsEqualWhatTheShaderComputed) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in vec3 vNormal;
in vec3 vLight;
out vec4 color;
void main() {
  vec3 n = normalize(vNormal);
  vec3 l = normalize(vLight);
  float d = pow(max(dot(n, l), 0.0), 24.0);
  float w = sin(d * 3.7) + exp(-d) * inversesqrt(d + 0.1);
  vec3 r = reflect(-l, n);
  color = vec4(r * w, d);
}
)");
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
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
  same("pow(max(dot(n, l), 0.0), 24.0)", "d");
  same("sin(d * 3.7) + exp(-d) * inversesqrt(d + 0.1)", "w");
  same("reflect(-l, n)", "r");
  same("vec4(r * w, d)", "color");
}

}  // namespace
}  // namespace pipette::test
