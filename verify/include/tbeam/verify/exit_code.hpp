// tbeam/verify/exit_code.hpp — the exit codes of tbeam's commands, one
// declaration for the CLI that returns them and for the sweeps that read a
// child's (`tbeam --help` and docs/sweeps.md, "Statuses and exit codes",
// state them).
#pragma once

#include <optional>

#include "tbeam/core/options.hpp"

namespace tbeam::verify {

enum class ExitCode : int {
  ok = 0,             ///< success (verify: every quantity passed the gate)
  gate_failed = 1,    ///< verify: a quantity failed the gate
  bad_input = 2,      ///< InputError: the message names the key or flag; nothing written
  cannot_judge = 3,   ///< NumericalError or CannotJudge: numerical trouble or cannot judge
  io_error = 4,       ///< IoError (the message names the path) or an internal error
  interrupted = 130,  ///< sweep: stopped by SIGINT/SIGTERM (128 + SIGINT, the shell's way)
};
inline constexpr Choice<ExitCode> kExitCodes[] = {{"ok", ExitCode::ok},
                                                  {"gate_failed", ExitCode::gate_failed},
                                                  {"bad_input", ExitCode::bad_input},
                                                  {"cannot_judge", ExitCode::cannot_judge},
                                                  {"io_error", ExitCode::io_error},
                                                  {"interrupted", ExitCode::interrupted}};

inline const char* to_string(ExitCode c) {
  return choice_name(kExitCodes, c);
}

/// The process exit status.
inline int code(ExitCode c) {
  return static_cast<int>(c);
}

/// The exit code a process ended with, or nullopt for one tbeam never
/// returns (a crash's, a shell's 127).
inline std::optional<ExitCode> exit_code_of(int status) {
  for (const auto& c : kExitCodes)
    if (code(c.value) == status) return c.value;
  return std::nullopt;
}

}  // namespace tbeam::verify
