// tbeam/fem/progress.hpp — how an FE run reports its progress: to a sink the
// caller passes (the executable's writes to the terminal, cli/progress.hpp);
// fem/ itself writes nothing.
#pragma once

namespace tbeam::fem {

/// Receives the model time an integration has reached. Called from the
/// integrator's inner loop (every Newmark step, every IDA residual), so
/// report() must be cheap; the sink decides what to show and how often.
/// Reporting never changes a result.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// The integration starts (the beam is built) and will end at model time t_end [s].
  virtual void begin(double t_end) { (void)t_end; }
  /// The integration has reached model time t [s].
  virtual void report(double t) = 0;
  /// The integration has ended normally (not called when it throws).
  virtual void end() {}
};

}  // namespace tbeam::fem
