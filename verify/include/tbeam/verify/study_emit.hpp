// tbeam/verify/study_emit.hpp — a convergence study as jobs run elsewhere:
// one case file per run and a jobs.txt of `tbeam verify` commands
// (`tbeam converge --emit`), and the study read back from their results
// (`tbeam collect DIR`). The sweep's twin is sweep.hpp (write_sweep,
// collect_sweep). The directory's layout and each case's first line are
// written and read here only.
#pragma once

#include <string>
#include <vector>

#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/study_runner.hpp"

namespace tbeam::verify {

/// A case file for one run of a study in `param` (h, rtol or dt): the resolved
/// case with fem.<param> = value, and the integrator an in-process study uses
/// (study_integrator), under a first line that names the value.
std::string emit_case(const ResolvedCase& rc, StudyParameter param, double value);

/// The names emit_study writes for `runs` runs: jobs.txt, run_00.toml, …
std::vector<std::string> emitted_study_files(std::size_t runs);

struct EmittedStudy {
  std::size_t runs = 0;
  std::string tbeam;  ///< the executable jobs.txt runs (this build, absolute)
};
/// Writes DIR/run_NN.toml for each value and DIR/jobs.txt, one `tbeam verify
/// run_NN.toml --json run_NN.json` command a line with absolute paths.
/// InputError("--emit") for a name with a line break or a directory that
/// holds results of an earlier study.
EmittedStudy emit_study(const ResolvedCase& rc, const StudyValues& s, const std::string& dir);

/// The run_*.json results in DIR (InputError("DIR") when it is not a directory).
std::vector<std::string> study_result_files(const std::string& dir);

/// The study's rows from `files` (study_result_files) in `param`. With a
/// jobs.txt (an emitted study) every run it lists must have its result, and
/// each result must be one of its runs with the value its case was emitted
/// with (a stale result of an earlier study is refused). At least two
/// distinct values; InputError("DIR") or ("--param …") otherwise.
std::vector<StudyRow> collect_study(const std::string& dir, const std::vector<std::string>& files,
                                    StudyParameter param);

}  // namespace tbeam::verify
