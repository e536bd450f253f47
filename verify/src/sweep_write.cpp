// verify/src/sweep_write.cpp — a sweep directory written from its manifest:
// manifest.json, one case file per point, jobs.txt for GNU parallel and the
// Slurm array script (sweep.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "sweep_files.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace fs = std::filesystem;

namespace {

std::string point_stem(int index) {
  return fmt::format("points/p{:05d}", index);
}

/// The Slurm array script: one point per task; the time limit is the point
/// timeout (plus the kill grace), else 4 × the largest predicted time + 5 min;
/// memory ~1 kB per DOF (twice IDA's, docs/verification.md, work bounds) + 200 MB.
std::string slurm_script(const nlohmann::json& m, const std::string& dir) {
  double worst = 0, dofs = 0;
  for (const auto& p : m["points"])
    if (p.contains("planned")) {
      worst = std::max(worst, p["planned"]["predicted_seconds"].get<double>());
      dofs = std::max(dofs, p["planned"]["dofs"].get<double>());
    }
  const double timeout = m["point_timeout"].get<double>();
  const double seconds = timeout > 0 ? timeout + 60 : 4 * worst + 300;
  const long minutes = static_cast<long>(std::ceil(seconds / 60));
  const long mb = static_cast<long>(std::ceil(dofs * 1e3 / 1e6)) + 200;
  const std::size_t n = m["points"].size();
  // Slurm's default MaxArraySize is 1001: larger sweeps are submitted in
  // chunks, TBEAM_OFFSET added to the task id. The paths are in the script's
  // body, shell-quoted: an #SBATCH line cannot quote (a space or % in the
  // directory would break --output).
  const std::size_t first = std::min<std::size_t>(n, 1000);
  return fmt::format(
      "#!/bin/bash\n"
      "# tbeam sweep of {5} points, one per array task: sbatch sweep.sbatch, then\n"
      "# tbeam collect on the sweep directory. A finished point is not run again.\n"
      "# %16: at most 16 tasks at once (edit to suit the cluster). Past 1000 points\n"
      "# (Slurm's default MaxArraySize is 1001) submit the rest in chunks:\n"
      "#   sbatch --array=0-999 --export=ALL,TBEAM_OFFSET=1000 sweep.sbatch\n"
      "#SBATCH --job-name=tbeam-sweep\n"
      "#SBATCH --array=0-{0}%16\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --time={1}\n"
      "#SBATCH --mem={2}M\n"
      "#SBATCH --output=/dev/null\n"
      "point=$((SLURM_ARRAY_TASK_ID + ${{TBEAM_OFFSET:-0}}))\n"
      "exec >{3}/points/slurm-\"$SLURM_ARRAY_JOB_ID\"_\"$point\".out 2>&1\n"
      "exec {4} sweep-point {3} \"$point\"\n",
      first - 1, minutes, mb, shell_word(dir), shell_word(m["tbeam"].get<std::string>()), n);
}

/// The manifest without what may differ between two runs of the same sweep.
nlohmann::json identity(nlohmann::json m) {
  m.erase("tbeam");
  return m;
}

}  // namespace

int write_sweep(const nlohmann::json& m, const std::string& dir_in, const std::string& flag) {
  if (dir_in.find_first_of("\n\r") != std::string::npos)
    throw InputError(flag, "the directory name contains a line break");
  const std::string dir = fs::absolute(dir_in).lexically_normal().string();
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "manifest.json", ec)) {
    const auto old = identity(read_manifest(dir)), now = identity(m);
    if (old != now) {
      std::string what;
      for (const auto& [k, v] : now.items())
        if (!old.contains(k) || old[k] != v) what += (what.empty() ? "" : ", ") + k;
      throw InputError(flag, fmt::format("'{}' holds a different sweep (its manifest.json differs "
                                         "in: {}); give a new directory",
                                         dir_in, what));
    }
  } else if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError(flag, fmt::format("'{}' is not empty and holds no sweep: give a new or "
                                       "empty directory",
                                       dir_in));
  }
  for (const char* f : {"manifest.json", "jobs.txt", "sweep.sbatch"})
    require_own_file(dir + "/" + f);
  for (const auto& p : m["points"])  // before any file is written or any point runs
    for (const char* ext : {".toml", ".json", ".log", ".lock"})
      require_own_file(dir + "/" + point_stem(p["index"].get<int>()) + ext);
  fs::create_directories(fs::path(dir) / "points");
  write_output(dir + "/manifest.json", [&](std::ostream& o) { o << dump_exact(m, 1); });
  std::string jobs;
  int finished = 0;
  for (const auto& p : m["points"]) {
    const int i = p["index"].get<int>();
    if (p.contains("case"))
      write_output(dir + "/" + point_stem(i) + ".toml",
                   [&](std::ostream& o) { o << p["case"].get<std::string>(); });
    jobs += fmt::format("{} sweep-point {} {}\n", shell_word(m["tbeam"].get<std::string>()),
                        shell_word(dir), i);
    finished += point_finished(dir, m, i);
  }
  write_output(dir + "/jobs.txt", [&](std::ostream& o) { o << jobs; });
  write_output(dir + "/sweep.sbatch", [&](std::ostream& o) { o << slurm_script(m, dir); });
  return finished;
}

}  // namespace tbeam::verify
