// The closed form's tables (closed_form.hpp).
#include "tbeam/verify/closed_form.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/train_response.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/range.hpp"

namespace tbeam::verify {
namespace {

using analytic::cplx;

/// Points of `critical` and `resonance` (docs/verification.md, "Bounded work").
constexpr double kMaxDispersionPoints = 5e4;

/// Speeds must lie below the shear-wave and bar speeds (theory.md).
void check_speeds(const Model& m, const std::vector<double>& v, const char* field) {
  for (double x : v)
    if (!(x >= 0.0 && x < m.limit_speed()))
      throw InputError(
          field, fmt::format("{} m/s is outside the allowed range [0, {}) (shear-wave/bar speed)",
                             x, m.limit_speed()));
}

const analytic::Matrix2c& part_of(const analytic::Stiffness& K, StiffnessPart part) {
  switch (part) {
    case StiffnessPart::plus:
      return K.plus;
    case StiffnessPart::minus:
      return K.minus;
    case StiffnessPart::total:
      break;
  }
  return K.total;
}

}  // namespace

CsvTable response_table(const std::vector<analytic::ResponsePoint>& points) {
  CsvTable t({"x1", "Phi_re", "Phi_im", "Psi_re", "Psi_im", "M_re", "M_im", "V_re", "V_im"});
  for (const auto& p : points)
    t.add_row({p.x1, p.Phi.real(), p.Phi.imag(), p.Psi.real(), p.Psi.imag(), p.M.real(), p.M.imag(),
               p.V.real(), p.V.imag()});
  return t;
}

std::vector<analytic::ResponsePoint> response(const ResolvedCase& rc, const std::vector<double>& x1,
                                              ResponseMethod method) {
  if (method == ResponseMethod::wavenumber)
    return analytic::wavenumber_integral(rc.c.model, rc.load, rc.train, x1).points;
  return analytic::TrainSolution(rc.c.model, rc.load, rc.train, rc.formulation).sample(x1);
}

StiffnessTable stiffness_table(const ResolvedCase& rc, const std::vector<double>& vs,
                               StiffnessPart part, const SkippedRow& on_skipped,
                               const char* field) {
  check_speeds(rc.c.model, vs, field);
  StiffnessTable out{CsvTable({"v", "K11_re", "K11_im", "K12_re", "K12_im", "K21_re", "K21_im",
                               "K22_re", "K22_im", "det_re", "det_im"})};
  for (double v : vs) {
    try {
      const auto K = analytic::stiffness(rc.c.model, v, rc.load.omega, rc.formulation);
      const analytic::Matrix2c& k = part_of(K, part);
      const cplx det = k.determinant();
      out.table.add_row({v, k(0, 0).real(), k(0, 0).imag(), k(0, 1).real(), k(0, 1).imag(),
                         k(1, 0).real(), k(1, 0).imag(), k(1, 1).real(), k(1, 1).imag(), det.real(),
                         det.imag()});
    } catch (const NumericalError& e) {
      ++out.skipped;
      if (on_skipped) on_skipped(fmt::format("row v = {} skipped: {}", format_exact(v), e.what()));
    }
  }
  if (out.skipped == vs.size())
    throw NumericalError(
        fmt::format("every one of the {} rows was skipped (K singular at each "
                    "v; see the warnings above): nothing written",
                    vs.size()));
  return out;
}

CsvTable critical_table(const ResolvedCase& rc, const std::string& omega_range) {
  const auto ws = parse_range(omega_range, "--omega", kMaxDispersionPoints);
  for (double w : ws)
    if (!(w >= 0.0))
      throw InputError("--omega", fmt::format("{} rad/s is negative; allowed range [0, inf)", w));
  CsvTable t({"omega", "vcr"});
  const analytic::DispersionCurves curves(rc.c.model);
  for (double w : ws)
    for (const auto& p : curves.critical_velocities(w)) t.add_row({w, p.v});
  return t;
}

CsvTable resonance_table(const ResolvedCase& rc, const std::string& v_range, double omega_max) {
  if (!(omega_max >= 0.0)) throw InputError("--omega-max", "allowed range [0, inf)");
  const auto vs = parse_range(v_range, "--v", kMaxDispersionPoints);
  check_speeds(rc.c.model, vs, "--v");
  CsvTable t({"v", "omega_r"});
  const analytic::DispersionCurves curves(rc.c.model);
  for (double v : vs)
    for (const auto& p : curves.resonant_frequencies(v, omega_max)) t.add_row({v, p.omega});
  return t;
}

std::vector<double> critical_velocities(const ResolvedCase& rc, double omega, const char* field) {
  if (!(omega >= 0.0 && std::isfinite(omega)))
    throw InputError(field, fmt::format("{} rad/s is outside the allowed range [0, inf)", omega));
  std::vector<double> v;
  for (const auto& p : analytic::critical_velocities(rc.c.model, omega)) v.push_back(p.v);
  return v;
}

std::vector<double> resonant_frequencies(const ResolvedCase& rc, double v, double omega_max,
                                         const char* field_v, const char* field_omega_max) {
  if (!(omega_max >= 0.0))
    throw InputError(field_omega_max,
                     fmt::format("{} rad/s is outside the allowed range [0, inf]", omega_max));
  check_speeds(rc.c.model, {v}, field_v);
  std::vector<double> w;
  for (const auto& p : analytic::resonant_frequencies(rc.c.model, v, omega_max))
    w.push_back(p.omega);
  return w;
}

}  // namespace tbeam::verify
