#include "buffer_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/fem/moving_frame_start.hpp"
#include "tbeam/fem/plan.hpp"
#include "time_rules.hpp"

namespace tbeam::fem::planning {

namespace {

using cplx = std::complex<double>;
using Quantities = std::array<std::vector<cplx>, 4>;  // w, θ, M, V at the checked points

/// The probe beam for `b`: a uniform moving beam (its front node held),
/// its load at the rear layer's end plus the rear buffer, on whole elements.
BeamLayout probe_layout(const BeamLayout& base, const Buffers& b) {
  BeamLayout l = base;
  l.coarse_factor = 1;
  l.coarse_length = 0.0;
  l.shift_elements = 1;
  l.ramp = 0.0;
  l.x_start = l.absorb_length + b.rear;
  const double length = l.x_start + b.front + front_layer_length(l);
  l.length = l.h * std::ceil(length / l.h - 1e-9);
  return l;
}

/// Φ, Ψ, M, V (FeBeam::quantities) of U at the window points x1 (from the
/// load at t = 0; probe_points keeps them clear of every load).
Quantities window_quantities(const FeBeam& beam, const Eigen::VectorXcd& U,
                             const std::vector<double>& x1) {
  const Vector re = U.real(), im = U.imag();
  Quantities q;
  for (double x : x1) {
    const double at = beam.load_position(0.0) + x;
    const auto a = beam.quantities(beam.field(re, at)), b = beam.quantities(beam.field(im, at));
    for (std::size_t k = 0; k < 4; ++k) q[k].emplace_back(a[k], b[k]);
  }
  return q;
}

Quantities solve(const Model& md, const MovingLoad& L, const BeamLayout& layout,
                 const std::vector<double>& x1) {
  const FeBeam beam(md, L, layout);
  return window_quantities(beam, moving_frame_field(beam), x1);
}

/// max |a − ref| / max |ref| per quantity.
std::array<double, 4> difference(const Quantities& a, const Quantities& ref) {
  std::array<double, 4> d{};
  for (int k = 0; k < 4; ++k) {
    double scale = 0.0, diff = 0.0;
    for (std::size_t j = 0; j < ref[k].size(); ++j) {
      scale = std::max(scale, std::abs(ref[k][j]));
      diff = std::max(diff, std::abs(a[k][j] - ref[k][j]));
    }
    d[k] = scale > 0 ? diff / scale : (diff > 0 ? INFINITY : 0.0);
  }
  return d;
}

std::string quantities_text(const std::array<double, 4>& d) {
  return fmt::format("Phi {:.2g}, Psi {:.2g}, M {:.2g}, V {:.2g}", d[0], d[1], d[2], d[3]);
}

/// The candidates shorter than the reference, each rear buffer a whole number
/// of elements of size h shorter than the reference's (the load where it
/// stands in its element), a level whose buffers equal the one before's (at
/// the floor) left out.
std::vector<Buffers> aligned(const Buffers& reference, const std::vector<Buffers>& candidates,
                             double h) {
  std::vector<Buffers> out;
  for (Buffers c : candidates) {
    c.rear = reference.rear - h * std::floor((reference.rear - c.rear) / h + 1e-9);
    c.front = std::min(c.front, reference.front);
    const bool shorter = c.rear < reference.rear || c.front < reference.front;
    const bool same = !out.empty() && c.rear == out.back().rear && c.front == out.back().front;
    if (shorter && !same) out.push_back(c);
  }
  return out;
}

/// The stop's checked window points, every one (no spacing), clear of every load.
std::vector<double> probe_points(const FemOptions& o, const BeamLayout& base) {
  std::vector<double> offsets;
  for (const TrainLoad& l : base.train) offsets.push_back(l.offset);
  if (offsets.empty()) offsets.push_back(0.0);
  const std::vector<double> all = window_points(o);
  std::vector<double> x1;
  for (std::size_t j : checked_points(all, kSteadyCheckExclude * base.h, 0.0, offsets))
    x1.push_back(all[j]);
  return x1;
}

}  // namespace

Decided<ProbedBuffers> probe_buffers(const Model& md, const MovingLoad& L, const FemOptions& o,
                                     const BeamLayout& base, const Buffers& reference,
                                     const std::vector<Buffers>& candidates) {
  Decided<ProbedBuffers> d;
  d.value.taken = reference;
  const std::vector<Buffers> tried = aligned(reference, candidates, base.h);
  if (tried.empty()) return d;  // every level gives the reference's buffers
  const BeamLayout ref_layout = probe_layout(base, reference);
  const double dofs = 2.0 * static_cast<double>(layout_nodes(ref_layout));
  if (dofs > kMaxProbeDofs) {
    d.log.note(keys::kFemBufferLevel,
               fmt::format("fem.buffer_level = {:g}: the probe beam would have {:.0f} DOFs, above "
                           "{:g}",
                           reference.level, dofs, kMaxProbeDofs));
    return d;
  }
  const std::vector<double> x1 = probe_points(o, base);
  const double tol = std::isnan(o.steady_tol) ? kDefaultSteadyTol : o.steady_tol;
  const double share = kProbeShare * tol;
  const std::array<double, 4> bound = {share, share, kForceSteadyFactor * share,
                                       kForceSteadyFactor * share};
  std::string rejected;
  try {
    const Quantities ref = solve(md, L, ref_layout, x1);
    for (const Buffers& c : tried) {
      const auto diff = difference(solve(md, L, probe_layout(base, c), x1), ref);
      bool within = true;
      for (int k = 0; k < 4; ++k) within = within && diff[k] <= bound[k];
      if (!within) {
        rejected += fmt::format("; at {:g}: {}", c.level, quantities_text(diff));
        continue;
      }
      d.value = {c, diff};
      d.log.note(keys::kFemBufferLevel,
                 fmt::format("fem.buffer_level = {:g} (auto): buffers front {:.4g} m, rear {:.4g} "
                             "m (at {:g}: {:.4g} m, {:.4g} m); the FE model's own moving-frame "
                             "steady state in the window moves by {} (bounds {:g}, {:g}){}",
                             c.level, c.front, c.rear, reference.level, reference.front,
                             reference.rear, quantities_text(diff), bound[0], bound[2], rejected));
      return d;
    }
  } catch (const NumericalError& e) {
    d.log.note(keys::kFemBufferLevel,
               fmt::format("fem.buffer_level = {:g}: the probe's moving-frame solve failed ({})",
                           reference.level, e.what()));
    return d;
  }
  d.value.difference = {0.0, 0.0, 0.0, 0.0};
  d.log.note(keys::kFemBufferLevel,
             fmt::format("fem.buffer_level = {:g} (auto): no shorter buffers keep the FE model's "
                         "own moving-frame steady state within (bounds {:g}, {:g}){}",
                         reference.level, bound[0], bound[2], rejected));
  return d;
}

}  // namespace tbeam::fem::planning
