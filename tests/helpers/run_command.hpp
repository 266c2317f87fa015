// Test helper shared by every tree that starts a program (the CLI tests, the Mesa corpus): runs a shell command and collects its exit
// status and output.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pipette::test {

struct CommandRun {
  int status = -1;
  std::string out;  // what the command wrote to stdout (redirect stderr into it as needed)
};

inline CommandRun runCommand(const std::string& command) {
  CommandRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace pipette::test
