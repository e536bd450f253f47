// tbeam/verify/verification.hpp — "verify this case": the FE steady state
// (tbeam's own run, or another code's history file) against the closed form,
// judged by the gate, and the reports of it (JSON, text table, Markdown).
//
// Nothing here prints: warnings are returned, tables are returned as text;
// the CLI prints and maps the verdict to an exit code.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tbeam/compare/sensitivity.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/interop/fe_history.hpp"
#include "tbeam/verify/exit_code.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

struct VerifyRequest {
  std::string fe_results;  ///< another code's history file; empty: run tbeam's FE model
  /// Another code's history in memory (interop/history_arrays.hpp), judged as
  /// a file of it would be; `fe_results` then names it in the reports.
  std::optional<interop::ExternalHistory> fe_history;
  std::optional<fem::FemOptions> options;  ///< replaces the case's [fem] section (studies)
  fem::ProgressSink* progress = nullptr;   ///< the FE run reports here (nullptr: not at all)
  /// Called with the FE plan before the run starts: its size, predicted time
  /// and warnings (a long or doubtful run is announced, not explained
  /// afterwards). Without it the warnings are returned in VerifyRun::warnings.
  std::function<void(const fem::FemSetup&)> on_plan;
};

struct VerifyRun {
  compare::Verification v;
  compare::GateOptions gate;
  nlohmann::json fem;                 ///< run statistics (ours) or the external file's description
  std::string source;                 ///< "tbeam fem (ida, …)" or the external file
  std::vector<std::string> warnings;  ///< from planning the FE run
  /// "" when the run was judged (or had nothing to judge); "numerical_error"
  /// or "cannot_judge" when run_verify_reported turned the exception that
  /// ended it into a cannot_judge verdict.
  std::string error_kind;
  /// The compare.* settings this verdict was reached under that differ from
  /// their documented defaults: the gate's, and for another code's file also
  /// how it was read (compare.x_start, periods, t_min).
  std::vector<std::string> non_default;
  /// What this case can detect (compare/sensitivity.hpp): each physical input
  /// wrong by 1 % and 3 %, on the gated quantities; absent when nothing was judged.
  std::optional<compare::CaseSensitivity> sensitivity;
};

/// The sentence naming the inputs whose 3 % error this case can and cannot
/// detect (the table's and the report's line); empty without a sensitivity.
std::string detectability_line(const VerifyRun& r);

/// One cross-validation. With nothing to judge (e.g. no load) the FE run is
/// not made and the verdict is cannot_judge with the reason.
VerifyRun run_verify(const ResolvedCase& rc, const VerifyRequest& request = {});

/// run_verify, with numerical trouble reported instead of thrown: a
/// NumericalError (singular K, an FE run that failed) or CannotJudge (a file
/// too short to judge) becomes a cannot_judge verdict whose reason is the
/// error's message and whose error_kind names it, so that the JSON and JUnit
/// reports exist for every verdict. Bad input (InputError) is still thrown.
VerifyRun run_verify_reported(const ResolvedCase& rc, const VerifyRequest& request = {});

/// The exit code of a verify run's verdict: ok (pass), gate_failed (fail),
/// cannot_judge.
ExitCode exit_code(const VerifyRun& r);
/// The exit code of a verdict (a run's, or a study's): ok, gate_failed, cannot_judge.
ExitCode exit_code(compare::Verdict verdict);

/// VerifyRun::non_default, "compare.tol_Phi = 0.05 (default 0.01)" each;
/// empty under the defaults.
std::vector<std::string> non_default_gate(const VerifyRun& r);

/// The JSON of `tbeam verify --json` (keys are a contract: add, never rename).
nlohmann::json verify_json(const ResolvedCase& rc, const VerifyRun& r);
/// The text after "RESULT: ".
std::string result_line(const VerifyRun& r);
/// The table `tbeam verify` prints.
std::string verify_table(const ResolvedCase& rc, const VerifyRun& r);
/// `verify --junit`: JUnit XML, one test suite for the case and one test case
/// per quantity (failure: failed the gate; error: cannot judge; skipped: not
/// given), each with its figures in the message, for CI systems' test reports.
std::string verify_junit(const ResolvedCase& rc, const VerifyRun& r);
/// The names write_report creates in its directory (for the callers' checks).
std::vector<std::string> report_files();
/// report.md, fe.csv, corrected.csv, paper.csv, verify.json and the plots in
/// `dir`; returns the warnings (e.g. plots not rendered).
std::vector<std::string> write_report(const ResolvedCase& rc, const VerifyRun& r,
                                      const std::string& dir);

}  // namespace tbeam::verify
