// Containment for the tests of a submission: the work runs in a forked child process, each
// step (one test) under its own limits (address space, CPU time, no file writes), while the
// parent waits at most the step's wall time, then kills the child. Whatever the student's code
// does — loop, allocate, crash the interpreter — the parent gets back either the step's answer
// or a message saying which limit was hit. The child inherits the parent's memory (the
// reference renders) copy-on-write; one child runs every step until one of them is stopped,
// because a fork of the grader costs tens of milliseconds in page copies.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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

// Runs work(i) for i = first .. count - 1 in one child, each under limits(i), and returns
// their outcomes in order. It stops after the first step that ran out of time or crashed
// the child (that step's outcome says so); the caller starts again after it. A step that ran
// out of memory is reported and the next one runs in the same child.
std::vector<SandboxOutcome> runSandboxedSteps(size_t first, size_t count, const std::function<SandboxLimits(size_t)>& limits,
                                              const std::function<std::string(size_t)>& work);

}  // namespace pipette::grader
