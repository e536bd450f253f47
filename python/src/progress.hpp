// python/src/progress.hpp — the FE run's progress (fem/progress.hpp) into a
// Python callable progress(t, t_end), called with the GIL held; the run itself
// holds no GIL. Each report also checks for Ctrl-C (KeyboardInterrupt ends the
// run, as an exception the callable raises does).
#pragma once

#include "bindings.hpp"
#include "tbeam/fem/progress.hpp"

namespace tbeam::python {

class PythonProgress : public fem::ProgressSink {
 public:
  explicit PythonProgress(py::object callback) : callback_(std::move(callback)) {}
  void begin(double t_end) override {
    t_end_ = t_end;
    call(0.0);
  }
  void report(double t) override { call(t); }
  void end() override { call(t_end_); }

 private:
  void call(double t) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback_.is_none()) callback_(t, t_end_);
  }
  py::object callback_;
  double t_end_ = 0.0;
};

}  // namespace tbeam::python
