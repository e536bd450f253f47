#include "tbeam/fem/moving_load.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

#include "tbeam/core/error.hpp"
#include "tbeam/core/period_fit.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/fem/first_order.hpp"
#include "tbeam/fem/ida_solver.hpp"
#include "tbeam/fem/newmark.hpp"

namespace tbeam::fem {
namespace {

using cplx = std::complex<double>;

// Relative level to which the steady field must have decayed at a buffer's end
// and transients at the start of sampling: 1e-4 ≪ the 0.5 % accuracy target.
constexpr double kDecayLevel = 1e-4;

// A given fem.absorb_strength may be at most this multiple of the automatic one.
constexpr double kMaxAbsorbFactor = 1e3;

/// A given fem.dt must take at least 10 steps before sampling and resolve the
/// load period (≥ 2 steps, Nyquist); any step (given or automatic, for Newmark)
/// must keep the step count under kMaxSteps. Counts are compared in floating
/// point, before anything is allocated.
void check_time_step(const FemOptions& o, const Model& md, double v, double dt, double t_travel,
                     double t_window, double T) {
  double dt_max = t_travel / 10.0;
  if (T > 0) dt_max = std::min(dt_max, T / 2.0);
  const double dt_min = (t_travel + t_window) / kMaxSteps;
  if (!std::isnan(o.dt) && !(o.dt <= dt_max))
    throw InputError("fem.dt",
                     fmt::format("{} s is too coarse; allowed range [{:.6g}, {:.6g}] s (at "
                                 "least 10 steps before sampling and 2 per load period)",
                                 o.dt, dt_min, dt_max));
  const double steps = (t_travel + t_window) / dt;
  const bool counts = !std::isnan(o.dt) || o.integrator == Integrator::newmark;
  if (!counts || steps <= kMaxSteps) return;
  const std::string what = fmt::format(
      "{:.3g} steps of {:.6g} s (travel {:.6g} s + fitted window {:.6g} s), more than the cap {:g}",
      steps, dt, t_travel, t_window, kMaxSteps);
  if (!std::isnan(o.dt) && dt_min <= dt_max)
    throw InputError("fem.dt",
                     fmt::format("{}; allowed range [{:.6g}, {:.6g}] s", what, dt_min, dt_max));
  if (t_window > t_travel)  // the fit over fem.periods load periods is what is long
    throw InputError(std::isnan(o.dt) ? "load.omega" : "fem.periods",
                     fmt::format("{}: fem.periods = {} periods of 2π/ω = {:.6g} s are too long to "
                                 "sample (a larger omega, or fewer fem.periods)",
                                 what, o.periods, T));
  if (!std::isnan(o.travel))
    throw InputError("fem.travel", fmt::format("{}: shorten fem.travel", what));
  // The automatic step is h/(4v) (or T/64) scaled by the damping: a small fem.h
  // is what makes the steps many when dt is set by the element crossing.
  const bool crossing_limited = v > 0 && (T == 0 || o.h / (4 * v) < T / 64);
  if (!std::isnan(o.h) && crossing_limited)
    throw InputError("fem.h", fmt::format("{}: the automatic step follows fem.h = {} m (a quarter "
                                          "element crossing); coarsen fem.h or give fem.dt",
                                          what, o.h));
  // The travel is at least the time to carry the rear window edge past the start.
  if (v > 0 && -o.x1_min / v >= t_travel * (1 - 1e-12))
    throw InputError("fem.x1_min", fmt::format("{}: the travel carries the rear window edge "
                                               "fem.x1_min = {} m past the start",
                                               what, o.x1_min));
  throw InputError("foundation.xi",
                   fmt::format("{}: the automatic travel ln(1e4)/(c_d/2m) follows the damping "
                               "ratio {:.3g} (give fem.travel, or more damping)",
                               what, md.xi()));
}

/// A run that took no step or whose steady state is not finite is numerical
/// trouble, reported with context — never handed on as NaN.
void check_result(const FemResult& r, const MovingLoad& L) {
  const auto& st = r.stats;
  if (st.steps <= 0)
    throw NumericalError(fmt::format(
        "the FE run ({}, {} DOFs) took no time step up to t = {} s: nothing was integrated",
        st.integrator, st.dofs, r.setup.t_end));
  static const char* names[4] = {"Phi", "Psi", "M", "V"};
  for (const auto& p : r.points) {
    const std::complex<double> q[4] = {p.Phi, p.Psi, p.M, p.V};
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(q[k].real()) || !std::isfinite(q[k].imag()))
        throw NumericalError(fmt::format(
            "the FE steady state is not finite ({} = {}{:+}i at x1 = {} m) after {} {} steps "
            "(v = {} m/s, omega = {} rad/s, h = {} m, {} DOFs): the run overflowed",
            names[k], q[k].real(), q[k].imag(), p.x1, st.steps, st.integrator, L.v, L.omega,
            r.setup.layout.h, st.dofs));
  }
}

}  // namespace

void check(const FemOptions& o) {
  options_table().check(o);
  if (!(o.x1_max > o.x1_min))
    throw InputError("fem.x1_max", "the x1 window [x1_min, x1_max] must have positive length");
  // x1 = 0 must be a grid point: the gate's away window and the functional Re Φ(0)
  // are placed around it (a dx1 of 40 m on [-20, 20] judged only the far field).
  const double k0 = -o.x1_min / o.dx1;
  if (!(std::abs(k0 - std::round(k0)) <= 1e-9 * std::max(1.0, k0)))
    throw InputError("fem.dx1",
                     fmt::format("{} m does not put a window point at x1 = 0: fem.x1_min "
                                 "= {} m must be a whole number of steps",
                                 o.dx1, o.x1_min));
  const double points = std::floor((o.x1_max - o.x1_min) / o.dx1 + 1e-9) + 1.0;
  if (!(points >= 5))
    throw InputError("fem.dx1",
                     fmt::format("{} m leaves {} window points; allowed range (0, {:.6g}] "
                                 "m (at least 5 points)",
                                 o.dx1, points, (o.x1_max - o.x1_min) / 4));
  if (!(points <= kMaxWindowPoints))
    throw InputError(
        "fem.dx1",
        fmt::format("{} m gives {:.3g} window points, more than {:g} (every sample evaluates every "
                    "point): allowed range [{:.6g}, inf) m for the window [{}, {}] m",
                    o.dx1, points, kMaxWindowPoints, (o.x1_max - o.x1_min) / (kMaxWindowPoints - 1),
                    o.x1_min, o.x1_max));
}

std::vector<double> window_points(const FemOptions& o) {
  check(o);
  return decimal_grid(o.x1_min, o.x1_max, o.dx1);
}

