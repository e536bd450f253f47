// cli/commands_sweep.cpp — tbeam sweep, sweep-point and the sweep side of collect.
#include <fmt/format.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <sstream>

#include "commands.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

/// Ctrl-C or a scheduler's SIGTERM: the points in flight are killed and not
/// recorded, every finished point stays.
void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

verify::SweepRequest request(const CaseArgs& a, const SweepArgs& s) {
  verify::SweepRequest r;
  r.case_path = a.case_path;
  r.sets = a.sets;
  r.grids = s.grids;
  r.points_csv = s.points;
  r.what = choice_value(verify::kSweepWhat, s.what, "--what");
  r.fe_results_pattern = s.fe_results_pattern;
  r.point_timeout = s.point_timeout;
  r.budget = s.budget;
  r.tbeam = verify::self_executable();
  return r;
}

std::vector<std::string> map_axes(const std::string& map) {
  std::vector<std::string> axes;
  std::stringstream ss(map);
  for (std::string k; std::getline(ss, k, ',');)
    if (!k.empty()) axes.push_back(k);
  if (axes.size() > 2) throw InputError("--map", "give at most two case keys, XKEY,YKEY");
  return axes;
}

ExitCode collect_and_print(const std::string& dir, const std::string& map) {
  ExitCode code = ExitCode::ok;
  std::vector<std::string> warnings;
  const std::string text = verify::collect_sweep(dir, map_axes(map), code, warnings);
  for (const auto& w : warnings) fmt::print(stderr, "tbeam: warning: {}\n", w);
  fmt::print("{}  results: {}/results.csv, results.json, report.md\n", text, dir);
  return code;
}

}  // namespace

ExitCode cmd_sweep(const CaseArgs& a, const SweepArgs& s) {
  if (!s.dry_run && s.out.empty() == s.emit.empty())
    throw InputError("--out",
                     "give exactly one of --out DIR (run here) and --emit DIR (write the "
                     "jobs for GNU parallel or Slurm), or --dry-run");
  if (!(s.jobs >= 1 && s.jobs <= 256))
    throw InputError("--jobs", fmt::format("allowed range [1, 256]; got {}", s.jobs));
  const std::string flag = s.out.empty() ? "--emit" : "--out";
  const std::string dir = s.out.empty() ? s.emit : s.out;
  if (!s.dry_run) check_output_dir(dir, flag);
  const auto manifest = verify::plan_sweep(request(a, s));
  verify::check_map_axes(manifest, map_axes(s.map));  // before any point runs
  if (s.dry_run) {
    fmt::print("{}", verify::sweep_plan_table(manifest));
    return ExitCode::ok;
  }
  const int finished = verify::write_sweep(manifest, dir, flag);
  const std::size_t n = manifest["points"].size();
  if (!s.emit.empty()) {
    const auto in_dir = [&](const char* f) { return verify::shell_word(dir + "/" + f); };
    fmt::print(
        "wrote {} points to {} ({} finished already). Run them with GNU parallel "
        "(`parallel -j N < {}`) or Slurm (`sbatch {}`), then `{} collect {}`\n",
        n, dir, finished, in_dir("jobs.txt"), in_dir("sweep.sbatch"),
        verify::shell_word(verify::self_executable()), verify::shell_word(dir));
    return ExitCode::ok;
  }
  fmt::print(stderr, "tbeam sweep: {} points, {} finished already, {} at a time\n", n, finished,
             s.jobs);
  catch_stop_signals();
  verify::SweepRunOptions run;
  run.jobs = s.jobs;
  run.stop = &g_stop;
  run.progress = true;
  run.retry = s.retry;
  verify::run_sweep_local(dir, run);
  if (g_stop.load()) {
    fmt::print(stderr,
               "tbeam sweep: interrupted; the finished points are kept — run the same "
               "command again to go on\n");
    return ExitCode::interrupted;
  }
  return collect_and_print(dir, s.map);
}

ExitCode cmd_sweep_point(const std::string& dir, const std::string& index_text, bool retry) {
  const auto manifest = verify::read_manifest(dir);
  const std::size_t n = manifest["points"].size();
  if (index_text.empty() || index_text.size() > 6 ||
      index_text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("N", fmt::format("'{}' is not a point index: a whole number in [0, {}]",
                                      index_text, n - 1));
  const int index = std::stoi(index_text);
  catch_stop_signals();
  verify::SweepRunOptions run;
  run.stop = &g_stop;
  run.retry = retry;
  const auto r = verify::run_sweep_point(dir, manifest, index, run);
  const verify::SweepStatus status = verify::result_status(r);
  if (status == verify::SweepStatus::interrupted)  // nothing recorded: the point stays to do
    return ExitCode::interrupted;
  if (status == verify::SweepStatus::busy) {
    fmt::print("point {}: being run by another process; left to it\n", index);
    return ExitCode::ok;
  }
  fmt::print("point {}: {} ({:.1f} s)\n", index, to_string(status), r.value("wall_seconds", 0.0));
  return ExitCode::ok;
}

ExitCode cmd_collect_sweep(const std::string& dir, const std::string& map) {
  return collect_and_print(dir, map);
}

}  // namespace tbeam::cli
