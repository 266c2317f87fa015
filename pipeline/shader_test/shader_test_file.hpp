// A parsed piglit .shader_test file: its requirements, shader sources (with the file line
// each starts at, so diagnostics name the .shader_test line), vertex data and [test]
// commands. Parsing only; shader_test_runner executes it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/shader_test/test_command.hpp"

namespace pipette::shader_test {

struct Requirement {
  enum class Kind { GlslVersion, GlVersion, GlslEsVersion, GlEsVersion, Limit, Extension, Size, Rlimit, Other };
  Kind kind = Kind::Other;
  std::string name;        // limit or extension name
  std::string comparison;  // ">=", ">", "<=", "<", "==", "!="
  double value = 0;        // version as 1.30 -> 1.30, limit value
  int width = 0, height = 0;
  int line = 0;
  std::string text;
};

struct ShaderSection {
  enum class Stage { Vertex, Fragment, Other };
  Stage stage = Stage::Other;
  std::string kind;        // section name, e.g. "vertex shader"
  std::string source;
  int firstLine = 0;       // file line of the first source line
  bool passthrough = false;
  // [vertex shader file] / [fragment shader file]: the file the source was read from (relative
  // to the test's folder, as older piglit did), whose line 1 is firstLine; empty for inline text.
  std::string sourceFile;
};

struct VertexColumn {
  std::string name;   // attribute name
  std::string type;   // float, int, uint, ...
  int components = 1;
  int line = 0;
};

struct VertexData {
  std::vector<VertexColumn> columns;
  std::vector<std::vector<double>> rows;
  int line = 0;
};

// A section Pipette cannot run ([geometry shader], [compute shader], [vertex program], ...):
// the file is skipped, naming it.
struct UnsupportedSection {
  std::string name;
  int line = 0;
};

struct ShaderTestFile {
  std::string path;
  std::vector<UnsupportedSection> unsupportedSections;
  std::vector<Requirement> requirements;
  std::vector<ShaderSection> shaders;
  std::optional<VertexData> vertexData;
  std::vector<TestCommand> commands;
  int testSectionLine = 0;

  // GLSL version the [require] section asks for (110 when none), and whether it is ES.
  int glslVersion() const;
  bool glslEs() const;
  // Whether the file asks for an OpenGL ES context (GL ES or GLSL ES in [require]).
  bool esContext() const;
};

struct ParseError {
  std::string path;
  int line = 0;
  std::string message;
  std::string format() const { return path + ":" + std::to_string(line) + ": error: " + message; }
};

struct ParseResult {
  // With an error in [test], the file as parsed up to it (requirements and shaders).
  std::optional<ShaderTestFile> file;
  std::optional<ParseError> error;
};

ParseResult parseShaderTest(const std::string& path, const std::string& text);
ParseResult readShaderTest(const std::string& path);

}  // namespace pipette::shader_test
