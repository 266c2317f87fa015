// `help`: every command with its short forms and one line on what it does, `help info` the
// topics of info, `help COMMAND` one command; printed from the command table, so the help and
// the parser cannot disagree.
#include <cstdio>

#include "pipeline/debugger/repl/repl.hpp"

namespace pipette::debugger::repl {

namespace {

std::string row(std::string_view usage, std::string_view aliases, std::string_view help) {
  std::string left(usage);
  if (!aliases.empty()) {
    std::string shortForms(aliases);
    for (char& c : shortForms)
      if (c == ' ') c = ',';
    left += " (" + shortForms + ")";
  }
  char line[256];
  std::snprintf(line, sizeof line, "  %-36s %.*s\n", left.c_str(), int(help.size()), help.data());
  return line;
}

}  // namespace

void Repl::help(std::string_view topic) {
  if (topic == "info" || topic == "i") {
    out_ << "info TOPIC shows (a unique start of the word is enough):\n";
    for (const InfoSpec& s : infoTable()) out_ << row(std::string("info ") + std::string(s.name), s.aliases, s.help);
    return;
  }
  if (!topic.empty()) {
    Lookup<CommandSpec> found = lookupCommand(topic);
    if (!found.spec) return fail(found.error);
    out_ << row(found.spec->usage, found.spec->aliases, found.spec->help);
    if (found.spec->id == CommandId::Print)
      out_ << "  variables, members, swizzles, array elements, GLSL operators and built-in functions:\n"
              "  print n.xyz, print lights[1].color, print dot(n, l), print max(x, 0.0); t@19 names\n"
              "  a t hidden by an inner t (the one declared on line 19)\n";
    if (found.spec->id == CommandId::Break)
      out_ << "  break 14, break phong.frag:14, break 14 if i == 3 (EXPR in GLSL, checked each time\n"
              "  the run passes the line); a line without code moves to the next line that has some\n";
    return;
  }
  out_ << "The run of this invocation is recorded, so every command is exact, backwards too.\n";
  for (const CommandSpec& s : commandTable()) out_ << row(s.usage, s.aliases, s.help);
  out_ << "An empty line repeats the last step, next, continue... (at the terminal, as in gdb).\n"
          "A unique start of a command is enough (fin, cont). 'help info' lists the info topics;\n"
          "'help COMMAND' tells more about one.\n";
}

}  // namespace pipette::debugger::repl