std::vector<cplx> pde_wave_numbers(const Model& md, const MovingLoad& L) {
  // Symbol of eqs (5)–(6) for e^{p x1 + iωt}:
  //   A11 = −S p² − (c_d + 2imω) v p + k_s + iωc_d − mω²,  A12 = k'AG p
  //   A21 = −k'AG p,  A22 = −B p² − 2iJωv p + k'AG − Jω²;  det = A11 A22 + (k'AG)² p²
  const double v = L.v, w = L.omega;
  const double S = md.kAG() - md.N - md.m * v * v, B = md.EI() - v * v * md.J;
  const cplx a2 = -S, a1 = -cplx(md.cd, 2 * md.m * w) * v,
             a0 = cplx(md.ks - md.m * w * w, w * md.cd);
  const cplx b2 = -B, b1 = cplx(0, -2 * md.J * w * v), b0 = md.kAG() - md.J * w * w;
  // (a2 p² + a1 p + a0)(b2 p² + b1 p + b0) + kAG² p²
  cplx c[5] = {a0 * b0, a0 * b1 + a1 * b0, a0 * b2 + a1 * b1 + a2 * b0 + md.kAG() * md.kAG(),
               a1 * b2 + a2 * b1, a2 * b2};
  Eigen::Matrix4cd comp = Eigen::Matrix4cd::Zero();
  for (int i = 0; i < 3; ++i) comp(i + 1, i) = 1.0;
  for (int i = 0; i < 4; ++i) comp(i, 3) = -c[i] / c[4];
  Eigen::ComplexEigenSolver<Eigen::Matrix4cd> es(comp, false);
  std::vector<cplx> out;
  for (int i = 0; i < 4; ++i) out.push_back(es.eigenvalues()(i));
  return out;
}

