// tbeam/verify/sweep_status.hpp — what became of a sweep's point: the
// statuses its result file records, and the ones a run reports without
// recording anything (docs/sweeps.md, "Statuses and exit codes"). The names
// are the results' "status" values and the tidy table's, a contract: added
// to, never renamed.
#pragma once

#include <optional>
#include <string>

#include "tbeam/core/options.hpp"

namespace tbeam::verify {

enum class SweepStatus {
  pass,             ///< verify exit 0, its JSON says pass
  fail,             ///< verify exit 1, its JSON says fail
  ok,               ///< --what fem: exit 0 with its JSON (nothing judged)
  bad_input,        ///< exit 2, or refused when planned
  cannot_judge,     ///< exit 3 with a cannot_judge verdict that is not a numerical error
  numerical_error,  ///< exit 3 otherwise
  io_error,         ///< exit 4
  crashed,      ///< a signal, another exit code, or a result that does not say what the exit did
  timed_out,    ///< stopped after --point-timeout
  over_budget,  ///< predicted over --budget: not run
  // Never recorded in a result file:
  not_run,      ///< collect: no result of this point (yet)
  interrupted,  ///< stopped from outside: nothing recorded, the point stays to do
  busy,         ///< another process holds the point's lock: left to it
};
inline constexpr Choice<SweepStatus> kSweepStatuses[] = {
    {"pass", SweepStatus::pass},
    {"fail", SweepStatus::fail},
    {"ok", SweepStatus::ok},
    {"bad_input", SweepStatus::bad_input},
    {"cannot_judge", SweepStatus::cannot_judge},
    {"numerical_error", SweepStatus::numerical_error},
    {"io_error", SweepStatus::io_error},
    {"crashed", SweepStatus::crashed},
    {"timed_out", SweepStatus::timed_out},
    {"over_budget", SweepStatus::over_budget},
    {"not_run", SweepStatus::not_run},
    {"interrupted", SweepStatus::interrupted},
    {"busy", SweepStatus::busy}};

inline const char* to_string(SweepStatus s) {
  return choice_name(kSweepStatuses, s);
}

/// The status named `name`, or nullopt when it is not one.
inline std::optional<SweepStatus> parse_sweep_status(const std::string& name) {
  return find_choice(kSweepStatuses, name);
}

/// A status a point's result file can carry (not not_run, interrupted, busy).
inline bool recorded(SweepStatus s) {
  return s != SweepStatus::not_run && s != SweepStatus::interrupted && s != SweepStatus::busy;
}

/// A result `--retry` runs again: the point did not end by itself.
inline bool retried(SweepStatus s) {
  return s == SweepStatus::timed_out || s == SweepStatus::crashed || s == SweepStatus::io_error;
}

/// The point did what was asked: passed the gate, or (--what fem) ran.
inline bool good(SweepStatus s) {
  return s == SweepStatus::pass || s == SweepStatus::ok;
}

}  // namespace tbeam::verify
