#include "layers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem::planning {

Decided<double> buffer_length(double decay, double window_edge, const char* side, double level) {
  Decided<double> d;
  if (!(decay > 1e-9)) {
    d.value = window_edge + 10.0;
    d.log.warn(keys::kFoundationXi,
               fmt::format("the {} field does not decay (undamped radiation): the absorbing "
                           "layer alone keeps it out",
                           side));
    return d;
  }
  d.value = std::max(window_edge + 2.0, std::log(1.0 / level) / decay);
  d.log.note(keys::kFemLength,
             fmt::format("{} buffer {:.4g} m: the {} field's slowest decay, {:.4g} 1/m, falls "
                         "to {:g} over it (at least 2 m past the window edge)",
                         side, d.value, side, decay, level));
  return d;
}

Decided<double> absorb_length(const FemOptions& o, const Scales& c) {
  if (!std::isnan(o.absorb_length)) return {o.absorb_length, {}};
  const double lambda_max = c.kmin < 1e299 ? 2 * M_PI / c.kmin : 10.0;
  Decided<double> d{std::clamp(3.0 * lambda_max, 10.0, 200.0), {}};
  d.log.note(keys::kFemAbsorbLength, fmt::format("fem.absorb_length = {:.4g} m: 3 × longest "
                                                 "wavelength {:.4g} m",
                                                 d.value, lambda_max));
  return d;
}

Decided<double> front_absorb_length(const FemOptions& o, const Model& md, const MovingLoad& L,
                                    const Scales& c, double La, bool moving) {
  if (!moving || !std::isnan(o.absorb_length)) return {La, {}};
  const double k = std::min(c.kmin_front, outrunning_wavenumber(md, L.v));
  Decided<double> d{std::clamp(3.0 * 2 * M_PI / k, 10.0, La), {}};
  if (d.value < La)
    d.log.note(keys::kFemAbsorbLength,
               fmt::format("front layer {:.4g} m: 3 × the longest wave that outruns the load, "
                           "{:.4g} m",
                           d.value, 2 * M_PI / k));
  return d;
}

// With a = a_max s³ over the layer, ∫a dx = a_max La/4, and a wave at speed c
// falls by e^{−∫a/(2c) dx} = e^{−a_max La/(8c)}.
Decided<double> absorb_strength(const FemOptions& o, const Model& md, double La) {
  const double a_auto = 8.0 * std::log(1e6) * md.shear_wave_speed() / La;
  const double a_max = o.absorb_strength;
  if (std::isnan(a_max)) {
    Decided<double> d{a_auto, {}};
    d.log.note(keys::kFemAbsorbStrength, fmt::format("fem.absorb_strength = {:.4g} 1/s", a_auto));
    return d;
  }
  if (!(a_max <= kMaxAbsorbFactor * a_auto))
    throw InputError(keys::kFemAbsorbStrength,
                     fmt::format("{} 1/s is out of range; allowed range (0, {:.6g}] 1/s ({:g} × "
                                 "the automatic {:.6g} 1/s, which already attenuates by 1e-6)",
                                 a_max, kMaxAbsorbFactor * a_auto, kMaxAbsorbFactor, a_auto));
  return {a_max, {}};
}

}  // namespace tbeam::fem::planning