namespace {

/// The moving-frame wave numbers' scales that size the run.
/// (A root with Re p < 0 decays ahead of the load, x1 → +∞: the front's;
/// Re p > 0 behind it: the rear's.)
struct Scales {
  double pmax = 0, kmin = 1e300, decay_front = 1e300, decay_rear = 1e300;
  double pmax_rear = 0;       ///< max |p| of the rear's roots
  double kmin_front = 1e300;  ///< the front's longest wave, min |Im p|
  double beta = 0;            ///< v / shear-wave speed
  double speed_factor = 1;    ///< more elements per wave near the shear-wave speed
};

/// Near the shear-wave speed the moving-frame equation's w'' coefficient
/// S = k'AG − N − m v² = (k'AG − N)(1 − β²) vanishes and the element's error
/// at a given elements-per-wave grows: measured on the rail at 60 per wave,
/// the worst error over its tolerance grew as (1 − β²)^−n with n = 3.7 from
/// v = 700 to 1000 m/s and 2.0 from 1000 to 1300 m/s (ω_r, ξ = 0.1: 0.11,
/// 0.54, 6.5), and fell as h^1.9 at 1000 m/s, ω = 0 (60 → 80 per wave: 0.78 →
/// 0.48). So the elements per wave grow as 1/(1 − β²) above kSpeedAnchor
/// (continuous there), which holds the error near its value at the anchor;
/// within kMaxSpeedFactor (a guard for β → 1: fem.work_limit refuses first).
double speed_factor(double beta) {
  const double b2 = std::min(beta * beta, 1.0 - 1e-6);
  const double factor = (1.0 - kSpeedAnchor * kSpeedAnchor) / (1.0 - b2);
  return std::clamp(factor, 1.0, kMaxSpeedFactor);
}

Scales wave_scales(const Model& md, const MovingLoad& L) {
  Scales c;
  c.beta = md.shear_wave_speed() > 0 ? std::abs(L.v) / md.shear_wave_speed() : 0.0;
  c.speed_factor = speed_factor(c.beta);
  for (cplx q : pde_wave_numbers(md, L)) {
    c.pmax = std::max(c.pmax, std::abs(q));
    const bool wave = std::abs(q.imag()) > 1e-12 * std::abs(q);
    if (wave) c.kmin = std::min(c.kmin, std::abs(q.imag()));
    if (q.real() < 0) {
      c.decay_front = std::min(c.decay_front, -q.real());
      if (wave) c.kmin_front = std::min(c.kmin_front, std::abs(q.imag()));
    } else {
      c.decay_rear = std::min(c.decay_rear, q.real());
      c.pmax_rear = std::max(c.pmax_rear, std::abs(q));
    }
  }
  return c;
}

/// The smallest wavenumber [1/m] of a free wave of the undamped beam (fixed
/// frame, lower branch) whose group velocity reaches v: the longest wave that
/// can outrun the load and so reach a moving beam's front end. Lower branch of
///   (S k² + k_s − m ω²)(EI k² + k'AG − J ω²) = (k'AG k)²,  S = k'AG − N,
/// its group velocity rising from 0 (k → 0) towards the shear-wave speed; a
/// log-spaced scan of k from 1e-3 1/m (steps of 1 %), 1e4 1/m when no wave
/// outruns v. (The upper, rotational branch starts at √(k'AG/J) ≈ 2e4 rad/s
/// on the rail, far above the load and the ramp; its waves are not counted.)
double outrunning_wavenumber(const Model& md, double v) {
  const double S = md.kAG() - md.N, G = md.kAG(), EI = md.EI();
  auto omega = [&](double k) {
    const double a = md.m * md.J, b = -(md.m * (EI * k * k + G) + md.J * (S * k * k + md.ks));
    const double c0 = (S * k * k + md.ks) * (EI * k * k + G) - G * G * k * k;
    const double d = std::sqrt(std::max(b * b - 4 * a * c0, 0.0));
    return std::sqrt(std::max((-b - d) / (2 * a), 0.0));  // the lower root in ω²
  };
  for (double k = 1e-3; k < 1e4; k *= 1.01) {
    const double dk = 1e-4 * k;
    if ((omega(k + dk) - omega(k - dk)) / (2 * dk) >= v) return k / 1.01;
  }
  return 1e4;
}

/// |F0| β/(2k_s) + |M0| β²/k_s, the static deflection scale of the tolerances.
double deflection_scale(const Model& md, const MovingLoad& L) {
  const double beta = std::pow(md.ks / (4 * md.EI()), 0.25);
  const double from_force = std::abs(L.F0) * beta / (2 * md.ks);
  const double from_couple = std::abs(L.M0) * beta * beta / md.ks;
  if (L.F0 == 0.0 && L.M0 == 0.0)
    throw InputError("load.F0",
                     "the FE run needs a load to scale its tolerances: |F0| + |M0| must be > 0");
  // The tolerances, the matrix products (entries up to ~1e12) and their squared
  // norms must stay in the normal double range: deflections within 1e±150 m.
  const double scale = from_force + from_couple;
  if (!(scale >= 1e-150 && scale <= 1e150))
    throw InputError(from_force >= from_couple ? "load.F0" : "load.M0",
                     fmt::format("the static deflection scale |F0| β/(2 k_s) + |M0| β²/k_s = {} m "
                                 "is outside [1e-150, 1e150] m, where the FE run keeps its digits "
                                 "(F0 = {} N, M0 = {} N m, k_s = {} N/m²)",
                                 scale, L.F0, L.M0, md.ks));
  return scale;
}

/// fem.elements_per_wave, automatic: 60 elements for order 1,
/// kNodeSpacingsPerWave node spacings for orders ≥ 2.
double elements_per_wave(const FemOptions& o, int order = 1) {
  if (!std::isnan(o.elements_per_wave)) return o.elements_per_wave;
  return order == 1 ? 60.0 : kNodeSpacingsPerWave;
}

/// The automatic element size for waves up to |p| = pmax: fem.elements_per_wave
/// (60) elements per wavelength/decay length 2π/pmax (measured on the rail:
/// 0.08 m gives < 0.1 % error in Φ away from the load), times the speed factor
/// (speed_factor), at most 0.1 m.
double automatic_h(const FemOptions& o, const Scales& c, double pmax) {
  return std::min(0.1, 2 * M_PI / (elements_per_wave(o) * c.speed_factor * pmax));
}

/// Orders ≥ 2: the automatic node spacing, 2π/pmax over kNodeSpacingsPerWave
/// (or fem.elements_per_wave, counted in node spacings) × (speed
/// factor)^kHigherOrderSpeedExponent, at most 0.1 m; the element spans
/// `order` of them.
double automatic_h_higher_order(const FemOptions& o, const Scales& c, int order) {
  const double factor = std::pow(c.speed_factor, kHigherOrderSpeedExponent);
  return order * std::min(0.1, 2 * M_PI / (elements_per_wave(o, order) * factor * c.pmax));
}

/// The automatic h for the shortest wave, 2π/|p|max (automatic_h), or fem.h;
/// checked against the window and the shortest wave.
double element_size(const FemOptions& o, const Scales& c, int order, FemSetup& s) {
  double h = o.h;
  if (std::isnan(h) && order > 1) {
    h = automatic_h_higher_order(o, c, order);
    s.notes.push_back(fmt::format(
        "fem.h = {:.4g} m: {} node spacings of 2π/({:.4g} max|p|), max|p| = {:.4g} 1/m{}", h, order,
        2 * M_PI / (h / order * c.pmax), c.pmax,
        c.speed_factor > 1 ? fmt::format(" (× {:.3g}^{:g} for the speed, v/c_shear = {:.3g})",
                                         c.speed_factor, kHigherOrderSpeedExponent, c.beta)
                           : ""));
  } else if (std::isnan(h)) {
    const double per_wave = elements_per_wave(o) * c.speed_factor;
    h = automatic_h(o, c, c.pmax);
    s.notes.push_back(fmt::format(
        "fem.h = {:.4g} m: 2π/({:.4g} max|p|), max|p| = {:.4g} 1/m{}", h, per_wave, c.pmax,
        c.speed_factor > 1 ? fmt::format(" ({:g} elements per wave × {:.3g} for the "
                                         "speed, v/c_shear = {:.3g})",
                                         elements_per_wave(o), c.speed_factor, c.beta)
                           : ""));
  }
  if (!(h <= 0.5 * (o.x1_max - o.x1_min)))
    throw InputError("fem.h", fmt::format("{} m is too coarse for the x1 window [{}, {}] m", h,
                                          o.x1_min, o.x1_max));
  // Fewer than 4 elements per shortest wave cannot represent it at all; fewer
  // than 10 gives errors of several per cent (the element converges at O(h²)).
  // (In node spacings h/p for an element of order p.)
  const double shortest = 2 * M_PI / c.pmax;
  if (h / order > shortest / 4)
    throw InputError(
        "fem.h", fmt::format("{} m is too coarse: the shortest wave of this case is {:.4g} m long "
                             "(allowed range (0, {:.4g}] m, 4 node spacings per wave)",
                             h, shortest, order * shortest / 4));
  if (order == 1 && h > shortest / 10)
    s.warnings.push_back(
        fmt::format("fem.h = {} m resolves the shortest wave ({:.4g} m) with fewer than 10 "
                    "elements: expect errors of several per cent",
                    h, shortest));
  return h;
}

/// Buffer beyond the window edge: the steady field decays to kDecayLevel
/// before the absorbing layer.
double buffer_length(double decay, double window_edge, const char* side, FemSetup& s) {
  if (!(decay > 1e-9)) {
    s.warnings.push_back(
        fmt::format("the {} field does not decay (undamped radiation): the absorbing layer alone "
                    "keeps it out",
                    side));
    return window_edge + 10.0;
  }
  return std::max(window_edge + 2.0, std::log(1.0 / kDecayLevel) / decay);
}

/// 3 × the longest wavelength, within [10, 200] m, or fem.absorb_length.
double absorb_length(const FemOptions& o, const Scales& c, FemSetup& s) {
  if (!std::isnan(o.absorb_length)) return o.absorb_length;
  const double lambda_max = c.kmin < 1e299 ? 2 * M_PI / c.kmin : 10.0;
  const double La = std::clamp(3.0 * lambda_max, 10.0, 200.0);
  s.notes.push_back(
      fmt::format("fem.absorb_length = {:.4g} m: 3 × longest wavelength {:.4g} m", La, lambda_max));
  return La;
}

/// A moving beam's front layer: only waves faster than the load reach its
/// front end — the front's steady waves and free waves whose group velocity
/// exceeds v — so 3 × the longest of those, within [10, La] m; La (both ends
/// alike) for a fixed beam or a given fem.absorb_length. Its peak damping is
/// raised by La / front so that both layers attenuate alike (a_max La/4).
double front_absorb_length(const FemOptions& o, const Model& md, const MovingLoad& L,
                           const Scales& c, double La, bool moving, FemSetup& s) {
  if (!moving || !std::isnan(o.absorb_length)) return La;
  const double k = std::min(c.kmin_front, outrunning_wavenumber(md, L.v));
  const double front = std::clamp(3.0 * 2 * M_PI / k, 10.0, La);
  if (front < La)
    s.notes.push_back(
        fmt::format("front layer {:.4g} m: 3 × the longest wave that outruns the load, {:.4g} m",
                    front, 2 * M_PI / k));
  return front;
}

/// Attenuation e^{−∫a/(2 c) dx} over the layer for waves up to the shear-wave
/// speed: with a = a_max s³, ∫ = a_max La/4; e^{−a_max La/(8c)} ≤ 1e-6.
double absorb_strength(const FemOptions& o, const Model& md, double La, FemSetup& s) {
  const double a_auto = 8.0 * std::log(1e6) * md.shear_wave_speed() / La;
  const double a_max = o.absorb_strength;
  if (std::isnan(a_max)) {
    s.notes.push_back(fmt::format("fem.absorb_strength = {:.4g} 1/s", a_auto));
    return a_auto;
  }
  // Far stronger than needed, a layer reflects instead of absorbing (its
  // impedance jumps) and the damping matrix swamps the stiffness in round-off.
  if (!(a_max <= kMaxAbsorbFactor * a_auto))
    throw InputError("fem.absorb_strength",
                     fmt::format("{} 1/s is out of range; allowed range (0, {:.6g}] 1/s ({:g} × "
                                 "the automatic {:.6g} 1/s, which already attenuates by 1e-6)",
                                 a_max, kMaxAbsorbFactor * a_auto, kMaxAbsorbFactor, a_auto));
  return a_max;
}

/// Time run before sampling: transients decay like e^{−σt}, σ = c_d/2m, to
/// kDecayLevel; or fem.travel / v.
double travel_time(const FemOptions& o, const Model& md, const MovingLoad& L, FemSetup& s) {
  if (!std::isnan(o.travel)) {
    if (!(L.v > 0))
      throw InputError("fem.travel",
                       "needs load.v > 0 (give the time through fem.ramp and defaults)");
    return o.travel / L.v;
  }
  const double sigma = md.cd / (2 * md.m);
  double t_travel;
  if (sigma > 0) {
    t_travel = std::log(1.0 / kDecayLevel) / sigma;
  } else {
    t_travel = 2.0;
    s.warnings.push_back(
        "no foundation damping: transients do not decay; travel fixed at 2 s of load time");
  }
  if (L.v > 0) t_travel = std::max(t_travel, (-o.x1_min) / L.v);
  s.notes.push_back(fmt::format("travel = {:.4g} s = ln(1e4)/(c_d/2m){}", t_travel,
                                L.v > 0 ? fmt::format(" ({:.4g} m)", t_travel * L.v) : ""));
  return t_travel;
}

/// Samples per period (≥ 32, ≥ 16 per element crossing) and the fitted window:
/// fem.periods load periods, or four element crossings at ω = 0. Returns the
/// window's length [s]; sets samples_per_period and sample_dt.
double sampling(const FemOptions& o, const MovingLoad& L, double h, double T, FemSetup& s) {
  int spp = o.samples_per_period;
  if (spp == 0) {
    spp = 32;
    // 16 per crossing: a sampling synchronous with node crossing only aliases
    // ripple harmonics ≥ 16 of the crossing frequency, which are negligible.
    if (T > 0 && L.v > 0) spp = std::max(spp, static_cast<int>(std::ceil(16.0 * T * L.v / h)));
    spp = std::min(spp, 4096);
    s.notes.push_back(
        fmt::format("fem.samples_per_period = {}: at least 16 per element crossing", spp));
  }
  s.samples_per_period = spp;
  const int nsamples = o.periods * spp;
  const double window_time = T > 0 ? o.periods * T : (L.v > 0 ? 4.0 * h / L.v : 0.0);
  s.sample_dt = window_time > 0 ? window_time / nsamples : 0.0;
  return window_time;
}

/// Newmark's automatic step: ≥ 64 steps per load period (phase error
/// (ωdt)²/12 < 1e-3), that period criterion scaled down at low damping, and
/// ≥ 4 per element crossing.
double automatic_step(const Model& md, const MovingLoad& L, double h, double T, FemSetup& s) {
  // Near a resonance the response is sensitive to frequency errors by ~1/ξ, and
  // Newmark's period error grows like (ω dt)²: measured Φ error 1.2e-3 at
  // ξ = 0.1 and 1.3e-2 at ξ = 0.01 with the same dt = T/64. Keep (ω dt)²/ξ
  // fixed below ξ = 0.1, with the factor floored at √0.05 (ξ = 0.005). The
  // crossing criterion is not scaled: the sampling step (16 per crossing,
  // which the run takes whenever it is finer) already keeps the phase error of
  // any resolved wave, ω_f = k v ≤ 2π v/(60 h), at (2π/960)²/12 = 3.6e-6,
  // 3.6e-4 even at the resonant 1/(2ξ) = 100 of ξ = 0.005. (Scaling it too
  // halved the step at ω = 0 and ξ ≤ 0.006: h/(4v) × 0.22 fell just below the
  // sampling step h/(16v), and a whole number of steps per sample made it
  // h/(32v).)
  const double damping_factor = std::sqrt(std::clamp(md.xi() / 0.1, 0.05, 1.0));
  double target = 1e300;
  if (T > 0) target = std::min(target, T / 64 * damping_factor);
  if (L.v > 0) target = std::min(target, h / (4 * L.v));
  if (target > 1e299) target = 1e-3 * damping_factor;
  if (damping_factor < 1.0)
    s.notes.push_back(fmt::format(
        "Newmark's T/64 scaled by sqrt(xi/0.1) = {:.3g} for the low damping", damping_factor));
  if (md.xi() < 0.005)
    s.warnings.push_back(
        "damping ratio below 0.005: the response near resonance is sensitive to the time step; "
        "check convergence in fem.dt");
  return target;
}

/// One step for the whole run, a whole number of steps per sample. (The steady
/// state inherits the time error of the last decay time of the travel, so a
/// finer step only while sampling is not enough: measured at ω = 0, Φ's
/// h-convergence order drops from 2.0 to 1.7 with a coarser travel step.)
/// The travel is rounded up to whole steps so that samples lie on the grid.
/// A fem.dt coarser than the sample spacing is kept: Newmark then interpolates
/// the samples (cubic Hermite, newmark.hpp). The automatic step is not made
/// coarser than the samples (unmeasured territory for the defaults).
/// Sets dt, t_sample and t_end.
void time_grid(const FemOptions& o, double dt, double t_travel, int nsamples, FemSetup& s) {
  const bool interpolated = !std::isnan(o.dt) && s.sample_dt > 0 && dt > s.sample_dt * (1 + 1e-9);
  if (interpolated && o.integrator == Integrator::newmark)
    s.notes.push_back(fmt::format(
        "fem.dt = {:.4g} s is coarser than the sample spacing {:.4g} s: Newmark interpolates "
        "the samples (cubic Hermite)",
        dt, s.sample_dt));
  else if (!interpolated && s.sample_dt > 0)
    dt = s.sample_dt / std::ceil(s.sample_dt / dt - 1e-9);
  s.t_sample = std::ceil(t_travel / dt - 1e-9) * dt;
  s.t_end = s.t_sample + (nsamples - 1) * s.sample_dt;
  s.dt = dt;
}

/// A given fem.ramp must end before sampling; an exported history must fit.
void check_ramp_and_export(const FemOptions& o, double h, int nsamples, const FemSetup& s) {
  if (!std::isnan(o.ramp) && !(o.ramp <= s.t_sample))
    throw InputError("fem.ramp",
                     fmt::format("{} s is out of range: the ramp must end before sampling starts; "
                                 "allowed range (0, {:.6g}] s",
                                 o.ramp, s.t_sample));
  if (!o.export_history) return;
  const double rows = nsamples * ((o.x1_max - o.x1_min) / h + 9.0);
  if (!(rows <= kMaxExportRows))
    throw InputError("fem.periods",
                     fmt::format("the exported history would have {:.3g} rows (periods × "
                                 "samples_per_period × window nodes), more than {:g}: lower "
                                 "fem.periods or fem.samples_per_period, or narrow the window",
                                 rows, kMaxExportRows));
}

/// Layers, buffers and the run, or fem.length (at least that long).
double beam_length(const FemOptions& o, double La, double La_front, double rear, double front,
                   double run) {
  const double length = La + rear + run + front + La_front;
  if (std::isnan(o.length)) return length;
  if (o.length < length)
    throw InputError(
        "fem.length",
        fmt::format("{} m is too short for the travel and window: needs >= {:.6g} m "
                    "(absorbing layers 2 × {:.4g}, buffers {:.4g} + {:.4g}, run {:.4g})",
                    o.length, length, La, rear, front, run));
  return o.length;
}

/// The element count and the planned work (DOFs × time steps; for IDA the same
/// estimate, its steps being of the order of the planned ones) within their caps.
void check_size_and_work(const FemOptions& o, double ne, double length, const FemSetup& s) {
  const double h = s.layout.h;
  if (!(ne * s.layout.element_order <= kMaxElements)) {  // node spacings: the memory
    const char* key = !std::isnan(o.h)        ? "fem.h"
                      : !std::isnan(o.length) ? "fem.length"
                      : !std::isnan(o.travel) ? "fem.travel"
                                              : "fem.h";
    throw InputError(
        key, fmt::format("the planned beam has {:.4g} elements ({:.6g} m of h = {:.4g} m), more "
                         "than the cap {:g} (~{:.0f} GB): coarsen fem.h, shorten fem.travel or "
                         "fem.length{}",
                         ne, length, h, kMaxElements, kMaxElements * 2 * 0.5e-6,
                         std::isnan(o.h) ? " (the automatic h and travel follow the case's wave "
                                           "numbers and damping)"
                                         : ""));
  }
  const double dofs = 2.0 * static_cast<double>(layout_nodes(s.layout));
  const double work = dofs * (s.t_end / s.dt);
  if (!(work <= o.work_limit))
    throw InputError(
        "fem.work_limit",
        fmt::format("the run would take {:.3g} DOF-steps ({:.0f} DOFs × {:.3g} steps of {:.4g} s), "
                    "more than fem.work_limit = {:g} (~{:.0f} min at the measured 15-50 ns per "
                    "DOF-step): raise fem.work_limit to run it, or coarsen fem.h / shorten the "
                    "travel",
                    work, dofs, s.t_end / s.dt, s.dt, o.work_limit, o.work_limit * 30e-9 / 60.0));
}

/// fem.domain: the moving beam's shift in elements (FeBeam::shift), 0 for a
/// fixed beam, with the note that says which and why.
int domain_shift(const FemOptions& o, const MovingLoad& L, double h, double run, int coarse,
                 FemSetup& s) {
  Domain d = o.domain;
  if (d == Domain::automatic)
    d = L.v > 0 && o.history_x.empty() && std::isnan(o.length) ? Domain::moving : Domain::fixed;
  if (d == Domain::moving) {
    if (!(L.v > 0))
      throw InputError("fem.domain",
                       "\"moving\" follows the load and needs load.v > 0; "
                       "allowed: \"fixed\" or \"auto\"");
    if (!o.history_x.empty())
      throw InputError("fem.domain",
                       "\"moving\" drops the beam behind the load, so fixed points (--history-x) "
                       "leave it; allowed with --history-x: \"fixed\" or \"auto\"");
    if (!std::isnan(o.length))
      throw InputError("fem.length",
                       "sets the length of a fixed beam; with fem.domain = "
                       "\"moving\" the length follows from the window");
  }
  if (d == Domain::fixed) {
    s.notes.push_back(fmt::format("fem.domain = \"fixed\"{}: one beam the load crosses",
                                  o.domain == Domain::automatic ? " (auto)" : ""));
    return 0;
  }
  // Newmark shifts by one element at the first step past each crossing: no
  // cost but a copy. IDA restarts after each shift (order 1, its last step
  // size), so it shifts by kIdaShiftElements at once.
  // A graded beam shifts by whole coarse elements (coarse of h).
  const int base = o.integrator == Integrator::newmark ? 1 : kIdaShiftElements;
  const int chunk = coarse * ((base + coarse - 1) / coarse);
  if (chunk >= std::ceil(run / h)) {
    s.notes.push_back(fmt::format(
        "fem.domain = \"fixed\"{}: the load runs {:.4g} m, not more than one shift of {} "
        "elements",
        o.domain == Domain::automatic ? " (auto)" : " (\"moving\" asked for)", run, chunk));
    return 0;
  }
  s.notes.push_back(fmt::format(
      "fem.domain = \"moving\"{}: the beam follows the load, {} "
      "element{} dropped behind and added ahead every {:.4g} m",
      o.domain == Domain::automatic ? " (auto)" : "", chunk, chunk == 1 ? "" : "s", chunk * h));
  return chunk;
}

/// A moving beam's coarse factor (fem.coarse_factor): the automatic one is
/// the rear's automatic element size over the window's, both as element_size
/// takes them, so that it follows the case, not a given fem.h (a convergence
/// study in fem.h refines both zones alike).
int coarse_factor(const FemOptions& o, const Scales& c) {
  if (o.coarse_factor > 0) return o.coarse_factor;
  const double ratio = automatic_h(o, c, c.pmax_rear) / automatic_h(o, c, c.pmax);
  return std::clamp(static_cast<int>(std::floor(ratio + 1e-9)), 1, 64);
}

/// The graded beam's junction, where the coarse zone ends, behind the
/// window's rear edge by ln(1/kJunctionAttenuation) / (the front's slowest
/// decay rate), at least kJunctionMinMargin and 10 coarse elements; on a whole
/// coarse element. A shift turns r fine elements there into one coarse one, a
/// small disturbance each time, and what of it reaches the load travels as
/// the front's waves, e^{p x1} with Re p < 0, decaying forward at least that
/// fast (measured at v = 1000 m/s, ω_r: a junction 10 m behind the window edge
/// moved the window's answer by 5e-5 of its max, 40 m by 1e-6). 0 (no coarse
/// zone) for a factor 1, a front that does not decay, or no room.
double coarse_length(const FemOptions& o, const BeamLayout& b, const Scales& c, int factor) {
  if (factor <= 1) return 0.0;
  const double hc = factor * b.h;
  if (!(c.decay_front > 1e-9)) return 0.0;
  const double margin =
      std::max({std::log(1.0 / kJunctionAttenuation) / c.decay_front, kJunctionMinMargin, 10 * hc});
  const double junction = b.x_start + o.x1_min - margin;
  return junction >= 10 * hc ? std::floor(junction / hc) * hc : 0.0;
}

/// The element order that runs: fem.element_order, or for 0 (automatic) 2
/// above kSpeedAnchor (moving_load.hpp, why), 1 below, with the note.
int element_order(const FemOptions& o, const Scales& c, FemSetup& s) {
  if (o.element_order > 0) return o.element_order;
  if (!(c.beta > kSpeedAnchor)) return 1;
  s.notes.push_back(fmt::format(
      "fem.element_order = 2 (auto): v/c_shear = {:.3g} > {:g}, where the two-node element's "
      "h^2 error grows; the three-node element's falls as h^4",
      c.beta, kSpeedAnchor));
  return 2;
}

/// Orders ≥ 2: the step also keeps max|p| v dt ≤ kPhasePerStep (moving_load.hpp).
double phase_limited_step(const MovingLoad& L, const Scales& c, double dt, FemSetup& s) {
  if (!(L.v > 0) || !(c.pmax > 0)) return dt;
  const double limit = kPhasePerStep / (c.pmax * L.v);
  if (!(limit < dt)) return dt;
  s.notes.push_back(
      fmt::format("Newmark's step {:.4g} s: max|p| v dt = {:g} for the element of order > 1 (the "
                  "shortest wave's phase per step)",
                  limit, kPhasePerStep));
  return limit;
}

/// The integrator that runs: the one asked for, or for "auto" Newmark (why:
/// moving_load.hpp, above kIdaShiftElements), with the note that says so.
Integrator chosen_integrator(const FemOptions& o, FemSetup& s) {
  if (o.integrator != Integrator::automatic) return o.integrator;
  s.notes.push_back(
      "fem.integrator = \"newmark\" (auto): a planned step count, the moving domain's shift at "
      "no cost, and the lower error per second on the paper's rail (docs/fem.md)");
  return Integrator::newmark;
}

}  // namespace

