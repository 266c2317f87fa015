// fork + rlimits + a pipe read with a deadline. Each step's answer is a frame: a one-byte tag
// (ok, memory, error), an 8-byte length and the payload. The child leaves with _exit so no
// parent state (buffers, atexit handlers) runs twice. Limits are set per step: the soft
// address-space limit to what the child holds now plus the step's allowance, and the soft
// CPU limit to the CPU time used so far plus the step's seconds (a backstop should the parent
// die; the parent's deadline is what normally stops a step).
#include "pipeline/grader/sandbox.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace pipette::grader {
namespace {

constexpr char kOk = 'k', kMemory = 'm', kError = 'e';
using Clock = std::chrono::steady_clock;

// The child's current address-space size (bytes), from /proc/self/statm's first field.
uint64_t currentAddressSpace() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0;
  statm >> pages;
  return pages * uint64_t(sysconf(_SC_PAGESIZE));
}

void setSoftLimit(int resource, rlim_t value) {
  rlimit r{};
  getrlimit(resource, &r);
  r.rlim_cur = r.rlim_max == RLIM_INFINITY ? value : std::min(value, r.rlim_max);
  setrlimit(resource, &r);
}

void limitStep(const SandboxLimits& limits) {
  setSoftLimit(RLIMIT_AS, rlim_t(currentAddressSpace() + limits.memoryMb * 1024 * 1024));
  rusage used{};
  getrusage(RUSAGE_SELF, &used);
  setSoftLimit(RLIMIT_CPU, rlim_t(used.ru_utime.tv_sec + used.ru_stime.tv_sec + limits.seconds + 2));
}

void writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n, size -= size_t(n);
  }
}

void writeFrame(int fd, char tag, const std::string& payload) {
  uint64_t size = payload.size();
  writeAll(fd, &tag, 1);
  writeAll(fd, reinterpret_cast<const char*>(&size), sizeof size);
  writeAll(fd, payload.data(), payload.size());
}

[[noreturn]] void childMain(int fd, size_t first, size_t count, const std::function<SandboxLimits(size_t)>& limits,
                            const std::function<std::string(size_t)>& work) {
  setSoftLimit(RLIMIT_FSIZE, 0);  // the work writes no files; answers go through the pipe
  for (size_t i = first; i < count; ++i) {
    limitStep(limits(i));
    std::string out;
    char tag = kOk;
    try {
      out = work(i);
    } catch (const std::bad_alloc&) {
      tag = kMemory, out.clear();
    } catch (const std::exception& e) {
      tag = kError, out = e.what();
    }
    setSoftLimit(RLIMIT_AS, RLIM_INFINITY);  // room to write the answer
    writeFrame(fd, tag, out);
  }
  close(fd);
  _exit(0);
}

// Reads into `buffer` until it holds a whole frame, the pipe closes, or the deadline passes.
enum class Read { Frame, Closed, Late };
Read readFrame(int fd, Clock::time_point deadline, std::string& buffer) {
  char chunk[65536];
  for (;;) {
    if (buffer.size() >= 9) {
      uint64_t size;
      std::memcpy(&size, buffer.data() + 1, sizeof size);
      if (buffer.size() >= 9 + size) return Read::Frame;
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Read::Late;
    pollfd p{fd, POLLIN, 0};
    int ready = poll(&p, 1, int(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return Read::Late;
    ssize_t n = read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Read::Closed;
    buffer.append(chunk, size_t(n));
  }
}

std::string seconds(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// The answer in a whole frame at the front of `buffer`, which it leaves after it.
SandboxOutcome takeFrame(std::string& buffer, const SandboxLimits& limits) {
  uint64_t size;
  std::memcpy(&size, buffer.data() + 1, sizeof size);
  char tag = buffer[0];
  std::string payload = buffer.substr(9, size);
  buffer.erase(0, 9 + size);
  if (tag == kMemory) return {SandboxOutcome::Kind::OutOfMemory, "", "needed more memory than the limit of " + std::to_string(limits.memoryMb) + " MB"};
  if (tag == kError) return {SandboxOutcome::Kind::Crashed, "", payload};
  return {SandboxOutcome::Kind::Finished, std::move(payload), ""};
}

SandboxOutcome childDied(int status, const SandboxLimits& limits) {
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    return {SandboxOutcome::Kind::TimedOut, "", "used more CPU time than the limit of " + seconds(limits.seconds)};
  if (WIFSIGNALED(status)) return {SandboxOutcome::Kind::Crashed, "", std::string("stopped by signal ") + strsignal(WTERMSIG(status))};
  return {SandboxOutcome::Kind::Crashed, "", "ended without an answer"};
}

}  // namespace

std::vector<SandboxOutcome> runSandboxedSteps(size_t first, size_t count, const std::function<SandboxLimits(size_t)>& limits,
                                              const std::function<std::string(size_t)>& work) {
  std::vector<SandboxOutcome> out;
  if (first >= count) return out;
  int fds[2];
  if (pipe(fds) != 0) return {{SandboxOutcome::Kind::Crashed, "", std::string("cannot create a pipe: ") + std::strerror(errno)}};
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) return {{SandboxOutcome::Kind::Crashed, "", std::string("cannot fork: ") + std::strerror(errno)}};
  if (pid == 0) {
    close(fds[0]);
    childMain(fds[1], first, count, limits, work);
  }
  close(fds[1]);
  std::string buffer;
  Read last = Read::Frame;
  for (size_t i = first; i < count && last == Read::Frame; ++i) {
    SandboxLimits l = limits(i);
    auto deadline = std::chrono::time_point_cast<Clock::duration>(Clock::now() + std::chrono::duration<double>(l.seconds));
    last = readFrame(fds[0], deadline, buffer);
    if (last == Read::Frame) out.push_back(takeFrame(buffer, l));
    else if (last == Read::Late) out.push_back({SandboxOutcome::Kind::TimedOut, "", "ran longer than the wall-time limit of " + seconds(l.seconds)});
  }
  close(fds[0]);
  if (last == Read::Late) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (last == Read::Closed) out.push_back(childDied(status, limits(first + out.size())));
  return out;
}

SandboxOutcome runSandboxed(const SandboxLimits& limits, const std::function<std::string()>& work) {
  return runSandboxedSteps(0, 1, [&](size_t) { return limits; }, [&](size_t) { return work(); }).front();
}

}  // namespace pipette::grader
