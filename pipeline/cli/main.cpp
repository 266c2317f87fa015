// Entry point of the `pipette` tool: CLI11 parses the command line into one of the commands
// (kCommands, commands.hpp), which then runs. Every mistake on the command line, found by
// CLI11 or by the command (UsageError), becomes one message naming the command, with the
// closest name for a misspelt command or option, and exit status 2.
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/closest_name.hpp"
#include "pipeline/cli/commands.hpp"

namespace {

using namespace pipette::cli;

constexpr const char* kDescription =
    "Pipette runs GLSL vertex and fragment shaders on the CPU: glslang compiles them to SPIR-V,\n"
    "Pipette's interpreter runs them in Pipette's software rasterizer, and the result is an image.\n";

// `pipette --help` lists each command with the first line of its description; the command's
// own --help shows the whole of it.
class Formatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    const std::string& description = sub->get_description();
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_name(), description.substr(0, description.find('\n')), get_column_width());
    return out.str();
  }
};

// "--outptu=x" -> "--outptu"; the candidates are every spelling of the command's options.
std::string suggestOption(const CLI::App& command, std::string typed) {
  typed = typed.substr(0, typed.find('='));
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  return pipette::frontend::closestName(typed, names);
}

std::string didYouMean(const std::string& name) { return name.empty() ? "" : "; did you mean '" + name + "'?"; }

std::vector<std::string> commandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(c->get_name());
  return names;
}

// No command, not one of ours, or an option before it: what the user typed, the closest name,
// the list of commands.
int reportMissingCommand(const CLI::App& app) {
  std::vector<std::string> typed = app.remaining();
  if (typed.empty()) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return 2;
  }
  const std::vector<std::string> names = commandNames(app);
  const std::string& first = typed[0];
  if (first.starts_with("-"))
    std::fprintf(stderr, "pipette: unknown option '%s'%s\n", first.c_str(), didYouMean(suggestOption(app, first)).c_str());
  else
    std::fprintf(stderr, "pipette: unknown command '%s'%s\n", first.c_str(),
                 didYouMean(pipette::frontend::closestName(first, names)).c_str());
  std::string list;
  for (const std::string& name : names) list += " " + name;
  std::fprintf(stderr, "(the commands:%s; `pipette --help` describes them)\n", list.c_str());
  return 2;
}

int reportUsageError(const CLI::App& command, const std::string& message) {
  std::fprintf(stderr, "pipette %s: %s\n(`pipette %s --help` lists the options)\n", command.get_name().c_str(),
               message.c_str(), command.get_name().c_str());
  return 2;
}

// What CLI11 found wrong, in the words the commands' own messages use.
std::string describeParseError(const CLI::App& command, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::vector<std::string> extras = command.remaining();
    const std::string first = extras.empty() ? std::string() : extras[0];
    if (first.starts_with("-")) return "unknown option '" + first + "'" + didYouMean(suggestOption(command, first));
    return "unexpected argument '" + first + "'";
  }
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && what.find(':') != std::string::npos)
    return what.substr(0, what.find(':')) + " needs a value";  // "--size: 1 required TEXT missing"
  return what;
}

const CLI::App* chosenCommand(const CLI::App& app) {
  const std::vector<CLI::App*>& parsed = app.get_subcommands();  // the ones on the line
  return parsed.empty() ? nullptr : parsed[0];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(kDescription, "pipette");
  auto formatter = std::make_shared<Formatter>();
  formatter->label("SUBCOMMAND", "COMMAND");
  app.formatter(formatter);
  app.require_subcommand(1);
  // As in most tools, a repeated option's last value counts (--set and --texture add up).
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::vector<Command> commands;
  for (auto add : kCommands) {
    commands.push_back(add(app));
    commands.back().subcommand->group("Commands");
  }
  app.footer("`pipette COMMAND --help` (or `pipette help COMMAND`) describes a command.");
  // `pipette help [COMMAND]` as `pipette [COMMAND] --help`.
  if (argc >= 2 && std::string(argv[1]) == "help") {
    const CLI::App* topic = nullptr;
    for (const Command& c : commands)
      if (argc >= 3 && c.subcommand->get_name() == argv[2]) topic = c.subcommand;
    std::printf("%s", (topic ? topic->help(app.get_name()) : app.help()).c_str());
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Words before the command, or no command: the tool's own line is wrong.
    const CLI::App* command = chosenCommand(app);
    if (!command || !app.remaining().empty()) return reportMissingCommand(app);
    return reportUsageError(*command, describeParseError(*command, e));
  }
  for (const Command& c : commands) {
    if (!c.subcommand->parsed()) continue;
    try {
      return c.run();
    } catch (const UsageError& e) {
      return reportUsageError(*c.subcommand, e.what());
    }
  }
  return reportMissingCommand(app);
}
