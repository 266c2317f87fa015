// The assignment file reader: one function per table ([assignment], [limits], [[tests]] and
// its probes), each checking that it knows every key, so that a typo ("point", "depend_on")
// is an error at its line rather than a test that silently grades differently.
#include "pipeline/grader/assignment_file.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "pipeline/grader/flip_metric.hpp"
#include "pipeline/scene/toml_reader.hpp"

namespace pipette::grader {

AssignmentError::AssignmentError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : "") +
                         (line > 0 && column > 0 ? std::to_string(column) + ":" : "") + " error: " + message),
      line_(line) {}

namespace {

namespace fs = std::filesystem;

class Reader : public pipeline::TomlReader<AssignmentError> {
 public:
  using TomlReader::TomlReader;

  double number(const toml::node& n, const std::string& what, double min, double max) const {
    auto v = n.value<double>();
    if (!v || !(n.is_integer() || n.is_floating_point())) fail(n, what + " must be a number");
    if (!(*v >= min && *v <= max)) fail(n, what + " must be from " + format(min) + " to " + format(max));
    return *v;
  }

  std::vector<std::string> strings(const toml::node& n, const std::string& what) const {
    const toml::array* a = n.as_array();
    if (!a) fail(n, what + " must be an array of strings, like [\"a\", \"b\"]");
    std::vector<std::string> out;
    for (const toml::node& e : *a) out.push_back(string(e, "each element of " + what));
    return out;
  }

  // A path relative to the assignment file that must exist (as a file, or a folder).
  std::string existingPath(const toml::node& n, const std::string& what, bool folder) const {
    std::string p = string(n, what);
    fs::path resolved = fs::path(p).is_absolute() || directory().empty() ? fs::path(p) : (directory() / p).lexically_normal();
    std::error_code ec;
    bool ok = folder ? fs::is_directory(resolved, ec) : fs::is_regular_file(resolved, ec);
    if (!ok) fail(n, what + " '" + p + "' is not " + (folder ? "a folder" : "a file") + " (looked for " + resolved.string() + ")");
    return resolved.string();
  }

  std::string dir() const { return directory().string(); }