FemSetup plan(const Model& md, const MovingLoad& L, const FemOptions& options) {
  validate(md, L);
  check(options);
  FemSetup s;
  FemOptions o = options;
  o.integrator = s.integrator = chosen_integrator(options, s);
  const Scales c = wave_scales(md, L);
  s.deflection_scale = deflection_scale(md, L);
  const double T = L.omega > 0 ? 2 * M_PI / L.omega : 0.0;
  const int order = element_order(o, c, s);
  const double h = element_size(o, c, order, s);
  const double hn = h / order;  // the node spacing: what the load crosses
  const double front = buffer_length(c.decay_front, o.x1_max, "front", s);
  const double rear = buffer_length(c.decay_rear, -o.x1_min, "rear", s);
  const double La = absorb_length(o, c, s);
  const double a_max = absorb_strength(o, md, La, s);
  const double t_travel = travel_time(o, md, L, s);
  const double window_time = sampling(o, L, hn, T, s);
  const int nsamples = o.periods * s.samples_per_period;
  double dt = o.dt;
  if (std::isnan(dt)) {
    dt = automatic_step(md, L, hn, T, s);
    if (order > 1) dt = phase_limited_step(L, c, dt, s);
  }
  check_time_step(o, md, L.v, dt, t_travel, window_time, T);
  time_grid(o, dt, t_travel, nsamples, s);
  check_ramp_and_export(o, hn, nsamples, s);

  BeamLayout& b = s.layout;
  b.h = h;
  b.element_order = order;
  b.absorb_length = La;
  b.absorb_strength = a_max;
  b.ramp = std::isnan(o.ramp) ? std::max(0.25 * t_travel, 1e-9) : o.ramp;
  b.linear_load_split = o.defect == Defect::linear_load_split;
  b.x_start = La + rear;
  // A graded beam (if the domain moves) shifts by whole coarse elements.
  const int factor = coarse_factor(o, c);
  const double graded = coarse_length(o, b, c, factor);
  b.shift_elements = domain_shift(o, L, h, L.v * s.t_end, graded > 0 ? factor : 1, s);
  const bool moving = b.shift_elements > 0;
  if (moving && graded > 0) {
    b.coarse_factor = factor;
    b.coarse_length = graded;
    s.notes.push_back(fmt::format(
        "fem.coarse_factor = {}{}: the rear {:.4g} m (from {:.4g} m behind the load) in elements "
        "of {:.4g} m; the junction {:.4g} m behind the window, over which the front decays by at "
        "least {:g}",
        factor, o.coarse_factor > 0 ? "" : " (auto)", graded, b.x_start - graded, factor * h,
        b.x_start + o.x1_min - graded, kJunctionAttenuation));
  }
  const double La_front = front_absorb_length(o, md, L, c, La, moving, s);
  if (La_front < La) b.absorb_length_front = La_front;
  // A moving beam carries the load across one shift length (plus one element:
  // Newmark shifts at the first step past the crossing, up to v dt late).
  const double run = moving ? (b.shift_elements + 1) * h : L.v * s.t_end;
  const double length = beam_length(o, La, La_front, rear, front, run);
  const double ne = std::ceil(length / h - 1e-9);
  b.length = ne * h;
  check_size_and_work(o, ne, length, s);
  s.work = planned_work(s, o.integrator);
  if (s.work.predicted_seconds > kLongRunSeconds)
    s.warnings.push_back(fmt::format(
        "a long run: predicted ~{:.0f} s of FE time ({:.0f} DOFs × ~{:.3g} steps at the measured "
        "{:g} ns per planned DOF-step, {})",
        s.work.predicted_seconds, s.work.dofs, s.work.steps,
        seconds_per_planned_dof_step(o.integrator, b.element_order) * 1e9,
        to_string(o.integrator)));
  return s;
}

