// tbeam/verify/study.hpp — convergence studies: a sequence of verify runs in
// one parameter (h, rtol or dt), their observed orders, least-squares slopes,
// Richardson extrapolation / GCI of Re Φ(0) and of each quantity's RMS over
// the window, notes naming the error source that dominates where a quantity
// stops converging, and with formal orders the order gate
// (compare/order_gate.hpp; docs/verification.md, "Convergence studies",
// "Order verification"). The runs are tbeam's own (study_runner.hpp), emitted
// jobs' (study_emit.hpp) or another code's files (study_files.hpp).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tbeam/compare/convergence.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/compare/order_gate.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

/// The parameter a study refines: fem.h (mesh), fem.rtol (IDA), fem.dt (Newmark).
enum class StudyParameter { h, rtol, dt };
inline constexpr Choice<StudyParameter> kStudyParameters[] = {
    {"h", StudyParameter::h}, {"rtol", StudyParameter::rtol}, {"dt", StudyParameter::dt}};
/// "h", "rtol", "dt": the CSV column, the JSON key and the fem.* key.
inline const char* to_string(StudyParameter p) {
  return choice_name(kStudyParameters, p);
}
/// The parameter named `name`; InputError(field) if there is none.
StudyParameter study_parameter(const std::string& name, const std::string& field);

struct StudyRow {
  double param;
  std::array<double, compare::kQuantities> away, full;
  std::array<bool, compare::kQuantities> present;
  double functional_fe = 0, functional_exact = 0;
  double wall = 0;
  std::string integrator;  ///< "" for results not from tbeam fem
  double rho_inf = 1.0;    ///< Newmark only
  std::string source;      ///< the results file judged; "" for tbeam's own run
  /// The run's own verify verdict ("pass", "fail", "cannot_judge") and why it
  /// cannot be judged; a study with a run that cannot be judged cannot judge.
  std::string verdict = "pass", reason;
  /// Why each quantity cannot be judged in this run (empty: judged or not given);
  /// a run whose verdict is cannot_judge with none of these cannot be judged at all.
  std::array<std::string, compare::kQuantities> quantity_reason;
  /// Each quantity's RMS amplitude over the full window, FE and closed form
  /// (Richardson's functional per quantity; NaN when not known).
  std::array<double, compare::kQuantities> rms_fe{}, rms_exact{};
  /// Each quantity's steadiness floor, relative: for another code's file the
  /// fitted amplitude's change between the window's halves, for tbeam's run
  /// the start-up transient its planned travel leaves; NaN: not known.
  std::array<double, compare::kQuantities> floor{};
};

/// Orders need distinct parameter values; InputError(field) names a repeated one.
void require_distinct(std::vector<double> values, const std::string& field);
/// A study row from a verify run in `param` (h, rtol or dt).
StudyRow study_row(const struct VerifyRun& run, StudyParameter param);
/// A study row from a verify run at the parameter value `value` (another
/// code's file: given, or stated by the file; NaN when not known).
StudyRow study_row_at(const struct VerifyRun& run, double value);
/// A study row from a verify JSON; InputError naming `origin` if a key is missing.
StudyRow row_from_json(const nlohmann::json& j, StudyParameter param, const std::string& origin);

struct Study {
  StudyParameter param = StudyParameter::h;
  std::vector<StudyRow> rows;  ///< coarsest first
  std::vector<double> p;       ///< the parameter values
  std::array<std::vector<double>, compare::kQuantities> away, orders;
  std::vector<double> full, full_orders;  ///< Φ on the full window
  std::vector<std::string> notes;
  std::optional<compare::Richardson> richardson;
  double exact = 0;  ///< the closed-form Re Φ(0)
  /// Per quantity, Richardson on its RMS amplitude (three finest runs).
  std::array<std::optional<compare::Richardson>, compare::kQuantities> rms_richardson;
  /// With formal orders: the order gate's judgement (cannot judge, naming the
  /// run, when a run cannot be judged).
  std::optional<compare::OrderGateOptions> order_options;
  std::optional<compare::OrderGateResult> order;
};

/// The rows sorted coarse to fine and analysed; with `order` the order gate.
Study analyse_study(std::vector<StudyRow> rows, StudyParameter param,
                    const std::optional<compare::OrderGateOptions>& order = {});
/// The study's verdict: the order gate's when formal orders were given, else
/// cannot_judge when a run, or a quantity of one, cannot be judged, else pass
/// (reported, not judged: a run that failed the gate is a row like any other).
compare::Verdict study_verdict(const Study& s);
/// True when row `r` cannot be judged at all: a whole-run reason, not one
/// quantity's (that quantity alone then cannot be judged in the study).
bool whole_run_cannot_judge(const StudyRow& r);
/// The table, the notes and the Richardson line, as `tbeam converge` prints them.
std::string study_table(const Study& s);
nlohmann::json study_json(const Study& s);
/// The --csv contract: param,Phi_away,Psi_away,M_away,V_away,Phi_full,functional_fe,wall_seconds.
void write_study_csv(const Study& s, const std::string& path);
/// `converge --junit`: one test case per quantity given a formal order (the
/// observed order in the message), one per run that cannot be judged.
std::string study_junit(const Study& s, const std::string& case_name);
/// The names write_study_dir creates.
std::vector<std::string> study_dir_files();
/// convergence.csv, convergence.json and the log-log plot in `dir`; the warnings.
std::vector<std::string> write_study_dir(const Study& s, const std::string& dir);

}  // namespace tbeam::verify
