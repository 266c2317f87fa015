// Looking at the run where it stands: print, info (scopes, breakpoints, the quad, the
// fragments, the diagnoses, line counts), backtrace, list, history and lane. Values are shown
// as GLSL writes them, each with its type, as a student declared it.
#include <algorithm>
#include <cstdio>
#include <set>

#include "interpreter/debug/glsl_value.hpp"
#include "pipeline/debugger/repl/pixel_report.hpp"
#include "pipeline/debugger/repl/repl.hpp"

namespace pipette::debugger::repl {

namespace dbg = pipette::interp::debug;

namespace {

// "phong.frag" of "shaders/examples/phong.frag": short enough for a table.
std::string fileName(const std::string& path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

void Repl::print(std::string_view expression) {
  if (expression.empty()) return fail("print takes a GLSL expression, like: print n, print dot(n, l), print light.color.rgb");
  dbg::Evaluation e = session_.evaluate(expression);
  if (!e.ok) return fail(e.error);
  out_ << expression << " = " << dbg::formatValue(e.value) << "\n";
}

void Repl::info(std::string_view topic) {
  if (topic.empty()) return fail("info takes a topic: locals, inputs, uniforms, outputs, breakpoints, quad, fragments, nan, "
                                 "unset, counts, divergence, diagnoses");
  Lookup<InfoSpec> found = lookupInfoTopic(topic);
  if (!found.spec) return fail(found.error);
  switch (found.spec->topic) {
    case InfoTopic::Locals: return showScope(ScopeKind::Locals, "no local variables here");
    case InfoTopic::Inputs: return showScope(ScopeKind::Inputs, "the shader has no inputs");
    case InfoTopic::Uniforms: return showScope(ScopeKind::Uniforms, "the shader has no uniforms");
    case InfoTopic::Outputs: return showScope(ScopeKind::Outputs, "the shader has no outputs");
    case InfoTopic::Breakpoints: return listBreakpoints();
    case InfoTopic::Quad: return showQuad();
    case InfoTopic::Fragments:
      if (session_.capture().stage == Stage::Vertex) return fail("info fragments is for a pixel (--pixel X,Y)");
      out_ << describeFragments(session_.capture());
      return;
    case InfoTopic::Nan: return showDiagnoses(session_.nanDiagnoses(), "no NaN or infinity was made in this run");
    case InfoTopic::Unset: return showDiagnoses(session_.unsetReadDiagnoses(), "every variable read had been written first");
    case InfoTopic::Counts: return showLineCounts();
    case InfoTopic::Divergence:
      return showDiagnoses(session_.divergenceDiagnoses(), "the quad's lanes took the same branches throughout");
    case InfoTopic::Diagnoses: return showDiagnoses(session_.diagnoses(), "nothing to report: no NaN or infinity, no read "
                                                                          "of an unset variable, no divergence");
  }
}

void Repl::showScope(ScopeKind kind, std::string_view empty) {
  std::vector<NamedValue> values = session_.scope(kind);
  if (values.empty()) {
    out_ << empty << "\n";
    return;
  }
  for (const NamedValue& v : values) {
    out_ << v.value.type.name << " " << v.name << " = ";
    out_ << (v.defined ? dbg::formatValue(v.value, 16) : std::string("<not written yet>"));
    if (v.shadowed) out_ << "    (hidden here by an inner " << v.name.substr(0, v.name.find('@')) << ")";
    out_ << "\n";
  }
  if (kind == ScopeKind::Outputs && session_.atEnd() && session_.capture().stage == Stage::Fragment) {
    const Written& w = session_.capture().written;
    if (w.kind == Written::Kind::Color) out_ << "the renderer wrote " << formatColor(w.color) << "\n";
  }
}

void Repl::backtrace() {
  if (session_.atEnd()) return fail("the invocation has ended: no calls are active ('back' steps into the last line)");
  for (const FrameInfo& f : session_.backtrace())
    out_ << "#" << f.level << "  " << f.function << "() at " << f.path << ":" << f.line << "\n";
}

void Repl::list(std::string_view argument) {
  Location at = session_.location();
  uint32_t file = at.atEnd ? listFile_ : at.file;
  std::vector<std::string> lines = session_.sourceLines(file);
  uint32_t n = uint32_t(lines.size());
  if (argument == "-") {
    if (!listGoesOn_) listWindow_.centre(at.atEnd ? 1 : at.line, n);
    listWindow_.backward();
  } else if (!argument.empty()) {
    std::string error;
    std::optional<std::vector<uint32_t>> line = parseNumbers(argument, error);
    if (!line || line->size() != 1 || line->front() == 0)
      return fail("list takes a line number, or '-' for the lines before (got '" + std::string(argument) + "')");
    if (line->front() > n) return fail("line " + std::to_string(line->front()) + " is past the end of " + pathOf(file) +
                                       " (" + std::to_string(n) + " lines)");
    listWindow_.centre(line->front(), n);
  } else if (listGoesOn_) {
    listWindow_.forward(n);
  } else {
    listWindow_.centre(at.atEnd ? 1 : at.line, n);
  }
  listGoesOn_ = true;
  listFile_ = file;
  if (listWindow_.empty()) return fail(argument == "-" ? "already at the start of " + pathOf(file)
                                                       : "no more lines: " + pathOf(file) + " has " + std::to_string(n));
  std::set<uint32_t> breakpointLines;
  for (const Breakpoint& b : session_.breakpoints())
    if (b.bound && b.file == file) breakpointLines.insert(b.line);
  out_ << formatListing(lines, listWindow_.first(), listWindow_.last(), at.atEnd ? 0 : at.line, breakpointLines);
}

void Repl::history(std::string_view name) {
  if (name.empty()) return fail("history takes a variable's name, like: history sum");
  std::string error;
  std::vector<HistoryItem> items = session_.history(name, &error);
  if (!error.empty()) return fail(error);
  if (items.empty()) {
    out_ << name << " was never written in this run\n";
    return;
  }
  out_ << name << " took " << items.size() << (items.size() == 1 ? " value" : " values")
     << (session_.step() > items.front().step ? " (=> the one it holds here):\n" : ":\n");
  // The latest change made before the current step: the value the variable holds here.
  uint32_t here = session_.step();
  size_t latest = items.size();
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].step < here) latest = i;
  int width = int(std::to_string(items.size()).size());
  for (size_t i = 0; i < items.size(); ++i) {
    const HistoryItem& h = items[i];
    std::string where = fileName(h.path) + ":" + std::to_string(h.line);
    char number[32];
    std::snprintf(number, sizeof number, "%*zu  ", width, i + 1);
    out_ << (i == latest ? "=> " : "   ") << number << where << "  " << name << " = " << dbg::formatValue(h.value, 16);
    if (!h.part.empty()) out_ << "    (" << name << h.part << " written)";
    out_ << "\n";
  }
}

void Repl::lane(std::string_view argument) {
  uint32_t count = session_.laneCount();
  if (argument.empty()) {
    out_ << "following lane " << session_.lane() << " of " << count
         << (count == 4 ? " (the 2x2 quad's lanes are 0 1 / 2 3; 'info quad' shows them)\n" : "\n");
    return;
  }
  std::string error;
  std::optional<std::vector<uint32_t>> n = parseNumbers(argument, error);
  if (!n || n->size() != 1 || n->front() >= count)
    return fail(count == 1 ? "a vertex has one lane: there is no quad to switch in"
                           : "lane takes a number from 0 to " + std::to_string(count - 1) + " (got '" + std::string(argument) + "')");
  if (!session_.selectLane(n->front(), &error)) return fail(error);
  out_ << "now following lane " << n->front() << "\n";
  showLocation(true);
}

void Repl::showQuad() {
  if (session_.laneCount() == 1) return fail("info quad is for a fragment: a vertex runs alone");
  out_ << "the 2x2 quad (lanes 0 1 / 2 3), at this moment:\n";
  out_ << "   lane  gl_FragCoord.xy          where\n";
  for (const QuadLaneInfo& q : session_.quad()) {
    char coord[64];
    std::snprintf(coord, sizeof coord, "vec2(%g, %g)", q.fragCoord.x, q.fragCoord.y);
    std::string notes;
    if (q.current) notes += ", the lane you follow";
    if (q.helper) notes += ", helper (outside the triangle: runs only for derivatives)";
    if (q.discarded) notes += ", discarded";
    if (q.notRun) notes += ", not run";
    else if (q.together && !q.current) notes += ", running with you";
    char row[160];
    std::snprintf(row, sizeof row, "%s%4u  %-23s  %s", q.current ? "=> " : "   ", q.index, coord,
                  fileName(q.location).c_str());
    out_ << row << notes << "\n";
  }
}

void Repl::showDiagnoses(const std::vector<std::string>& lines, std::string_view none) {
  if (lines.empty()) out_ << none << "\n";
  for (const std::string& l : lines) out_ << l << "\n";
}

void Repl::showLineCounts() {
  std::vector<dbg::LineCount> counts = session_.lineCounts();
  if (counts.empty()) return fail("no line ran (the run has no line information)");
  out_ << "times each line ran in this invocation:\n";
  for (const dbg::LineCount& c : counts) {
    std::vector<std::string> lines = session_.sourceLines(c.file);
    std::string text = c.line >= 1 && c.line <= lines.size() ? lines[c.line - 1] : "";
    char head[64];
    std::snprintf(head, sizeof head, "%8u x  ", c.count);
    out_ << head << formatSourceLine(c.line, text, false, false, 3).substr(3);
  }
}

}  // namespace pipette::debugger::repl
