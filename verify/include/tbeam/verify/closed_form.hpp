// tbeam/verify/closed_form.hpp — the closed form's tables, as `tbeam
// response`, `stiffness`, `critical` and `resonance` write them: the response
// (eq 26, or the independent wavenumber integral), K(v) (eqs 21–23), and the
// undamped critical velocities and resonant frequencies (theory.md).
//
// Nothing here prints: a row that cannot be computed is reported to the
// caller's `on_skipped`; the tables are returned for the caller to write.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tbeam/analytic/response.hpp"
#include "tbeam/core/options.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

/// How `tbeam response` computes: the closed form (eq 26, the case's
/// formulation) or the wavenumber integral of eqs (5)–(6), no roots, no K.
enum class ResponseMethod { closed, wavenumber };
inline constexpr Choice<ResponseMethod> kResponseMethods[] = {
    {"closed", ResponseMethod::closed}, {"wavenumber", ResponseMethod::wavenumber}};
inline const char* to_string(ResponseMethod m) {
  return choice_name(kResponseMethods, m);
}

/// Which stiffness `tbeam stiffness` tabulates: K (eq 23), the front
/// half-beam's K⁺ (eq 21) or the rear's K⁻ (eq 22).
enum class StiffnessPart { total, plus, minus };
inline constexpr Choice<StiffnessPart> kStiffnessParts[] = {{"total", StiffnessPart::total},
                                                            {"plus", StiffnessPart::plus},
                                                            {"minus", StiffnessPart::minus}};
inline const char* to_string(StiffnessPart p) {
  return choice_name(kStiffnessParts, p);
}

/// x1,Phi_re,Phi_im,Psi_re,Psi_im,M_re,M_im,V_re,V_im — the response CSV's
/// columns (a contract: `response`, `summary --out`, `fem`).
CsvTable response_table(const std::vector<analytic::ResponsePoint>& points);

/// The response at `x1` by `method`; the wavenumber integral throws
/// InputError without damping and NumericalError past its work budget.
std::vector<analytic::ResponsePoint> response(const ResolvedCase& rc, const std::vector<double>& x1,
                                              ResponseMethod method);

/// One text per row left out (why K could not be computed there).
using SkippedRow = std::function<void(const std::string&)>;

struct StiffnessTable {
  CsvTable table;           ///< v,K11_re,K11_im,…,K22_im,det_re,det_im
  std::size_t skipped = 0;  ///< rows left out: K singular there
};
/// `part` of K(v) at the case's ω for each speed `v` (InputError("--v")
/// outside [0, the limit speed)). A speed where K is singular is left out
/// and reported to `on_skipped` ("row v = … skipped: why"); NumericalError
/// when every row was.
StiffnessTable stiffness_table(const ResolvedCase& rc, const std::vector<double>& v,
                               StiffnessPart part, const SkippedRow& on_skipped,
                               const char* field = "--v");

/// omega,vcr: every critical velocity of the undamped system at each ω ≥ 0
/// of `omega_range` (FROM:TO:STEP, core/range.hpp; InputError("--omega")).
/// Each point walks the dispersion branches: the range is bounded
/// (docs/verification.md, "Bounded work").
CsvTable critical_table(const ResolvedCase& rc, const std::string& omega_range);

/// v,omega_r: every resonant frequency in [0, omega_max] of the undamped
/// system at each speed of `v_range` (InputError("--omega-max"),
/// InputError("--v"); bounded as critical_table's).
CsvTable resonance_table(const ResolvedCase& rc, const std::string& v_range, double omega_max);

/// Every critical velocity of the undamped system at ω ≥ 0, ascending
/// (InputError(field) for a negative or non-finite ω): critical_table's row.
std::vector<double> critical_velocities(const ResolvedCase& rc, double omega, const char* field);

/// Every resonant frequency in [0, omega_max] of the undamped system at speed
/// v, ascending (InputError(field_v) outside [0, the limit speed),
/// InputError(field_omega_max) below 0): resonance_table's row.
std::vector<double> resonant_frequencies(const ResolvedCase& rc, double v, double omega_max,
                                         const char* field_v, const char* field_omega_max);

}  // namespace tbeam::verify