 private:
  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
};

void readLimits(const Reader& r, const toml::table& t, Limits& limits, const std::string& where) {
  r.checkKeys(t, {"instructions", "seconds", "memory_mb"}, where);
  if (const toml::node* n = t.get("instructions"))
    limits.instructions = uint64_t(r.number(*n, "instructions", 1000, double(kMaxInstructions)));
  if (const toml::node* n = t.get("seconds")) limits.seconds = r.number(*n, "seconds", 0.1, kMaxSeconds);
  if (const toml::node* n = t.get("memory_mb")) limits.memoryMb = uint64_t(r.number(*n, "memory_mb", 64, double(kMaxMemoryMb)));
}

void readHeader(const Reader& r, const toml::table& t, Assignment& a) {
  r.checkKeys(t, {"name", "files", "reference", "max_file_kb"}, "[assignment]");
  if (const toml::node* n = t.get("name")) a.name = r.string(*n, "name");
  const toml::node* files = t.get("files");
  if (!files) r.fail(t, "[assignment] needs files = [\"shader.vert\", \"shader.frag\"]: what a submission contains");
  a.files = r.strings(*files, "files");
  if (a.files.empty()) r.fail(*files, "files must name at least one file");
  std::set<std::string> seen;
  for (const std::string& f : a.files) {
    if (f.empty() || f.find('/') != std::string::npos || f.find('\\') != std::string::npos || f == "." || f == "..")
      r.fail(*files, "files are plain names in the submission's folder, like \"phong.frag\" (not '" + f + "')");
    if (!seen.insert(f).second) r.fail(*files, "files names '" + f + "' twice");
  }
  if (const toml::node* n = t.get("reference")) a.referenceDir = r.existingPath(*n, "reference", true);
  if (const toml::node* n = t.get("max_file_kb")) a.maxFileBytes = uint64_t(r.number(*n, "max_file_kb", 1, 16384)) * 1024;
}

MetricKind readMetric(const Reader& r, const toml::node& n) {
  std::string s = r.string(n, "compare");
  if (s == "tolerance") return MetricKind::Tolerance;
  if (s == "ssim") return MetricKind::Ssim;
  if (s == "flip") return MetricKind::Flip;
  r.fail(n, "compare '" + s + "' is not one of: tolerance, ssim, flip");
}

// The credit thresholds: what "full" means per metric unless given (exact match, SSIM 0.99,
// mean FLIP 0.05), and `no_credit` defaults to the same (all or nothing).
void readComparison(const Reader& r, const toml::table& t, TestSpec& test) {
  Comparison& c = test.compare;
  if (const toml::node* n = t.get("compare")) c.metric = readMetric(r, *n);
  if (!test.probes.empty()) c.metric = MetricKind::Probes;
  if (const toml::node* n = t.get("tolerance")) c.tolerance = float(r.number(*n, "tolerance", 0, 1));
  if (const toml::node* n = t.get("alpha")) c.compareAlpha = r.boolean(*n, "alpha");
  if (const toml::node* n = t.get("ppd")) c.pixelsPerDegree = float(r.number(*n, "ppd", 1, 1000));
  c.fullCredit = c.metric == MetricKind::Ssim ? 0.99 : c.metric == MetricKind::Flip ? 0.05 : 0.0;
  if (const toml::node* n = t.get("full_credit")) c.fullCredit = r.number(*n, "full_credit", c.metric == MetricKind::Ssim ? -1 : 0, 1);
  c.noCredit = c.fullCredit;
  if (const toml::node* n = t.get("no_credit")) {
    c.noCredit = r.number(*n, "no_credit", c.metric == MetricKind::Ssim ? -1 : 0, 1);
    bool ordered = c.higherIsBetter() ? c.noCredit <= c.fullCredit : c.noCredit >= c.fullCredit;
    if (!ordered)
      r.fail(*n, std::string("no_credit must be ") + (c.higherIsBetter() ? "below" : "above") + " full_credit for compare = \"" +
                     metricName(c.metric) + "\" (" + (c.higherIsBetter() ? "higher" : "lower") + " is better)");
  }
}

Probe readProbe(const Reader& r, const toml::table& t) {
  r.checkKeys(t, {"at", "color", "tolerance"}, "[[tests.probes]]");
  Probe p;
  p.line = int(t.source().begin.line);
  const toml::node* at = t.get("at");
  const toml::node* color = t.get("color");
  if (!at || !color) r.fail(t, "a probe needs at = [x, y] (pixels from the bottom-left) and color = [r, g, b] or [r, g, b, a]");
  const toml::array* xy = at->as_array();
  if (!xy || xy->size() != 2) r.fail(*at, "at must be [x, y], whole pixels from the bottom-left");
  p.x = uint32_t(r.number(*xy->get(0), "x", 0, 16383)), p.y = uint32_t(r.number(*xy->get(1), "y", 0, 16383));
  const toml::array* c = color->as_array();
  if (!c || c->size() < 3 || c->size() > 4) r.fail(*color, "color must be [r, g, b] or [r, g, b, a], from 0 to 1");
  for (size_t i = 0; i < c->size(); ++i) p.color[int(i)] = float(r.number(*c->get(i), "each element of color", 0, 1));
  p.rgba = c->size() == 4;
  if (!p.rgba) p.color.a = 1.0f;
  if (const toml::node* n = t.get("tolerance")) p.tolerance = float(r.number(*n, "tolerance", 0, 1));
  return p;
}

Visibility readVisibility(const Reader& r, const toml::node& n) {
  std::string s = r.string(n, "visibility");
  for (Visibility v : {Visibility::Visible, Visibility::Hidden, Visibility::AfterDueDate, Visibility::AfterPublished})
    if (s == visibilityName(v)) return v;
  r.fail(n, "visibility '" + s + "' is not one of: visible, hidden, after_due_date, after_published");
}

// compile = "scene.toml" | scene = "scene.toml" | shader_test = "file.shader_test": exactly one.
void readWhatRuns(const Reader& r, const toml::table& t, TestSpec& test) {
  const toml::node* compile = t.get("compile");
  const toml::node* scene = t.get("scene");
  const toml::node* shaderTest = t.get("shader_test");
  if (int(compile != nullptr) + int(scene != nullptr) + int(shaderTest != nullptr) != 1)
    r.fail(t, "test '" + test.name + "' needs exactly one of compile = \"scene.toml\" (compiles and links its shaders), "
                                     "scene = \"scene.toml\" (renders and compares) or shader_test = \"file.shader_test\"");
  if (compile) test.scene = r.existingPath(*compile, "compile", false), test.compare.metric = MetricKind::Compile;
  if (scene) test.scene = r.existingPath(*scene, "scene", false);
  if (shaderTest) test.shaderTest = r.existingPath(*shaderTest, "shader_test", false), test.compare.metric = MetricKind::ShaderTest;
  if (!scene)
    for (const char* key : {"expected", "compare", "tolerance", "alpha", "ppd", "full_credit", "no_credit", "probes"})
      if (const toml::node* n = t.get(key)) r.fail(*n, std::string(key) + " applies to scene tests only (scene = \"...\")");
}

TestSpec readTest(const Reader& r, const toml::table& t, const Assignment& a) {
  r.checkKeys(t, {"name", "points", "compile", "scene", "shader_test", "expected", "compare", "tolerance", "alpha", "ppd",
                  "full_credit", "no_credit", "probes", "depends_on", "visibility", "tags", "limits"},
              "[[tests]]");
  TestSpec test;
  test.line = int(t.source().begin.line);
  test.limits = a.limits;
  const toml::node* name = t.get("name");
  const toml::node* points = t.get("points");
  if (!name || !points) r.fail(t, "each [[tests]] needs name = \"...\" and points = N");
  test.name = r.string(*name, "name");
  if (test.name.empty()) r.fail(*name, "a test's name must not be empty");
  if (a.find(test.name)) r.fail(*name, "there is already a test named '" + test.name + "'");
  test.points = r.number(*points, "points", 0, 1e6);
  readWhatRuns(r, t, test);
  if (const toml::node* n = t.get("probes")) {
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables() || arr->empty()) r.fail(*n, "probes must be written as [[tests.probes]] tables");
    for (const toml::node& e : *arr) test.probes.push_back(readProbe(r, *e.as_table()));
  }
  if (const toml::node* n = t.get("expected")) {
    if (!test.probes.empty()) r.fail(*n, "a test compares with expected = \"image.png\" or with probes, not both");
    test.expectedImage = r.existingPath(*n, "expected", false);
  }
  readComparison(r, t, test);
  if (test.comparesWithReference() && a.referenceDir.empty())
    r.fail(t, "test '" + test.name + "' has nothing to compare with: give expected = \"image.png\", [[tests.probes]], "
                                     "or a reference solution in [assignment] (reference = \"reference\")");
  if (const toml::node* n = t.get("depends_on")) {
    test.dependsOn = r.strings(*n, "depends_on");
    for (const std::string& d : test.dependsOn)
      if (!a.find(d)) r.fail(*n, "depends_on names '" + d + "', which is not a test above this one (dependencies come first)");
  }
  if (const toml::node* n = t.get("visibility")) test.visibility = readVisibility(r, *n);
  if (const toml::node* n = t.get("tags")) test.tags = r.strings(*n, "tags");
  if (const toml::node* n = t.get("limits")) {
    if (!n->is_table()) r.fail(*n, "limits must be a table: [tests.limits]");
    readLimits(r, *n->as_table(), test.limits, "[tests.limits]");
  }
  return test;
}

}  // namespace

