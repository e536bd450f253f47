// cli/progress.hpp — the executable's FE progress on stderr (fem::ProgressSink).
#pragma once

#include <chrono>

#include "tbeam/fem/progress.hpp"

namespace tbeam::cli {

/// Off a terminal, a progress line at most this often [s].
inline constexpr double kProgressSeconds = 10.0;

/// On a terminal one line rewritten in place (at most 4 times a second);
/// elsewhere (a log, CI asked for it) a line every kProgressSeconds: the model
/// time reached, its share of the run, the wall time elapsed and an estimate
/// of what is left. One run at a time.
class TerminalProgress : public fem::ProgressSink {
 public:
  void begin(double t_end) override;
  void report(double t) override;
  void end() override;

 private:
  bool tty_ = false;
  double t_end_ = 0.0;
  double last_line_ = 0.0;
  std::chrono::steady_clock::time_point start_;
};

/// The executable's sink, passed to every FE run it asks progress of
/// (tbeam fem, and tbeam verify through verify::VerifyRequest).
TerminalProgress& terminal_progress();

}  // namespace tbeam::cli
