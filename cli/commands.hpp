// cli/commands.hpp — the tbeam subcommands. Each parses what its flags say,
// checks its output paths, makes one call into the library, prints or writes
// what the call returned, and returns its exit code (verify/exit_code.hpp);
// main() maps the exceptions (InputError 2, NumericalError 3, IoError 4).
//
// Each subcommand's one call into the library:
//   summary      verify::summarize (and, with --out, verify::write_paper_figures)
//   response     verify::response
//   stiffness    verify::stiffness_table
//   critical     verify::critical_table
//   resonance    verify::resonance_table
//   fem          fem::run_moving_load (on the plan fem::plan made, announced first)
//   verify       verify::run_verify_reported
//   converge     verify::run_study (with --emit: verify::emit_study)
//   collect      verify::collect_study (a sweep directory: verify::collect_sweep)
//   figures      verify::write_paper_figures
//   sweep        verify::run_sweep_local (--emit: verify::write_sweep; --dry-run:
//                verify::plan_sweep)
//   sweep-point  verify::run_sweep_point
//   export       verify::export_calculix
//   keys         verify::case_keys_text / verify::case_keys_markdown
// Besides that call a command uses the library's checks of its inputs
// (verify::resolve, core's check_output_*) and its formatters of what the
// call returned (verify::verify_table, verify::study_table, …).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbeam/compare/order_gate.hpp"
#include "tbeam/verify/closed_form.hpp"
#include "tbeam/verify/exit_code.hpp"
#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::cli {

using verify::ExitCode;
using verify::fem_json;
using verify::fem_options;
using verify::resolve;
using verify::resolve_text;
using verify::ResolvedCase;

/// (flag, dir/name) for each name a command writes into a directory given by
/// `flag`, for check_distinct_paths.
std::vector<std::pair<std::string, std::string>> files_in(const std::string& flag,
                                                          const std::string& dir,
                                                          const std::vector<std::string>& names);

struct CaseArgs {
  std::string case_path;
  std::vector<std::string> sets;
  std::string csv = "-";
};

/// Every case key (`tbeam keys`), as text or as docs/case-files.md.
ExitCode cmd_keys(bool markdown);

ExitCode cmd_response(const CaseArgs& a, const std::string& x1_range,
                      verify::ResponseMethod method);
ExitCode cmd_stiffness(const CaseArgs& a, const std::string& v_range, verify::StiffnessPart part);
ExitCode cmd_critical(const CaseArgs& a, const std::string& omega_range);
ExitCode cmd_resonance(const CaseArgs& a, const std::string& v_range, double omega_max);
ExitCode cmd_summary(const CaseArgs& a, const std::string& out_dir, const std::string& x1_range);
/// `tbeam fem`'s flags.
struct FemArgs {
  std::string x1;  ///< --x1; empty = the case's fem.x1_* keys
  std::string json, history, history_x, history_x1, export_history;
  bool dry_run = false;  ///< --dry-run: print the plan (every choice and its reason), run nothing
};
int cmd_fem(const CaseArgs& a, const FemArgs& f);
/// Before an FE run, on stderr: its warnings and one line with its size and
/// predicted FE time.
void announce_plan(const fem::FemSetup& s);
/// Progress lines of FE runs: unless CI is set, or when TBEAM_PROGRESS=1.
bool progress_wanted();
/// `tbeam verify`: exit 0 when every quantity passes the gate, 1 when any fails.
ExitCode cmd_verify(const CaseArgs& a, const std::string& json_path, const std::string& out_dir,
                    const std::string& fe_results, const std::string& junit_path);
/// `tbeam converge`'s flags: one of h, rtol, dt (comma-separated values or ranges).
struct StudyArgs {
  std::string h, rtol, dt;
  int jobs = 1;
  std::string emit, json, out;
  std::string fe_results;              ///< another code's files, one per run
  std::string study_dir;               ///< a deck family's directory (export calculix --h/--dt)
  std::string param_given;             ///< `collect DIR --study h|dt`: a sweep's order map
  bool jobs_given = false;             ///< --jobs was given (it has no effect on files)
  bool param_given_converge = false;   ///< converge's --param was given
  bool collect_outputs_given = false;  ///< collect's --json, --out, --map or --param was given
  std::string param = "h";   ///< with --fe-results and no list: the parameter the files state
  std::string formal_order;  ///< "2" or "Phi=2,M=1": judge the orders (exit 0/1/3)
  double order_band = compare::kDefaultOrderBand;
  std::string junit;
};
ExitCode cmd_converge(const CaseArgs& a, const StudyArgs& s);
/// `tbeam collect`: the study from run_*.json files written by emitted jobs.
/// `tbeam collect DIR --study h --formal-order P`: a sweep's order map.
ExitCode cmd_collect_sweep_orders(const std::string& dir, const StudyArgs& study);
ExitCode cmd_collect(const std::string& dir, verify::StudyParameter param,
                     const std::string& json_path, const std::string& out_dir,
                     const StudyArgs& study);
ExitCode cmd_figures(const CaseArgs& a, const std::string& out_dir, bool plots);

/// `tbeam export calculix`: DIR/<name>.inp and DIR/<name>.tbeam.json.
int cmd_export_calculix(const CaseArgs& a, const std::string& dir, const std::string& name,
                        bool section_forces, const std::string& h_list = {},
                        const std::string& dt_list = {});

/// `tbeam sweep`'s flags (docs/sweeps.md).
struct SweepArgs {
  std::vector<std::string> grids;
  std::string points, fe_results_pattern, out, emit, map;
  std::string what = to_string(verify::SweepWhat::verify);
  int jobs = 1;
  double point_timeout = 0.0, budget = 0.0;
  bool dry_run = false, retry = false;
};
/// `tbeam sweep`: exit 0 when every point passed, 1 when one failed the gate,
/// 3 when one could not be judged or did not finish, 130 when interrupted.
ExitCode cmd_sweep(const CaseArgs& a, const SweepArgs& s);
/// `tbeam sweep-point DIR N` (one line of jobs.txt, one Slurm array task):
/// exit 0 when the point's result is recorded, whatever the point's verdict.
/// N is the text given: a whole number naming one of the sweep's points.
ExitCode cmd_sweep_point(const std::string& dir, const std::string& index, bool retry);
/// `tbeam collect DIR` of a sweep directory: the outputs, exit as cmd_sweep.
ExitCode cmd_collect_sweep(const std::string& dir, const std::string& map);

/// Each warning on stderr as "tbeam: warning: …".
void print_warnings(const std::vector<std::string>& warnings);
/// verify::write_paper_figures into `dir`, its skipped points and a failed
/// rendering reported on stderr; the files written.
std::vector<std::string> write_figures(const ResolvedCase& rc, const std::string& dir, bool plots);

}  // namespace tbeam::cli
