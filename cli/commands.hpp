// cli/commands.hpp — the tbeam subcommands. Each returns a process exit code:
// 0 success, 1 gate failed, 2 bad input (InputError), 3 numerical trouble or
// cannot judge (NumericalError), 4 I/O (IoError); main() maps the exceptions.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/study.hpp"

namespace tbeam::cli {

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
/// The files write_paper_figures creates (CSV always, PNG with plots).
std::vector<std::string> paper_figure_files();

struct CaseArgs {
  std::string case_path;
  std::vector<std::string> sets;
  std::string csv = "-";
};

/// Every case key (`tbeam keys`), as text or as docs/case-files.md.
int cmd_keys(bool markdown);

int cmd_response(const CaseArgs& a, const std::string& x1_range, const std::string& method);
/// part: "total" (K, eq 23), "plus" (K⁺, eq 21) or "minus" (K⁻, eq 22).
int cmd_stiffness(const CaseArgs& a, const std::string& v_range, const std::string& part);
int cmd_critical(const CaseArgs& a, const std::string& omega_range);
int cmd_resonance(const CaseArgs& a, const std::string& v_range, double omega_max);
int cmd_summary(const CaseArgs& a, const std::string& out_dir, const std::string& x1_range);
/// `tbeam fem`'s flags.
struct FemArgs {
  std::string x1;  ///< --x1; empty = the case's fem.x1_* keys
  std::string json, history, history_x, history_x1, export_history;
};
int cmd_fem(const CaseArgs& a, const FemArgs& f);
/// Before an FE run, on stderr: its warnings and one line with its size and
/// predicted FE time.
void announce_plan(const fem::FemSetup& s);
/// Progress lines of FE runs: unless CI is set, or when TBEAM_PROGRESS=1.
bool progress_wanted();
/// `tbeam verify`: exit 0 when every quantity passes the gate, 1 when any fails.
int cmd_verify(const CaseArgs& a, const std::string& json_path, const std::string& out_dir,
               const std::string& fe_results, const std::string& junit_path);
/// `tbeam converge`'s flags: one of h, rtol, dt (comma-separated values or ranges).
struct StudyArgs {
  std::string h, rtol, dt;
  int jobs = 1;
  std::string emit, json, out;
};
int cmd_converge(const CaseArgs& a, const StudyArgs& s);
/// `tbeam collect`: the study from run_*.json files written by emitted jobs.
int cmd_collect(const std::string& dir, verify::StudyParameter param, const std::string& json_path,
                const std::string& out_dir);
int cmd_figures(const CaseArgs& a, const std::string& out_dir, bool plots);

/// `tbeam export calculix`: DIR/<name>.inp and DIR/<name>.tbeam.json.
int cmd_export_calculix(const CaseArgs& a, const std::string& dir, const std::string& name,
                        bool section_forces);

/// `tbeam sweep`'s flags (docs/sweeps.md).
struct SweepArgs {
  std::vector<std::string> grids;
  std::string points, what = "verify", fe_results_pattern, out, emit, map;
  int jobs = 1;
  double point_timeout = 0.0, budget = 0.0;
  bool dry_run = false, retry = false;
};
/// `tbeam sweep`: exit 0 when every point passed, 1 when one failed the gate,
/// 3 when one could not be judged or did not finish, 130 when interrupted.
int cmd_sweep(const CaseArgs& a, const SweepArgs& s);
/// `tbeam sweep-point DIR N` (one line of jobs.txt, one Slurm array task):
/// exit 0 when the point's result is recorded, whatever the point's verdict.
/// N is the text given: a whole number naming one of the sweep's points.
int cmd_sweep_point(const std::string& dir, const std::string& index, bool retry);
/// `tbeam collect DIR` of a sweep directory: the outputs, exit as cmd_sweep.
int cmd_collect_sweep(const std::string& dir, const std::string& map);

/// Writes the data of the paper's Figs 5–12 as CSV into out_dir and, if
/// `plots`, renders PNGs with plots/paper_figures.py. Returns the files written.
std::vector<std::string> write_paper_figures(const ResolvedCase& rc, const std::string& out_dir,
                                             bool plots);

}  // namespace tbeam::cli
