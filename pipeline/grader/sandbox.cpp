// fork + rlimits + a pipe read with a deadline. The child writes a one-byte tag (ok, memory,
// error) and the payload, then leaves with _exit so no parent state (buffers, atexit
// handlers) runs twice.
#include "pipeline/grader/sandbox.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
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

// The child's current address-space size (bytes), from /proc/self/statm's first field.
uint64_t currentAddressSpace() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0;
  statm >> pages;
  return pages * uint64_t(sysconf(_SC_PAGESIZE));
}

void writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n, size -= size_t(n);
  }
}

[[noreturn]] void childMain(int fd, const SandboxLimits& limits, const std::function<std::string()>& work) {
  rlimit as{};
  as.rlim_cur = as.rlim_max = rlim_t(currentAddressSpace() + limits.memoryMb * 1024 * 1024);
  setrlimit(RLIMIT_AS, &as);
  rlimit cpu{};  // a backstop should the parent die: CPU seconds a little past the wall limit
  cpu.rlim_cur = cpu.rlim_max = rlim_t(limits.seconds + 2);
  setrlimit(RLIMIT_CPU, &cpu);
  rlimit fsize{};  // the work writes no files; results go through the pipe
  setrlimit(RLIMIT_FSIZE, &fsize);
  std::string out;
  char tag = kOk;
  try {
    out = work();
  } catch (const std::bad_alloc&) {
    tag = kMemory;
  } catch (const std::exception& e) {
    tag = kError, out = e.what();
  }
  writeAll(fd, &tag, 1);
  writeAll(fd, out.data(), out.size());
  close(fd);
  _exit(0);
}

// Reads until end of file or the deadline; false on the deadline.
bool readUntil(int fd, std::chrono::steady_clock::time_point deadline, std::string& out) {
  char buf[65536];
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    int ready = poll(&p, 1, int(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return false;
    ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    out.append(buf, size_t(n));
  }
}

std::string limitText(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g s", seconds);
  return buf;
}

}  // namespace

SandboxOutcome runSandboxed(const SandboxLimits& limits, const std::function<std::string()>& work) {
  int fds[2];
  if (pipe(fds) != 0) return {SandboxOutcome::Kind::Crashed, "", std::string("cannot create a pipe: ") + std::strerror(errno)};
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) return {SandboxOutcome::Kind::Crashed, "", std::string("cannot fork: ") + std::strerror(errno)};
  if (pid == 0) {
    close(fds[0]);
    childMain(fds[1], limits, work);
  }
  close(fds[1]);
  std::string data;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.seconds);
  bool finished = readUntil(fds[0], std::chrono::time_point_cast<std::chrono::steady_clock::duration>(deadline), data);
  close(fds[0]);
  if (!finished) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) return {SandboxOutcome::Kind::TimedOut, "", "ran longer than the wall-time limit of " + limitText(limits.seconds)};
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    return {SandboxOutcome::Kind::TimedOut, "", "used more CPU time than the limit of " + limitText(limits.seconds)};
  if (data.empty() || WIFSIGNALED(status))
    return {SandboxOutcome::Kind::Crashed, "",
            WIFSIGNALED(status) ? std::string("stopped by signal ") + strsignal(WTERMSIG(status)) : "ended without an answer"};
  if (data[0] == kMemory)
    return {SandboxOutcome::Kind::OutOfMemory, "", "needed more memory than the limit of " + std::to_string(limits.memoryMb) + " MB"};
  if (data[0] == kError) return {SandboxOutcome::Kind::Crashed, "", data.substr(1)};
  return {SandboxOutcome::Kind::Finished, data.substr(1), ""};
}

}  // namespace pipette::grader
