#include "tbeam/verify/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace tbeam::verify {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// In the child, between fork and exec: only async-signal-safe calls.
[[noreturn]] void exec_child(pid_t parent, int log_fd, char* const* argv) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);
  ::dup2(log_fd, STDOUT_FILENO);
  ::dup2(log_fd, STDERR_FILENO);
  ::close(log_fd);
  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  ::execv(argv[0], argv);
  ::_exit(127);
}

/// Waits without blocking; true when the child has ended (status filled).
/// `lost`: waitpid failed (ECHILD: SIGCHLD ignored, the child reaped by the
/// system): its end is unknown, never an exit 0.
bool reaped(pid_t pid, int& status, bool& lost) {
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return true;
    if (r == 0) return false;
    if (errno != EINTR) return lost = true;
  }
}

/// SIGTERM to the group, SIGKILL after `grace`; returns the final status.
int kill_group(pid_t pid, double grace, bool& lost) {
  ::kill(-pid, SIGTERM);
  const auto t0 = Clock::now();
  int status = 0;
  while (!reaped(pid, status, lost)) {
    if (since(t0) > grace) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

}  // namespace

ChildResult run_child(const std::vector<std::string>& argv_s, const ChildOptions& o) {
  ChildResult r;
  // A launcher may leave SIGCHLD ignored; then waitpid could not see the child.
  ::signal(SIGCHLD, SIG_DFL);
  const int log_fd = ::open(o.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    r.error = "cannot open " + o.log_path + ": " + std::strerror(errno);
    return r;
  }
  std::vector<std::string> args = argv_s;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(parent, log_fd, argv.data());  // dup2's copies are not CLOEXEC
  ::close(log_fd);
  if (pid < 0) {
    r.error = std::string("fork failed: ") + std::strerror(errno);
    return r;
  }
  ::setpgid(pid, pid);  // also here: no race with a kill before the child's own call
  r.started = true;
  int status = 0;
  bool lost = false;
  while (!reaped(pid, status, lost)) {
    r.timed_out = o.timeout > 0 && since(t0) > o.timeout;
    r.stopped = o.stop && o.stop->load();
    if (r.timed_out || r.stopped) {
      status = kill_group(pid, o.grace, lost);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.wall_seconds = since(t0);
  if (lost) {
    r.error = "the child's exit status was lost (waitpid: no such child; is SIGCHLD ignored?)";
    r.signal = 0;
    return r;  // exited stays false: never read as an exit 0
  }
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  // Killed by a stop signal we did not send (a scheduler's SIGTERM reaching the
  // whole job, Ctrl-C on the terminal): interrupted, not a result.
  const bool stop_signal = r.signal == SIGTERM || r.signal == SIGINT || r.signal == SIGHUP;
  if (!r.timed_out && (stop_signal || (o.stop && o.stop->load()))) r.stopped = true;
  if (r.exited && r.exit_code == 127 && !std::filesystem::exists(args.front()))
    r.error = "cannot run " + args.front();
  return r;
}

std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace tbeam::verify
