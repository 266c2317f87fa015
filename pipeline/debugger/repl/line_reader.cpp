// The two line readers: libedit's readline() on a terminal (arrow keys, Ctrl-R, history of
// the lines typed this session, Tab completing commands, info topics and variable names),
// std::getline on a script or a pipe.
#include "pipeline/debugger/repl/line_reader.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

// libedit's readline-compatible interface (Debian's libedit-dev).
#include <editline/readline.h>

namespace pipette::debugger::repl {

namespace {

// readline's completion hooks are plain C functions: they reach the completer through here
// (there is one terminal, so one TerminalReader at a time).
Completer* activeCompleter = nullptr;
std::vector<std::string> candidates;

char* nextCandidate(const char*, int state) {
  static size_t next = 0;
  if (state == 0) next = 0;
  return next < candidates.size() ? strdup(candidates[next++].c_str()) : nullptr;
}

char** complete(const char* word, int start, int) {
  rl_attempted_completion_over = 1;  // never fall back to completing file names
  if (!activeCompleter) return nullptr;
  candidates.clear();
  for (std::string& c : (*activeCompleter)(std::string_view(rl_line_buffer, size_t(start)), word))
    if (c.starts_with(word)) candidates.push_back(std::move(c));
  return candidates.empty() ? nullptr : rl_completion_matches(word, nextCandidate);
}

class TerminalReader : public LineReader {
 public:
  explicit TerminalReader(Completer c) : completer_(std::move(c)) {
    using_history();
    activeCompleter = &completer_;
    rl_attempted_completion_function = complete;
  }
  ~TerminalReader() override { activeCompleter = nullptr; }
  std::optional<std::string> readLine(std::string_view prompt) override {
    std::string p(prompt);
    char* line = readline(p.c_str());
    if (!line) return std::nullopt;  // Ctrl-D
    std::string text(line);
    std::free(line);
    // Remember what was typed, but not empty lines (which repeat the last step) nor a line
    // equal to the one before, so that Up walks through distinct commands.
    if (text.find_first_not_of(" \t") != std::string::npos) {
      HIST_ENTRY* last = history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
      if (!last || text != last->line) add_history(text.c_str());
    }
    return text;
  }
  bool interactive() const override { return true; }

 private:
  Completer completer_;
};

class StreamReader : public LineReader {
 public:
  explicit StreamReader(std::istream& in) : in_(in) {}
  std::optional<std::string> readLine(std::string_view) override {
    std::string line;
    if (!std::getline(in_, line)) return std::nullopt;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a script saved on Windows
    return line;
  }
  bool interactive() const override { return false; }

 private:
  std::istream& in_;
};

}  // namespace

std::unique_ptr<LineReader> makeTerminalReader(Completer complete) {
  return std::make_unique<TerminalReader>(std::move(complete));
}
std::unique_ptr<LineReader> makeStreamReader(std::istream& in) { return std::make_unique<StreamReader>(in); }

}  // namespace pipette::debugger::repl
