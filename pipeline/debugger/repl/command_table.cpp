// The REPL's commands (gdb's names and short forms, plus the shader debugger's own: back,
// history, lane, info quad and the diagnoses) and how a typed word resolves to one.
#include "pipeline/debugger/repl/command_table.hpp"

#include <vector>

#include "frontend/closest_name.hpp"

namespace pipette::debugger::repl {

namespace {

constexpr CommandSpec kCommands[] = {
    {CommandId::Break, "break", "b br", "break [FILE:]LINE [if EXPR]",
     "stop at LINE (of FILE), or only when EXPR is true there", false},
    {CommandId::Delete, "delete", "d", "delete [N...]", "delete breakpoints N, or all of them", false},
    {CommandId::Step, "step", "s", "step", "run to the next line, into a function called", true},
    {CommandId::Next, "next", "n", "next", "run to the next line, over a function called", true},
    {CommandId::Finish, "finish", "fin", "finish", "run until the current function returns", true},
    {CommandId::Continue, "continue", "c cont", "continue", "run to the next breakpoint, or to the end", true},
    {CommandId::Back, "back", "reverse-step rs", "back", "step backwards to the line before, into calls", true},
    {CommandId::ReverseNext, "reverse-next", "rn", "reverse-next", "step backwards over a function called", true},
    {CommandId::ReverseFinish, "reverse-finish", "", "reverse-finish",
     "go back to where the current function was called", true},
    {CommandId::ReverseContinue, "reverse-continue", "rc", "reverse-continue",
     "run backwards to the previous breakpoint, or to the start", true},
    {CommandId::Run, "run", "r start", "run", "go back to the start of the shader", false},
    {CommandId::Print, "print", "p inspect", "print EXPR",
     "the value of a GLSL expression here: n, light.position, v.xy, dot(n, l)", false},
    {CommandId::Info, "info", "i", "info TOPIC", "locals, inputs, uniforms, outputs, quad, nan ... ('help info')",
     false},
    {CommandId::Backtrace, "backtrace", "bt where", "backtrace", "the calls that led here", false},
    {CommandId::List, "list", "l", "list [LINE|-]", "source around the current line (or LINE); again for more", false},
    {CommandId::History, "history", "hist", "history VAR", "every value VAR took, with its line", false},
    {CommandId::Lane, "lane", "", "lane [N]", "debug lane N (0-3) of the 2x2 quad instead; no N: which one", false},
    {CommandId::Help, "help", "h ?", "help [COMMAND]", "the commands, or one command", false},
    {CommandId::Quit, "quit", "q exit", "quit", "leave the debugger (so does Ctrl-D)", false},
};

constexpr InfoSpec kInfoTopics[] = {
    {InfoTopic::Locals, "locals", "l", "the local variables in scope, with their values"},
    {InfoTopic::Inputs, "inputs", "in args", "the shader's inputs (in, varying, gl_FragCoord ...)"},
    {InfoTopic::Uniforms, "uniforms", "u", "the uniforms and samplers"},
    {InfoTopic::Outputs, "outputs", "out", "the shader's outputs, as they are now"},
    {InfoTopic::Breakpoints, "breakpoints", "b break", "the breakpoints"},
    {InfoTopic::Quad, "quad", "q", "the 2x2 quad's four lanes: where each is, helpers, discards"},
    {InfoTopic::Fragments, "fragments", "f", "every fragment that reached the pixel, in draw order"},
    {InfoTopic::Nan, "nan", "inf", "where the first NaN or infinity was made, and from what"},
    {InfoTopic::Unset, "unset", "uninitialized", "reads of variables before anything was written to them"},
    {InfoTopic::Counts, "counts", "lines", "how many times each line ran"},
    {InfoTopic::Divergence, "divergence", "div", "where the quad's lanes took different branches"},
    {InfoTopic::Diagnoses, "diagnoses", "all diag", "nan, unset and divergence together"},
};

bool hasAlias(std::string_view aliases, std::string_view word) {
  while (!aliases.empty()) {
    size_t space = aliases.find(' ');
    if (aliases.substr(0, space) == word) return true;
    if (space == std::string_view::npos) break;
    aliases.remove_prefix(space + 1);
  }
  return false;
}

// closestName accepts about a third of the word's length in edits; command words are short,
// and a swapped pair ("stpe") costs two, so a short word may be two edits away.
std::string closestCommand(std::string_view word, const std::vector<std::string>& names) {
  std::string closest = frontend::closestName(word, names);
  if (!closest.empty() || word.size() < 3) return closest;
  size_t best = 3;
  for (const std::string& n : names)
    if (size_t d = frontend::editDistance(word, n); d < best) best = d, closest = n;
  return closest;
}

// Exact name or short form first; then a unique prefix of a name; else a message.
template <class Spec>
Lookup<Spec> lookup(std::span<const Spec> table, std::string_view word, std::string_view what,
                    std::string_view listedBy) {
  Lookup<Spec> result;
  for (const Spec& s : table)
    if (s.name == word || hasAlias(s.aliases, word)) {
      result.spec = &s;
      return result;
    }
  std::vector<const Spec*> prefixed;
  for (const Spec& s : table)
    if (s.name.starts_with(word)) prefixed.push_back(&s);
  if (prefixed.size() == 1 && !word.empty()) {
    result.spec = prefixed.front();
    return result;
  }
  if (prefixed.size() > 1) {
    result.error = "ambiguous " + std::string(what) + " '" + std::string(word) + "': ";
    for (size_t i = 0; i < prefixed.size(); ++i) result.error += (i ? ", " : "") + std::string(prefixed[i]->name);
    return result;
  }
  std::vector<std::string> names;
  for (const Spec& s : table) names.emplace_back(s.name);
  std::string closest = closestCommand(word, names);
  result.error = "unknown " + std::string(what) + " '" + std::string(word) + "'";
  if (!closest.empty()) result.error += "; did you mean '" + closest + "'?";
  result.error += " (" + std::string(listedBy) + ")";
  return result;
}

}  // namespace

std::span<const CommandSpec> commandTable() { return kCommands; }
std::span<const InfoSpec> infoTable() { return kInfoTopics; }

Lookup<CommandSpec> lookupCommand(std::string_view word) {
  return lookup<CommandSpec>(kCommands, word, "command", "'help' lists the commands");
}

Lookup<InfoSpec> lookupInfoTopic(std::string_view word) {
  return lookup<InfoSpec>(kInfoTopics, word, "info topic", "'help info' lists them");
}

}  // namespace pipette::debugger::repl
