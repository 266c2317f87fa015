// break, delete and info breakpoints: where each breakpoint bound (gdb moves one from a line
// without code to the next line with some), its condition, and how often the run passes it.
#include "pipeline/debugger/repl/repl.hpp"

namespace pipette::debugger::repl {

namespace {

std::string describe(const Breakpoint& b, const std::string& path) {
  std::string out = "Breakpoint " + std::to_string(b.id) + " at " + path + ":" + std::to_string(b.line);
  if (!b.condition.empty()) out += " if " + b.condition;
  out += b.hits == 0 ? " (the run never reaches it)" : b.hits == 1 ? " (the run passes it once)"
                                                                    : " (the run passes it " + std::to_string(b.hits) + " times)";
  return out;
}

}  // namespace

std::string Repl::pathOf(uint32_t file) const {
  const std::vector<std::string>& files = session_.capture().module().sourceFiles;
  return file < files.size() ? files[file] : "?";
}

void Repl::addBreakpoint(std::string_view argument) {
  BreakpointParse parsed = parseBreakpoint(argument);
  if (!parsed.request) return fail(parsed.error);
  std::string where;
  if (parsed.request->line == 0) {  // `break` alone: the current line
    Location at = session_.location();
    if (at.atEnd) return fail("break: the invocation has ended, so there is no current line; give one, like 'break 14'");
    where = at.path + ":" + std::to_string(at.line);
  } else {
    where = (parsed.request->file.empty() ? "" : parsed.request->file + ":") + std::to_string(parsed.request->line);
  }
  Breakpoint b = session_.addBreakpoint(where, parsed.request->condition);
  if (!b.bound) {
    session_.deleteBreakpoint(b.id);
    return fail("no breakpoint set: " + (b.message.empty() ? "line " + where + " has no code at or after it" : b.message));
  }
  out_ << describe(b, pathOf(b.file)) << "\n";
  if (!b.message.empty()) out_ << "  " << b.message << "\n";
}

void Repl::deleteBreakpoints(std::string_view argument) {
  std::string error;
  std::optional<std::vector<uint32_t>> ids = parseNumbers(argument, error);
  if (!ids) return fail("delete takes breakpoint numbers (or nothing, for all of them): " + error);
  if (ids->empty()) {
    size_t n = session_.breakpoints().size();
    session_.deleteAllBreakpoints();
    out_ << (n == 0 ? "there were no breakpoints\n" : "deleted all breakpoints\n");
    return;
  }
  for (uint32_t id : *ids)
    if (!session_.deleteBreakpoint(id)) fail("no breakpoint " + std::to_string(id) + " ('info breakpoints' lists them)");
}

void Repl::listBreakpoints() {
  if (session_.breakpoints().empty()) {
    out_ << "no breakpoints; 'break LINE' sets one\n";
    return;
  }
  for (const Breakpoint& b : session_.breakpoints()) out_ << describe(b, pathOf(b.file)) << "\n";
}

}  // namespace pipette::debugger::repl