PlannedWork planned_work(const FemSetup& s, Integrator integrator) {
  PlannedWork w;
  w.dofs = 2.0 * static_cast<double>(layout_nodes(s.layout));
  w.steps = s.dt > 0 ? s.t_end / s.dt : 0.0;
  w.predicted_seconds =
      w.dofs * w.steps * seconds_per_planned_dof_step(integrator, s.layout.element_order);
  return w;
}

namespace {

/// Output times: the sampling window, plus the whole run when histories are asked for.
std::vector<double> output_times(const FemOptions& o, const FemSetup& s) {
  const int nsamples = o.periods * s.samples_per_period;
  std::vector<double> outputs;
  const double step_out = s.sample_dt > 0 ? s.sample_dt : s.dt;
  if (!o.history_x.empty() || !o.history_x1.empty()) {
    // on the travel step grid (Newmark observes only at its steps)
    const long stride = std::max(1L, std::lround(step_out / s.dt));
    for (long k = stride; static_cast<double>(k) * s.dt < s.t_sample - 1e-9 * s.dt; k += stride)
      outputs.push_back(static_cast<double>(k) * s.dt);
  }
  for (int k = 0; k < nsamples; ++k) {
    // On the Newmark grid when dt ≤ sample_dt (plan() makes t_sample and sample_dt
    // whole numbers of steps); interpolated by Newmark otherwise.
    outputs.push_back(s.sample_dt > 0 ? s.t_sample + k * s.sample_dt : s.t_sample);
    if (s.sample_dt == 0) break;
  }
  return outputs;
}

}  // namespace

