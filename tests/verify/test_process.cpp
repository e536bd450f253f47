// run_child: exit codes, signals, time limits and the stop flag, on /bin/sh.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tbeam/verify/process.hpp"

using namespace tbeam::verify;
namespace fs = std::filesystem;

namespace {
ChildOptions options(const std::string& name, double timeout = 0) {
  ChildOptions o;
  o.log_path = (fs::temp_directory_path() / ("tbeam_child_" + name + ".log")).string();
  o.timeout = timeout;
  o.grace = 1.0;
  return o;
}
std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Process, ExitCodeAndLog) {
  const auto o = options("exit");
  const auto r = run_child({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, o);
  EXPECT_TRUE(r.started && r.exited);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(read(o.log_path), "out\nerr\n");
}

TEST(Process, ASignalIsNotAnExit) {
  const auto r = run_child({"/bin/sh", "-c", "kill -SEGV $$"}, options("signal"));
  EXPECT_FALSE(r.exited);
  EXPECT_EQ(r.signal, SIGSEGV);
}

// The time limit kills the whole group, a child that ignores SIGTERM included
// (SIGKILL after the grace period).
TEST(Process, TheTimeLimitKillsTheGroup) {
  const auto pid_file = fs::temp_directory_path() / "tbeam_child_grandchild.pid";
  fs::remove(pid_file);
  const auto r = run_child(
      {"/bin/sh", "-c", "trap '' TERM; sleep 30 & echo $! > " + pid_file.string() + "; sleep 30"},
      options("timeout", 0.3));
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.exited);
  EXPECT_FALSE(r.stopped);         // our own kill is a timeout, not an interruption
  EXPECT_LT(r.wall_seconds, 5.0);  // 0.3 s limit + 1 s grace; 30 s if the kill failed
  // The grandchild (the background sleep) is gone too: killed with the group.
  const pid_t grandchild = std::stoi(read(pid_file.string()));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string stat = read("/proc/" + std::to_string(grandchild) + "/stat");
  const bool gone = stat.empty() || stat.find(") Z ") != std::string::npos;  // or a zombie
  EXPECT_TRUE(gone) << stat;
}

// A stop signal from outside (a scheduler's SIGTERM to the whole job) is an
// interruption, not a result; an exit is read even when SIGCHLD is ignored.
TEST(Process, AStopFromOutsideIsAnInterruptionAndSigchldIgnoredIsHandled) {
  EXPECT_TRUE(run_child({"/bin/sh", "-c", "kill -TERM $$"}, options("term")).stopped);
  EXPECT_FALSE(run_child({"/bin/sh", "-c", "kill -SEGV $$"}, options("segv")).stopped);
  std::signal(SIGCHLD, SIG_IGN);
  const auto r = run_child({"/bin/sh", "-c", "exit 1"}, options("sigchld"));
  std::signal(SIGCHLD, SIG_DFL);
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 1);
}

TEST(Process, TheStopFlagKillsIt) {
  std::atomic<bool> stop{false};
  auto o = options("stop");
  o.stop = &stop;
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const auto r = run_child({"/bin/sleep", "30"}, o);
  t.join();
  EXPECT_TRUE(r.stopped);
  EXPECT_LT(r.wall_seconds, 5.0);
}

TEST(Process, AMissingProgramIsReported) {
  const auto r = run_child({"/no/such/program"}, options("missing"));
  EXPECT_EQ(r.exit_code, 127);
  EXPECT_NE(r.error.find("cannot run"), std::string::npos);
}
