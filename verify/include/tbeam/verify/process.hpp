// tbeam/verify/process.hpp — run one child command with a time limit.
//
// The child gets its own process group (a timeout or a stop kills all of it:
// SIGTERM, then SIGKILL after a grace period), dies with its parent
// (PR_SET_PDEATHSIG), and writes stdout and stderr to a log file. No shell is
// involved, so nothing is quoted. Used by sweeps: each point is a `tbeam
// verify` process, so a crash, a hang or a memory blow-up of one point cannot
// take the sweep with it.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace tbeam::verify {

struct ChildOptions {
  std::string log_path;                     ///< stdout + stderr of the child (truncated first)
  double timeout = 0.0;                     ///< seconds; 0: none
  double grace = 5.0;                       ///< seconds between SIGTERM and SIGKILL
  const std::atomic<bool>* stop = nullptr;  ///< when it becomes true the child is killed
};

struct ChildResult {
  bool started = false;    ///< fork/exec worked (else `error` says why)
  bool exited = false;     ///< ended by exit(); else by a signal
  int exit_code = -1;      ///< when exited
  int signal = 0;          ///< the signal that ended it (when !exited)
  bool timed_out = false;  ///< killed for the timeout
  /// killed because *stop became true, or by SIGTERM, SIGINT or SIGHUP from
  /// outside (a scheduler stopping the job): interrupted, not a result
  bool stopped = false;
  double wall_seconds = 0.0;
  std::string error;
};

/// Runs argv[0] (a path) with argv; waits for it within the options' limits.
ChildResult run_child(const std::vector<std::string>& argv, const ChildOptions& options);

/// The absolute path of the running executable (/proc/self/exe).
std::string self_executable();

/// `s` as one shell word: single quotes closed around it, a quote inside as
/// '\'' (command lines written to jobs.txt and Slurm scripts, run by a shell).
/// Text after the closing quote (a suffix such as .toml) joins the same word.
std::string shell_word(const std::string& s);

}  // namespace tbeam::verify