WaveFilter wave_filter(double sigma) {
  WaveFilter f;
  f.sigma = sigma;
  if (!(sigma > 0)) return f;
  double g0 = 0, g2 = 0, g4 = 0;
  for (int i = -8; i <= 8; ++i) {
    const double u = 0.5 * i, g = std::exp(-0.5 * u * u);
    f.u.push_back(u);
    g0 += g, g2 += g * u * u, g4 += g * u * u * u * u;
  }
  // a g0 + b g2 = 1, a g2 + b g4 = 0
  const double det = g0 * g4 - g2 * g2, a = g4 / det, b = -g2 / det;
  for (const double u : f.u) f.w.push_back(std::exp(-0.5 * u * u) * (a + b * u * u));
  return f;
}

namespace {

/// What the integrators call at each output time: histories, the exported
/// nodal history, and the moving-frame fit of Φ, Ψ, M, V.
class Observer {
 public:
  Observer(const Model& md, const MovingLoad& L, const FemOptions& o, const FemSetup& s,
           const FeBeam& beam, History& history)
      : md_(md),
        o_(o),
        s_(s),
        beam_(beam),
        history_(history),
        x1_(window_points(o)),
        fit_(x1_.size(), L.omega),
        u_(beam.dofs()),
        filter_(wave_filter(o.wave_filter * s.layout.h)) {}