Assignment parseAssignment(std::string_view text, const std::string& path) {
  toml::table root = Reader::parse(text, path);
  Reader r(path);
  r.checkKeys(root, {"assignment", "limits", "tests"}, "the assignment file");
  Assignment a;
  a.path = path;
  a.dir = r.dir();
  const toml::table* header = root["assignment"].as_table();
  if (!header) throw AssignmentError(path, 0, 0, "the file has no [assignment] table (name and files)");
  readHeader(r, *header, a);
  if (const toml::node* n = root.get("limits")) {
    if (!n->is_table()) r.fail(*n, "limits must be a table: [limits]");
    readLimits(r, *n->as_table(), a.limits, "[limits]");
  }
  const toml::node* tests = root.get("tests");
  if (!tests) throw AssignmentError(path, 0, 0, "the assignment has no tests; add at least one [[tests]] table");
  const toml::array* arr = tests->as_array();
  if (!arr || !arr->is_array_of_tables()) r.fail(*tests, "tests must be written as [[tests]] tables");
  for (const toml::node& e : *arr) a.tests.push_back(readTest(r, *e.as_table(), a));
  return a;
}

Assignment loadAssignmentFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    if (fs::is_regular_file(fs::path(path) / "assignment.toml", ec)) return loadAssignmentFile((fs::path(path) / "assignment.toml").string());
    throw AssignmentError(path, 0, 0, "is a folder without an assignment.toml");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AssignmentError(path, 0, 0, "cannot read the assignment file (does it exist, and may you read it?)");
  std::stringstream text;
  text << in.rdbuf();
  return parseAssignment(text.str(), path);
}

}  // namespace pipette::grader
