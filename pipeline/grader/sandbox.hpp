// Containment for one test: the work runs in a forked child process under the test's limits
// (address space, CPU time, no file writes) while the parent waits at most the wall-time
// limit, then kills it. Whatever the student's code does — loop, allocate, crash the
// interpreter — the parent gets back either the child's answer or a message saying which
// limit was hit. The child inherits the parent's memory (the reference renders) copy-on-write.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

namespace pipette::grader {

struct SandboxLimits {
  double seconds = 10.0;
  uint64_t memoryMb = 1024;  // address space the child may add to what it inherits
};

struct SandboxOutcome {
  enum class Kind { Finished, TimedOut, OutOfMemory, Crashed } kind = Kind::Finished;
  std::string payload;  // what the child's work returned (Finished)
  std::string message;  // for the other kinds: which limit, or which signal
};

// Runs `work` in a child. Its return value travels back through a pipe. A std::bad_alloc in
// the child is reported as OutOfMemory; any other exception as Crashed with its what().
SandboxOutcome runSandboxed(const SandboxLimits& limits, const std::function<std::string()>& work);

}  // namespace pipette::grader