  void operator()(double t, const double* u) {
    std::copy(u, u + beam_.dofs(), u_.data());
    record_histories(t);
    if (t < s_.t_sample - 1e-9 * s_.dt) return;
    const double xl = beam_.load_position(t);
    if (o_.export_history) export_nodes(t, xl);
    for (std::size_t j = 0; j < x1_.size(); ++j) {
      // x1 = 0 is taken as the front-side limit 0⁺, as in the closed form.
      const double x = xl + x1_[j] + (x1_[j] == 0.0 ? 1e-9 * s_.layout.h : 0.0);
      double q[4] = {0, 0, 0, 0};
      if (filter_.sigma > 0 && std::abs(x1_[j]) >= filter_.u.back() * filter_.sigma) {
        for (std::size_t i = 0; i < filter_.u.size(); ++i) {  // the kernel stays off the load
          double qi[4];
          quantities(x + filter_.sigma * filter_.u[i], qi);
          for (int k = 0; k < 4; ++k) q[k] += filter_.w[i] * qi[k];
        }
      } else {
        quantities(x, q);
      }
      fit_.add(t, j, q);
    }
  }

  /// Φ, Ψ, M, V at x from the nodal vector.
  void quantities(double x, double* q) const {
    const auto f = beam_.field(u_, x);
    // V = k'AG(θ − w') + N w' = −k'AG γ + N w' (eq 16), γ recovered at midpoints
    q[0] = f.w;
    q[1] = f.theta;
    q[2] = md_.EI() * f.dtheta;
    q[3] = -md_.kAG() * f.gamma + md_.N * f.dw;
  }

  std::vector<SteadyPoint> steady_state() const {
    std::vector<SteadyPoint> points;
    for (std::size_t j = 0; j < x1_.size(); ++j) {
      const auto q = fit_.result(j);
      points.push_back({x1_[j], q[0], q[1], q[2], q[3]});
    }
    return points;
  }

 private:
  void record_histories(double t) {
    if (o_.history_x.empty() && o_.history_x1.empty()) return;
    history_.t.push_back(t);
    history_.fixed.resize(o_.history_x.size());
    history_.moving.resize(o_.history_x1.size());
    for (std::size_t i = 0; i < o_.history_x.size(); ++i)
      history_.fixed[i].push_back(beam_.field(u_, o_.history_x[i]).w);
    for (std::size_t i = 0; i < o_.history_x1.size(); ++i)
      history_.moving[i].push_back(beam_.field(u_, beam_.load_position(t) + o_.history_x1[i]).w);
  }
  /// The nodes within 4 node spacings of the window, at their fixed-frame x:
  /// node i of the line x = i h/p (a moving beam's fine nodes stand on it too).
  void export_nodes(double t, double xl) {
    const double h = s_.layout.h / s_.layout.element_order;
    const long i0 = static_cast<long>(std::floor((xl + o_.x1_min) / h)) - 4;
    const long i1 = static_cast<long>(std::ceil((xl + o_.x1_max) / h)) + 4;
    for (long i = i0; i <= i1; ++i) {
      const int k = beam_.node_at(static_cast<double>(i) * h - beam_.origin());
      if (k >= 0)
        history_.nodes.push_back({t, static_cast<double>(i) * h, u_(2 * k), u_(2 * k + 1)});
    }
  }

