// The REPL's loop and its dispatch: one typed line to one handler. The handlers live by
// concern in repl_motion.cpp, repl_breakpoints.cpp, repl_inspect.cpp and help.cpp.
#include "pipeline/debugger/repl/repl.hpp"

#include "pipeline/debugger/repl/pixel_report.hpp"

namespace pipette::debugger::repl {

constexpr std::string_view kPrompt = "(pipette) ";

int Repl::run(LineReader& reader) {
  out_ << describeInvocation(session_.capture());
  if (reader.interactive()) out_ << "Type 'help' for the commands, 'quit' or Ctrl-D to leave.\n";
  showLocation(true);
  out_.flush();
  while (std::optional<std::string> line = reader.readLine(kPrompt)) {
    if (!execute(*line, reader.interactive())) break;
    out_.flush();
  }
  if (reader.interactive()) out_ << "\n";  // after Ctrl-D the shell's prompt starts on a line of its own
  out_.flush();
  return failed_ && !reader.interactive() ? 1 : 0;
}

bool Repl::execute(std::string_view text, bool interactive) {
  ParsedLine line = parseLine(text);
  if (line.empty) {
    if (!interactive || lastMove_.empty()) return true;
    line = parseLine(lastMove_);  // gdb: an empty line repeats the last step
  } else if (line.command && line.command->moves) {
    lastMove_ = std::string(trim(text));
  }
  if (!line.command) {
    if (!line.error.empty()) fail(line.error);
    return true;
  }
  return dispatch(line);
}

bool Repl::dispatch(const ParsedLine& line) {
  const std::string& arg = line.argument;
  CommandId id = line.command->id;
  if (id != CommandId::List) listGoesOn_ = false;
  switch (id) {
    case CommandId::Step:
    case CommandId::Next:
    case CommandId::Finish:
    case CommandId::Continue:
    case CommandId::Back:
    case CommandId::ReverseNext:
    case CommandId::ReverseFinish:
    case CommandId::ReverseContinue:
      if (!arg.empty()) return fail(std::string(line.command->name) + " takes nothing after it"), true;
      move(id);
      return true;
    case CommandId::Run: restart(); return true;
    case CommandId::Break: addBreakpoint(arg); return true;
    case CommandId::Delete: deleteBreakpoints(arg); return true;
    case CommandId::Print: print(arg); return true;
    case CommandId::Info: info(arg); return true;
    case CommandId::Backtrace: backtrace(); return true;
    case CommandId::List: list(arg); return true;
    case CommandId::History: history(arg); return true;
    case CommandId::Lane: lane(arg); return true;
    case CommandId::Help: help(arg); return true;
    case CommandId::Quit: return false;
  }
  return true;
}

std::vector<std::string> Repl::completions(std::string_view before) const {
  std::vector<std::string> out;
  before = trim(before);
  if (before.empty()) {
    for (const CommandSpec& s : commandTable()) out.emplace_back(s.name);
    return out;
  }
  ParsedLine line = parseLine(before);
  if (!line.command) return out;
  if (line.command->id == CommandId::Info && line.argument.empty()) {
    for (const InfoSpec& s : infoTable()) out.emplace_back(s.name);
  } else if (line.command->id == CommandId::Print || line.command->id == CommandId::History ||
             line.command->id == CommandId::Break) {
    for (ScopeKind kind : {ScopeKind::Locals, ScopeKind::Inputs, ScopeKind::Uniforms, ScopeKind::Outputs})
      for (const NamedValue& v : session_.scope(kind)) out.push_back(v.name);
  } else if (line.command->id == CommandId::Help) {
    for (const CommandSpec& s : commandTable()) out.emplace_back(s.name);
  }
  return out;
}

void Repl::fail(const std::string& message) {
  out_ << message << "\n";
  failed_ = true;
}

}  // namespace pipette::debugger::repl
