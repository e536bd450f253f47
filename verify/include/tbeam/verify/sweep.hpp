// tbeam/verify/sweep.hpp — cross-validation campaigns: `tbeam verify` (or
// `tbeam fem`) over a grid of case values, crash-safe and resumable, run here
// or on GNU parallel / Slurm, and the outputs people read (docs/sweeps.md).
//
// A sweep lives in one directory:
//   manifest.json        the base case, the axes, every point (its keys, its
//                        case file, its planned cost, or why it cannot run)
//   points/pNNNNN.toml   the point's full case (the base with its values set)
//   points/pNNNNN.json   its result, written atomically when the point ends
//   points/pNNNNN.log    the point's own output (stdout and stderr)
//   jobs.txt             one command a line (`tbeam sweep-point DIR N`), for
//                        GNU parallel; sweep.sbatch, a Slurm array script
//   results.csv/json, report.md, map_*.png   from `tbeam collect DIR`
// Each point runs as its own `tbeam verify` process under a time limit, so a
// crash, a hang or a failed point is recorded as such and the sweep goes on;
// a point whose result file exists is finished and never run again.
#pragma once

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbeam/compare/order_gate.hpp"
#include "tbeam/core/options.hpp"
#include "tbeam/verify/exit_code.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/sweep_status.hpp"

namespace tbeam::verify {

/// What each point runs: the full cross-validation, or the FE side alone.
enum class SweepWhat { verify, fem };
inline constexpr Choice<SweepWhat> kSweepWhat[] = {{"verify", SweepWhat::verify},
                                                   {"fem", SweepWhat::fem}};
inline const char* to_string(SweepWhat w) {
  return choice_name(kSweepWhat, w);
}
/// The manifest's "what" (read_manifest checked it is one of kSweepWhat).
SweepWhat sweep_what(const nlohmann::json& manifest);

/// At most this many points: each is a process and three files (docs/sweeps.md
/// gives what that many take).
inline constexpr std::size_t kMaxSweepPoints = 10000;

struct SweepRequest {
  std::string case_path;
  std::vector<std::string> sets;   ///< --set overrides of the base case
  std::vector<std::string> grids;  ///< --grid KEY=V1,V2,… or KEY=FROM:TO:STEP (a product)
  std::string points_csv;          ///< --points: one point a row, columns named by case keys
  SweepWhat what = SweepWhat::verify;
  /// --fe-results-pattern: another code's file per point; {index} and
  /// {section.key} are replaced by the point's index and values.
  std::string fe_results_pattern;
  double point_timeout = 0.0;  ///< --point-timeout [s]; 0: none
  double budget = 0.0;         ///< --budget [s]: points predicted longer are not run; 0: none
  std::string tbeam;           ///< the executable each point runs (absolute)
};

/// Throws InputError naming the bad flag and its allowed range.
void check(const SweepRequest& r);

/// Every point resolved and planned: a point whose values are refused (exit 2
/// of a single verify) or predicted over the budget is recorded as such, not
/// fatal. A bad grid, key or points file throws InputError naming it.
nlohmann::json plan_sweep(const SweepRequest& r);

/// Writes the sweep directory (manifest, point cases, jobs.txt, sweep.sbatch).
/// A directory that holds a different sweep is refused (InputError(flag));
/// the same sweep is resumed: returns the number of points already finished.
int write_sweep(const nlohmann::json& manifest, const std::string& dir, const std::string& flag);

/// The --dry-run table: each point's values, planned DOFs and steps,
/// predicted wall time, and the total.
std::string sweep_plan_table(const nlohmann::json& manifest);

/// Reads DIR/manifest.json (InputError naming DIR when it is not a sweep).
nlohmann::json read_manifest(const std::string& dir);
/// DIR holds a sweep (its manifest.json), not an emitted convergence study.
bool is_sweep_directory(const std::string& dir);

/// How points are run.
struct SweepRunOptions {
  int jobs = 1;                             ///< points in flight (local runner)
  const std::atomic<bool>* stop = nullptr;  ///< when true, points in flight are killed
  bool progress = false;                    ///< one line on stderr per finished point
  /// Run again the points recorded as timed_out, crashed or io_error (a
  /// finished pass, fail, cannot_judge, … is never run again).
  bool retry = false;
};

/// True when DIR/points/pNNNNN.json holds this point's result: same index and
/// values, made by the manifest's tbeam build, from the same external file
/// (size and modification time) — and, with `retry`, not one to run again.
bool point_finished(const std::string& dir, const nlohmann::json& manifest, int index,
                    bool retry = false);

/// Runs one point (`tbeam sweep-point DIR N`, and each task of a local sweep):
/// a child tbeam process under the manifest's time limit, then its result
/// written atomically. A point already finished is not run again; a point
/// another process is running (its lock file is held) is left to it. When
/// *stop becomes true, or the child is stopped from outside, no result is
/// written (the point stays to do). Returns the result, or an object with
/// only "status": "interrupted" or "busy" when nothing was recorded
/// (result_status reads either).
nlohmann::json run_sweep_point(const std::string& dir, const nlohmann::json& manifest, int index,
                               const SweepRunOptions& options = {});

/// Runs every unfinished point, options.jobs at a time; returns how many ran.
int run_sweep_local(const std::string& dir, const SweepRunOptions& options);

/// An identity of the executable file (FNV-1a 64 of its bytes, hex): the
/// results of two tbeam builds are never mixed in one sweep.
std::string executable_id(const std::string& path);

/// The status of a result run_sweep_point returned.
SweepStatus result_status(const nlohmann::json& result);

/// The outputs of a sweep directory from its finished points, whatever ran
/// them: results.csv, results.json, report.md and the maps over `map_axes`
/// (two case keys of the grid; empty: the first two). Returns the text
/// summary; `exit_code` gets ok (every point passed), gate_failed (a point
/// failed the gate) or cannot_judge (a point could not be judged, failed to
/// run, or is missing).
std::string collect_sweep(const std::string& dir, const std::vector<std::string>& map_axes,
                          ExitCode& exit_code, std::vector<std::string>& warnings);

/// Throws InputError("--map", …) unless each of `map_axes` is a key of the
/// sweep's points (checked before a sweep runs, and by collect_sweep).
void check_map_axes(const nlohmann::json& manifest, const std::vector<std::string>& map_axes);

/// The file names collect_sweep writes into the directory.
std::vector<std::string> sweep_output_files();

/// `collect DIR --study h` (or dt): the points grouped by every swept key but
/// fem.<param>, each group an order study judged by `order` (study.hpp): the
/// order map. Writes DIR/orders.csv (the group's keys, each quantity's observed
/// order, verdict, reason) and orders.json (each group's study JSON); returns
/// the text; `exit_code` gets gate_failed when a group fails, else
/// cannot_judge when one cannot be judged, else ok. InputError("--study") when
/// the sweep does not vary fem.<param>.
std::string collect_sweep_orders(const std::string& dir, StudyParameter param,
                                 const compare::OrderGateOptions& order, ExitCode& exit_code);
/// The file names collect_sweep_orders writes.
std::vector<std::string> sweep_order_files();

}  // namespace tbeam::verify