  const Model& md_;
  const FemOptions& o_;
  const FemSetup& s_;
  const FeBeam& beam_;
  History& history_;
  const std::vector<double> x1_;
  PeriodFit<4> fit_;
  Vector u_;
  WaveFilter filter_;
};

using Progress = std::function<void(double)>;

/// A moving beam's shift, due when the load has crossed its shift length:
/// moves each of `states` (nodal vectors of beam.dofs() values) and the beam.
/// Returns whether it shifted.
bool shift_if_due(FeBeam& beam, double t, double& due, std::initializer_list<double*> states) {
  if (t < due * (1 - 1e-12)) return false;
  const int e = beam.layout().shift_elements;
  for (double* x : states) beam.shift_state(x, e);
  beam.shift(e);
  due = beam.next_shift_time(t);
  return true;
}

void run_newmark(FeBeam& beam, const FemOptions& o, const FemSetup& s,
                 const std::vector<double>& outputs, Observer& observe, const Progress& progress,
                 FemStats& stats) {
  double due = beam.next_shift_time(0.0);
  const NewmarkProblem problem{beam.M(), beam.C(), beam.K(),
                               [&](double t, Vector& out) { beam.load_vector(t, out); },
                               [&](double t, Vector& u, Vector& v, Vector& a) {
                                 return shift_if_due(beam, t, due, {u.data(), v.data(), a.data()});
                               }};
  const auto st = integrate_newmark(
      problem, {s.dt, outputs.back(), o.rho_inf}, outputs,
      [&](double t, const Vector& u, const Vector&) { observe(t, u.data()); }, progress);
  stats.rho_inf = o.rho_inf;
  stats.steps = st.steps;
  stats.residual_evals = st.load_evals;
}

/// IDA from rest over `outputs`. A moving beam is integrated shift by shift:
/// IDA stops at each shift time, the state (u, u̇ and their derivatives) is
/// shifted, and IDA restarts there (IDAReInit, order 1, the last step size).
void integrate_ida(IdaSolver& solver, FeBeam& beam, const std::vector<double>& outputs,
                   Observer& observe, const Progress& progress, FemStats& stats) {
  const int n = beam.dofs();
  std::vector<double> y(2 * static_cast<std::size_t>(n), 0.0), yp(y.size(), 0.0), segment;
  double t0 = 0.0, step = 0.0;
  std::size_t next = 0;
  while (next < outputs.size()) {
    double due = beam.next_shift_time(t0);
    segment.clear();
    while (next < outputs.size() && outputs[next] <= due * (1 + 1e-12))
      segment.push_back(outputs[next++]);
    const bool shifts = next < outputs.size();  // the run goes on past this shift
    const std::size_t observed = segment.size();
    if (shifts && (segment.empty() || segment.back() < due)) segment.push_back(due);
    std::size_t k = 0;
    const IdaStats st = solver.solve(
        t0, y, yp, segment,
        [&](double t, const double* yt, const double* ypt) {
          if (k++ < observed) observe(t, yt);
          progress(t);
          if (k == segment.size()) {
            std::copy(yt, yt + y.size(), y.begin());
            std::copy(ypt, ypt + yp.size(), yp.begin());
          }
        },
        step);
    stats.steps += st.steps;
    stats.residual_evals += st.residual_evals;
    stats.jacobian_evals += st.jacobian_evals;
    stats.linear_setups += st.linear_setups;
    stats.nonlinear_iters += st.nonlinear_iters;
    stats.nonlinear_conv_fails += st.nonlinear_conv_fails;
    stats.error_test_fails += st.error_test_fails;
    if (!shifts) break;
    step = st.last_step;
    t0 = segment.back();
    shift_if_due(beam, t0, due, {y.data(), y.data() + n, yp.data(), yp.data() + n});
  }
}

/// IDA's error weights: constant global scales (not |y_i|), computed once;
/// zero on the velocities (no error test there). WRMS over 2n components
/// dilutes a local error by √(window DOFs/2n): the weights are scaled back so
/// the norm is an RMS over the x1 window, whatever the beam length.
std::vector<double> ida_weights(const Model& md, const FemOptions& o, const FemSetup& s, int n) {
  const double atol = std::isnan(o.atol) ? o.rtol * s.deflection_scale : o.atol;
  const double theta_scale = std::pow(md.ks / (4 * md.EI()), 0.25);  // rad per m of deflection
  const double window_dofs = 2.0 * (o.x1_max - o.x1_min) / s.layout.h;
  const double dilution = std::sqrt(2.0 * n / std::max(window_dofs, 1.0));
  std::vector<double> ewt(2 * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const double scale = (i % 2 == 0) ? s.deflection_scale : s.deflection_scale * theta_scale;
    const double tol = (i % 2 == 0) ? atol : atol * theta_scale;
    ewt[static_cast<std::size_t>(i)] = dilution / (o.rtol * scale + tol);
  }
  return ewt;
}

void run_ida(FeBeam& beam, const Model& md, const FemOptions& o, const FemSetup& s,
             const std::vector<double>& outputs, Observer& observe, const Progress& progress,
             FemStats& stats) {
  const FirstOrderBeam dae(beam);
  const int n = beam.dofs();
  // Progress from the residual's time: IDA reports through the travel too
  // (no output falls there), and the outputs — which set IDA's first step —
  // stay the run's own, so reporting never changes the result.
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    dae.residual(t, y, yp, r);
    progress(t);
  };
  auto jacobian = [&](double, double cj, const double*, const double*, double* values) {
    dae.jacobian(cj, values);
  };
  const std::vector<double> ewt_const = ida_weights(md, o, s, n);
  auto weights = [&](const double*, double* ewt) {
    std::copy(ewt_const.begin(), ewt_const.end(), ewt);
  };
  IdaOptions io;
  io.rtol = o.rtol;
  // No output falls in the travel, so IDA's step limit between outputs is the
  // run's: the work the plan allows (fem.work_limit DOF-steps), not IDA's
  // default 500 (nor a fixed 1e5, which stopped ξ = 0.005 at 2.68 of 3.58 s).
  io.max_steps_between_outputs =
      static_cast<long>(std::clamp(o.work_limit / static_cast<double>(n), 1e5, kMaxSteps));
  io.fast_vector_ops = o.ida_fast_vector_ops;
  // No max step: outputs are interpolated (IDA_NORMAL), so dense sampling does
  // not force small steps.
  std::unique_ptr<FirstOrderBeam::ReducedSolver> reduced;
  std::unique_ptr<IdaSolver> solver;
  if (o.ida_linear_solver == IdaLinearSolver::reduced) {
    reduced = std::make_unique<FirstOrderBeam::ReducedSolver>(dae);
    IdaSolver::LinearSolver linear{[&](double, double cj) { reduced->setup(cj); },
                                   [&](const double* b, double* x) { reduced->solve(b, x); }};
    solver = std::make_unique<IdaSolver>(dae.size(), residual, linear, weights, io);
  } else {
    solver = std::make_unique<IdaSolver>(dae.pattern(), residual, jacobian, weights, io);
  }
  stats.ida_linear_solver = to_string(o.ida_linear_solver);
  try {
    integrate_ida(*solver, beam, outputs, observe, progress, stats);
  } catch (const NumericalError& e) {
    if (std::string(e.what()).find("IDA_TOO_MUCH_WORK") == std::string::npos) throw;
    const bool at_cap = io.max_steps_between_outputs >= static_cast<long>(kMaxSteps);
    throw NumericalError(fmt::format(
        "{} — IDA took more than {} steps before the next output ({}): {}try fem.integrator = "
        "\"newmark\", whose step count is planned, or a coarser plan",
        e.what(), io.max_steps_between_outputs,
        at_cap ? fmt::format("the cap of {:g} steps", kMaxSteps)
               : fmt::format("fem.work_limit = {:g} DOF-steps over {} DOFs", o.work_limit, n),
        at_cap ? "" : "raise fem.work_limit, or "));
  }
}

}  // namespace

FemResult run_moving_load(const Model& md, const MovingLoad& L, const FemOptions& o) {
  FemResult res;
  res.setup = plan(md, L, o);
  const FemSetup& s = res.setup;
  FeBeam beam(with_defect(md, o.defect), L, s.layout);
  res.stats.dofs = beam.dofs();
  res.stats.integrator = to_string(s.integrator);
  const std::vector<double> outputs = output_times(o, s);
  Observer observe(md, L, o, s, beam, res.history);
  const double t_end = outputs.back();
  const bool tty = ::isatty(2);
  const auto start = std::chrono::steady_clock::now();
  double last_line = 0.0;
  // On a terminal one line rewritten in place (4 times a second); elsewhere
  // (a log, CI asked for it) a line every kProgressSeconds.
  const Progress progress = [&](double t) {
    if (!o.progress) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed - last_line < (tty ? 0.25 : kProgressSeconds)) return;
    last_line = elapsed;
    const double f = std::min(1.0, t / t_end);
    std::fprintf(stderr,
                 "%stbeam fem: t = %.4f / %.4f s (%3.0f %%), %.0f s elapsed, ~%.0f s left%s",
                 tty ? "\r" : "", t, t_end, 100.0 * f, elapsed, f > 0 ? elapsed * (1 - f) / f : 0.0,
                 tty ? "  " : "\n");
  };
  if (s.integrator == Integrator::newmark)
    run_newmark(beam, o, s, outputs, observe, progress, res.stats);
  else
    run_ida(beam, md, o, s, outputs, observe, progress, res.stats);
  if (o.progress && tty) std::fprintf(stderr, "\n");
  res.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  res.points = observe.steady_state();
  check_result(res, L);
  return res;
}

}  // namespace tbeam::fem
