#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tbeam::cli {

void TerminalProgress::begin(double t_end) {
  tty_ = ::isatty(2);
  t_end_ = t_end;
  last_line_ = 0.0;
  start_ = std::chrono::steady_clock::now();
}

void TerminalProgress::report(double t) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed - last_line_ < (tty_ ? 0.25 : kProgressSeconds)) return;
  last_line_ = elapsed;
  const double f = std::min(1.0, t / t_end_);
  std::fprintf(stderr, "%stbeam fem: t = %.4f / %.4f s (%3.0f %%), %.0f s elapsed, ~%.0f s left%s",
               tty_ ? "\r" : "", t, t_end_, 100.0 * f, elapsed, f > 0 ? elapsed * (1 - f) / f : 0.0,
               tty_ ? "  " : "\n");
}

void TerminalProgress::end() {
  if (tty_) std::fprintf(stderr, "\n");
}

TerminalProgress& terminal_progress() {
  static TerminalProgress sink;
  return sink;
}

}  // namespace tbeam::cli
