// The sandbox: an answer comes back; a child that runs too long, allocates past the limit,
// throws or dies by a signal is reported as such, and the parent goes on.
#include <csignal>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "pipeline/grader/sandbox.hpp"

namespace pipette::grader {
namespace {

TEST(Sandbox, ReturnsTheChildsAnswer) {
  SandboxOutcome o = runSandboxed({5, 256}, [] { return std::string("hello\0world", 11); });
  EXPECT_EQ(o.kind, SandboxOutcome::Kind::Finished);
  EXPECT_EQ(o.payload, std::string("hello\0world", 11));
}

TEST(Sandbox, StopsAChildPastTheWallTime) {
  auto start = std::chrono::steady_clock::now();
  SandboxOutcome o = runSandboxed({0.3, 256}, [] {
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return std::string();
  });
  EXPECT_EQ(o.kind, SandboxOutcome::Kind::TimedOut);
  EXPECT_NE(o.message.find("wall-time limit of 0.3 s"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(Sandbox, ReportsMemoryBeyondTheLimit) {
  SandboxOutcome o = runSandboxed({5, 64}, [] {
    std::vector<char> big(size_t(512) << 20, 1);
    return std::to_string(big[12345]);
  });
  EXPECT_EQ(o.kind, SandboxOutcome::Kind::OutOfMemory);
  EXPECT_NE(o.message.find("64 MB"), std::string::npos);
}

TEST(Sandbox, ReportsExceptionsAndSignals) {
  SandboxOutcome thrown = runSandboxed({5, 256}, []() -> std::string { throw std::runtime_error("bad scene"); });
  EXPECT_EQ(thrown.kind, SandboxOutcome::Kind::Crashed);
  EXPECT_EQ(thrown.message, "bad scene");
  SandboxOutcome killed = runSandboxed({5, 256}, []() -> std::string {
    std::raise(SIGSEGV);
    return "";
  });
  EXPECT_EQ(killed.kind, SandboxOutcome::Kind::Crashed);
  EXPECT_NE(killed.message.find("signal"), std::string::npos);
}

// One child runs the steps in order; a step out of memory is reported and the next still
// runs in the same child; a step out of time ends the child there.
TEST(Sandbox, StepsShareAChildUntilOneIsStopped) {
  auto limits = [](size_t i) { return SandboxLimits{i == 2 ? 0.3 : 5.0, 64}; };
  auto work = [](size_t i) -> std::string {
    if (i == 1) return std::to_string(std::vector<char>(size_t(512) << 20, 1)[7]);
    if (i == 2)
      for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return std::to_string(::getpid());
  };
  std::vector<SandboxOutcome> o = runSandboxedSteps(0, 4, limits, work);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].kind, SandboxOutcome::Kind::Finished);
  EXPECT_EQ(o[1].kind, SandboxOutcome::Kind::OutOfMemory);
  EXPECT_EQ(o[2].kind, SandboxOutcome::Kind::TimedOut);
  std::vector<SandboxOutcome> rest = runSandboxedSteps(3, 4, limits, work);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].kind, SandboxOutcome::Kind::Finished);
  EXPECT_NE(rest[0].payload, o[0].payload);  // a new child
}

}  // namespace
}  // namespace pipette::grader
