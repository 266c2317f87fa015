// No false warnings: the warnings for shaders that compile but draw wrongly (a vertex shader
// that never writes gl_Position, a fragment shader that writes no colour, an integer division
// that truncates where a float is used) must not appear for correct shaders. Checked on every
// stage of every piglit suiteA test (thousands of shaders that pass on Mesa), assembled as
// shader_runner does (each stage's sections joined, `#version` from [require] when absent).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "frontend/glsl_compiler.hpp"

namespace pipette::frontend {
namespace {

bool isLikelyMistakeWarning(const Diagnostic& d) {
  if (d.severity != Severity::Warning) return false;
  for (const char* kind : {"never writes gl_Position", "writes no colour", "is declared but never written", "divides two integers"})
    if (d.message.find(kind) != std::string::npos) return true;
  return false;
}

struct Stages {
  std::string vertex, fragment;
};

// `GLSL >= 1.20` -> "#version 120\n", `GLSL ES >= 3.00` -> "#version 300 es\n".
std::string versionLine(const std::string& require) {
  std::istringstream in(require);
  for (std::string line; std::getline(in, line);) {
    bool es = line.find("GLSL ES >=") != std::string::npos;
    size_t at = line.find(es ? "GLSL ES >=" : "GLSL >=");
    if (at == std::string::npos) continue;
    float v = std::stof(line.substr(at + (es ? 10 : 7)));
    int n = int(v * 100 + 0.5f);
    return "#version " + std::to_string(n) + (es && n != 100 ? " es" : "") + "\n";
  }
  return "#version 110\n";
}

Stages readStages(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> sections;
  std::vector<std::string> order;
  std::string current, line;
  while (std::getline(in, line)) {
    if (line.starts_with("[") && line.find(']') != std::string::npos) {
      current = line.substr(1, line.find(']') - 1);
      order.push_back(current);
      continue;
    }
    if (current == "vertex shader" || current == "fragment shader") {
      std::string& text = sections[current + "#" + std::to_string(order.size())];
      text += line + "\n";
    } else if (current == "require") {
      sections["require"] += line + "\n";
    }
  }
  Stages s;
  std::string version = versionLine(sections["require"]);
  for (size_t i = 0; i < order.size(); ++i) {
    auto it = sections.find(order[i] + "#" + std::to_string(i + 1));
    if (it == sections.end()) continue;
    std::string& unit = order[i] == "vertex shader" ? s.vertex : s.fragment;
    std::string text = it->second;
    if (!unit.empty()) {
      if (size_t v = text.find("#version"); v != std::string::npos) text.replace(v, 2, "//");
    } else if (text.find("#version") == std::string::npos) {
      unit = version;
    }
    unit += text;
  }
  return s;
}

// True warnings: suiteA shaders that really do what the warning says, because the test only
// links them. Each with its reason; the list only shrinks.
const std::set<std::string> kTrueWarnings = {
    // An empty fragment main(): the test checks `link success` and draws nothing.
    "tests/spec/glsl-1.10/execution/glsl-fs-multiple-builtins.shader_test",
};

TEST(SuiteAWarnings, NoLikelyMistakeWarningOnSuiteAShaders) {
  std::ifstream list(PIPETTE_SUITE_A_LIST);
  ASSERT_TRUE(list) << PIPETTE_SUITE_A_LIST;
  int files = 0, compiled = 0, otherWarnings = 0, trueWarnings = 0;
  for (std::string relative; std::getline(list, relative);) {
    if (relative.empty()) continue;
    ++files;
    Stages stages = readStages(std::string(PIPETTE_PIGLIT_ROOT) + "/" + relative);
    for (auto [text, stage] : {std::pair{&stages.vertex, ShaderStage::Vertex}, std::pair{&stages.fragment, ShaderStage::Fragment}}) {
      if (text->empty()) continue;
      CompiledShader s = compileShader({relative, *text, stage}, CompileOptions{false, false});
      if (!s.ok) continue;
      ++compiled;
      for (const Diagnostic& d : s.diagnostics) {
        if (isLikelyMistakeWarning(d) && kTrueWarnings.count(relative)) {
          ++trueWarnings;
          continue;
        }
        EXPECT_FALSE(isLikelyMistakeWarning(d)) << formatDiagnostic(d);
        otherWarnings += d.severity == Severity::Warning && !isLikelyMistakeWarning(d);
      }
    }
  }
  EXPECT_EQ(trueWarnings, int(kTrueWarnings.size()));  // each listed file still warns, once
  EXPECT_GT(files, 4000);
  EXPECT_GT(compiled, 7000);
  std::printf("%d files, %d stages compiled, %d other warnings (glslang's own)\n", files, compiled, otherWarnings);
}

}  // namespace
}  // namespace pipette::frontend
