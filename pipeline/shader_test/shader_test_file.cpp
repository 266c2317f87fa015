// Section splitting and [require] / [vertex data] parsing of piglit .shader_test files.
#include "pipeline/shader_test/shader_test_file.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/image_limits.hpp"

namespace pipette::shader_test {

namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// "SIZE W H": two whole numbers within Pipette's image limits, checked before the window is
// allocated (an absurd SIZE is an error naming the limit, not an allocation failure).
std::optional<std::string> sizeLineProblem(const std::string& line) {
  std::istringstream in(line);
  std::string keyword, words[3];
  in >> keyword >> words[0] >> words[1] >> words[2];
  uint64_t side[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const std::string& w = words[i];
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), side[i]);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size())
      return "SIZE takes a width and a height in pixels, like SIZE 250 250 (got '" + line + "')";
  }
  if (!words[2].empty()) return "SIZE takes a width and a height, nothing more (got '" + line + "')";
  if (auto problem = pipeline::imageSizeProblem(side[0], side[1])) return "SIZE " + *problem;
  return std::nullopt;
}

std::optional<Requirement> parseRequirement(const std::string& line, int number) {
  std::istringstream in(line);
  Requirement r;
  r.line = number;
  r.text = line;
  std::string first;
  in >> first;
  if (first == "GLSL" || first == "GL") {
    std::string next;
    in >> next;
    bool es = next == "ES";
    if (es || next == "COMPAT" || next == "CORE") in >> r.comparison;  // GL CORE >= 3.1
    else r.comparison = next;
    in >> r.value;
    r.kind = first == "GLSL" ? (es ? Requirement::Kind::GlslEsVersion : Requirement::Kind::GlslVersion)
                             : (es ? Requirement::Kind::GlEsVersion : Requirement::Kind::GlVersion);
    return r;
  }
  if (first == "SIZE") {
    r.kind = Requirement::Kind::Size;
    in >> r.width >> r.height;
    return r;
  }
  if (first == "rlimit") {
    r.kind = Requirement::Kind::Rlimit;
    in >> r.value;
    return r;
  }
  if (first.rfind("GL_MAX_", 0) == 0) {
    r.kind = Requirement::Kind::Limit;
    r.name = first;
    in >> r.comparison >> r.value;
    return r;
  }
  if (first.rfind("GL_", 0) == 0 || first.rfind("!GL_", 0) == 0) {
    r.kind = Requirement::Kind::Extension;
    r.name = first;
    return r;
  }
  r.kind = Requirement::Kind::Other;
  r.name = first;
  return r;
}

std::optional<ParseError> parseVertexHeader(const std::string& line, int number, VertexData* data,
                                            const std::string& path) {
  std::istringstream in(line);
  for (std::string column; in >> column;) {
    VertexColumn c;
    c.line = number;
    size_t a = column.find('/');
    size_t b = column.find('/', a == std::string::npos ? a : a + 1);
    if (a == std::string::npos) return ParseError{path, number, "vertex data column '" + column + "' is not name/type/count"};
    c.name = column.substr(0, a);
    std::string rest = column.substr(a + 1);
    if (b != std::string::npos) {
      c.type = column.substr(a + 1, b - a - 1);
      std::string count = column.substr(b + 1);
      // Either a count or a GLSL type name (vec4): take the trailing digit for vecN.
      if (!count.empty() && std::isdigit(static_cast<unsigned char>(count[0]))) {
        auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), c.components);
        if (ec != std::errc() || c.components < 1 || c.components > 16)
          return ParseError{path, number, "vertex data column '" + column + "': the count must be 1 to 16"};
      }
      else if (!count.empty() && std::isdigit(static_cast<unsigned char>(count.back()))) c.components = count.back() - '0';
    } else {
      c.type = rest;
    }
    data->columns.push_back(c);
  }
  return std::nullopt;
}

// One [vertex data] row: decimal or hex (0x...) numbers separated by blanks.
std::optional<std::string> parseVertexRow(const std::string& content, std::vector<double>& values) {
  std::istringstream row(content);
  for (std::string w; row >> w;) {
    char* end = nullptr;
    double v = std::strtod(w.c_str(), &end);
    if (*end) {
      if (w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) v = double(std::strtoull(w.c_str(), nullptr, 16));
      else return "vertex data value '" + w + "' is not a number";
    }
    values.push_back(v);
  }
  return std::nullopt;
}

// [vertex shader file] names a file beside the test. The name must stay inside the test's
// folder (no absolute path, no ..), so a test cannot show another file's lines in its messages.
std::optional<std::string> readSectionFile(const std::string& testPath, const std::string& name, std::string& text) {
  std::filesystem::path relative(name);
  if (relative.is_absolute() || std::any_of(relative.begin(), relative.end(), [](const auto& p) { return p == ".."; }))
    return "the shader file '" + name + "' must be a path inside the test's folder (no absolute path, no ..)";
  std::filesystem::path full = std::filesystem::path(testPath).parent_path() / relative;
  std::ifstream in(full, std::ios::binary);
  if (!in) return "cannot read the shader file '" + full.string() + "' (named relative to the test's folder)";
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return std::nullopt;
}

// A [vertex shader], [fragment shader], [vertex shader passthrough] or [... shader file] section;
// the source (or the file name) comes on the lines after the header at `number`.
ShaderSection& addShaderSection(ShaderTestFile& file, const std::string& name, int number) {
  ShaderSection s;
  s.kind = name;
  s.firstLine = number + 1;
  s.stage = name.starts_with("fragment") ? ShaderSection::Stage::Fragment : ShaderSection::Stage::Vertex;
  s.passthrough = name == "vertex shader passthrough";
  file.shaders.push_back(s);
  return file.shaders.back();
}

}  // namespace

