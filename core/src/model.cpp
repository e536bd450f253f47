#include "tbeam/core/model.hpp"

#include <fmt/format.h>

#include "tbeam/core/error.hpp"

namespace tbeam {
namespace {

void require_positive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError(
        field, fmt::format("must be a finite number > 0 (allowed range (0, inf)); got {}", value));
}
void require_nonnegative(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0))
    throw InputError(
        field, fmt::format("must be a finite number >= 0 (allowed range [0, inf)); got {}", value));
}
void require_finite(const char* field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, fmt::format("must be a finite number; got {}", value));
}

}  // namespace

void validate(const Model& model) {
  require_positive("beam.E", model.E);
  require_positive("beam.G", model.G);
  require_positive("beam.A", model.A);
  require_positive("beam.I", model.I);
  require_positive("beam.kappa", model.kappa);
  require_positive("beam.m", model.m);
  require_nonnegative("beam.J", model.J);
  require_finite("beam.N", model.N);
  if (!(model.N < model.kAG()))
    throw InputError(
        "beam.N",
        fmt::format(
            "must be below the shear capacity k'AG = {} N (allowed range (-inf, {})); got {}",
            model.kAG(), model.kAG(), model.N));
  require_positive("foundation.ks", model.ks);
  require_nonnegative("foundation.cd", model.cd);
}

void validate(const Model& model, const MovingLoad& load) {
  validate(model);
  require_finite("load.F0", load.F0);
  require_finite("load.M0", load.M0);
  require_nonnegative("load.omega", load.omega);
  require_nonnegative("load.v", load.v);
  const double cs = model.shear_wave_speed();
  const double cb = model.bar_speed();
  if (!(load.v < model.limit_speed())) {
    const bool shear = cs <= cb;
    throw InputError(
        "load.v",
        fmt::format(
            "{} m/s is at or above the {} speed {} = {} m/s, where the moving-frame equations "
            "(5)-(6) degenerate (allowed range [0, {}))",
            load.v, shear ? "shear-wave" : "bar", shear ? "sqrt((k'AG - N)/m)" : "sqrt(EI/J)",
            model.limit_speed(), model.limit_speed()));
  }
}

}  // namespace tbeam
