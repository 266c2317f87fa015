// The REPL's commands as a student types them, after gdb: each command's name, its short
// forms, what it takes and its line of help, and how a typed word resolves to a command
// (an exact name or short form, else a unique prefix, as gdb resolves `fin` to `finish`).
#pragma once
#include <span>
#include <string>
#include <string_view>

namespace pipette::debugger::repl {

enum class CommandId {
  Break, Delete, Step, Next, Finish, Continue, Back, ReverseNext, ReverseFinish, ReverseContinue,
  Run, Print, Info, Backtrace, List, History, Lane, Help, Quit,
};

struct CommandSpec {
  CommandId id;
  std::string_view name;     // "step"
  std::string_view aliases;  // short forms, space-separated: "s"
  std::string_view usage;    // "step" or "break [FILE:]LINE [if EXPR]"
  std::string_view help;     // one line
  bool moves = false;        // moves through the run: an empty line repeats it, as in gdb
};

// `info` takes a topic: `info locals`, `info quad`, `info nan`...
enum class InfoTopic { Locals, Inputs, Uniforms, Outputs, Breakpoints, Quad, Fragments, Nan, Unset, Counts,
                       Divergence, Diagnoses };

struct InfoSpec {
  InfoTopic topic;
  std::string_view name, aliases, help;
};

std::span<const CommandSpec> commandTable();
std::span<const InfoSpec> infoTable();

// A word looked up in a table: the entry, or an error a student can act on
// ("unknown command 'stpe'; did you mean 'step'? ('help' lists the commands)",
// "ambiguous command 're': reverse-continue, reverse-finish, ...").
template <class Spec>
struct Lookup {
  const Spec* spec = nullptr;
  std::string error;
};
Lookup<CommandSpec> lookupCommand(std::string_view word);
Lookup<InfoSpec> lookupInfoTopic(std::string_view word);

}  // namespace pipette::debugger::repl