int ShaderTestFile::glslVersion() const {
  for (const Requirement& r : requirements)
    if (r.kind == Requirement::Kind::GlslVersion || r.kind == Requirement::Kind::GlslEsVersion) {
      int v = static_cast<int>(r.value * 100 + 0.5);
      return r.comparison == ">" ? v + 10 : v;
    }
  // An ES context with no GLSL requirement compiles a shader without #version as GLSL ES 1.00.
  return esContext() ? 100 : 110;
}

bool ShaderTestFile::esContext() const {
  for (const Requirement& r : requirements)
    if (r.kind == Requirement::Kind::GlEsVersion || r.kind == Requirement::Kind::GlslEsVersion) return true;
  return false;
}

bool ShaderTestFile::glslEs() const {
  for (const Requirement& r : requirements) {
    if (r.kind == Requirement::Kind::GlslEsVersion) return true;
    if (r.kind == Requirement::Kind::GlslVersion) return false;
  }
  return esContext();
}

ParseResult parseShaderTest(const std::string& path, const std::string& text) {
  ShaderTestFile file;
  file.path = path;
  ParseResult result;
  enum class Section { None, Require, Shader, ShaderFile, VertexData, Test, Ignored } section = Section::None;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  ShaderSection* shader = nullptr;
  bool headerSeen = false;
  int fileSectionLine = 0;  // the [... shader file] header whose file name is still to come
  bool textBeforeSections = false;  // other than comments
  auto fail = [&](int line, std::string message) {
    result.error = ParseError{path, line, std::move(message)};
    return result;
  };
  while (std::getline(in, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::string line = trim(raw);
    if (!line.empty() && line.front() == '[' && line.back() == ']') {
      std::string name = line.substr(1, line.size() - 2);
      if (fileSectionLine) return fail(fileSectionLine, "[" + file.shaders.back().kind + "] names no file");
      shader = nullptr;
      if (name == "require") section = Section::Require;
      else if (name == "test") { section = Section::Test; file.testSectionLine = number; }
      else if (name == "vertex data") { section = Section::VertexData; file.vertexData = VertexData{}; file.vertexData->line = number; headerSeen = false; }
      else if (name == "vertex shader" || name == "fragment shader" || name == "vertex shader passthrough") {
        section = Section::Shader;
        shader = &addShaderSection(file, name, number);
      } else if (name == "vertex shader file" || name == "fragment shader file") {
        section = Section::ShaderFile;
        addShaderSection(file, name, number);
        fileSectionLine = number;
      } else if (name.ends_with(" spirv")) {
        section = Section::Ignored;  // the SPIR-V alternative to GLSL sections (shader_runner -spirv)
      } else if (name.find("shader") != std::string::npos || name.find("program") != std::string::npos ||
                 name == "geometry layout") {
        section = Section::Ignored;  // stages and formats Pipette does not run: the file is skipped
        file.unsupportedSections.push_back({name, number});
      } else {
        return fail(number, "unknown section [" + name + "]");
      }
      continue;
    }
    switch (section) {
      case Section::Shader:
        shader->source += raw + "\n";
        break;
      case Section::ShaderFile: {
        if (line.empty() || line[0] == '#') break;
        if (!fileSectionLine) return fail(number, "[" + file.shaders.back().kind + "] takes one file name");
        ShaderSection& s = file.shaders.back();
        if (auto e = readSectionFile(path, line, s.source)) return fail(number, *e);
        s.sourceFile = (std::filesystem::path(path).parent_path() / line).string();
        s.firstLine = 1;
        fileSectionLine = 0;
        break;
      }
      case Section::Require:
        if (line.empty() || line[0] == '#') break;
        if (line.starts_with("SIZE"))
          if (auto problem = sizeLineProblem(line)) return fail(number, *problem);
        if (auto r = parseRequirement(line, number)) file.requirements.push_back(*r);
        break;
      case Section::VertexData: {
        std::string content = trim(line.substr(0, line.find('#')));
        if (content.empty()) break;
        if (!headerSeen) {
          if (auto e = parseVertexHeader(content, number, &*file.vertexData, path)) {
            result.error = e;
            return result;
          }
          headerSeen = true;
          break;
        }
        std::vector<double> values;
        if (auto e = parseVertexRow(content, values)) return fail(number, *e);
        file.vertexData->rows.push_back(values);
        break;
      }
      case Section::Test: {
        std::string content = trim(line.substr(0, line.find('#')));
        if (content.empty()) break;
        TestCommand c;
        if (auto e = parseTestCommand(line, number, &c)) {
          result.file = file;  // what came before, so unmet requirements can still skip the file
          return fail(number, *e);
        }
        file.commands.push_back(c);
        break;
      }
      default:  // piglit allows any text before the first section (// and /* */ comments too)
        textBeforeSections = textBeforeSections || (!line.empty() && line[0] != '#' && !line.starts_with("//"));
        break;
    }
  }
  if (fileSectionLine) return fail(fileSectionLine, "[" + file.shaders.back().kind + "] names no file");
  // No section at all, yet some text: a shader or an image given by mistake. (A file of
  // comments alone is one with nothing to run, which the runner reports.)
  if (section == Section::None && textBeforeSections)
    return fail(number, "no [require], shader or [test] section: not a .shader_test file");
  result.file = std::move(file);
  return result;
}

ParseResult readShaderTest(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) {
    ParseResult r;
    r.error = ParseError{path, 0, std::filesystem::is_directory(path, ec) ? "is a directory, not a .shader_test file" : "cannot open the file"};
    return r;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseShaderTest(path, buffer.str());
}

}  // namespace pipette::shader_test
