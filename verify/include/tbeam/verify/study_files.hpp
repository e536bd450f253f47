// tbeam/verify/study_files.hpp — an order study of another code: one results
// file per run (any format `verify --fe-results` reads), each judged as
// `tbeam verify` judges it (the same windows, readers and steadiness
// evidence), its resolution from the command line or from the file's own
// statement (the FE history's "# h =" / "# dt =", the CalculiX run
// information's "h" / "dt"). The analysis of the rows is study.hpp's.
#pragma once

#include <string>
#include <vector>

#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/study.hpp"

namespace tbeam::verify {

struct StudyFiles {
  StudyParameter param = StudyParameter::h;  ///< h or dt
  std::vector<std::string> files;            ///< in the order given
  std::vector<double> values;                ///< per file; NaN: the file's stated resolution
};

/// `--fe-results F1,F2,…` (at most kMaxStudyRuns, each once) with at most one
/// of `--h` / `--dt` (one value per file, > 0, distinct); when neither is
/// given the parameter is `param_name` ("h" or "dt", `--param`) and each
/// value is read from its file. InputError naming the flag.
StudyFiles study_files(const std::string& fe_results, const std::string& h_list,
                       const std::string& dt_list, const std::string& param_name);

/// Every file a study of `s` reads (each file's fe_results_inputs).
std::vector<std::string> study_file_inputs(const StudyFiles& s);

/// Each file judged (run_verify_reported) into a row; a run that cannot be
/// judged gives a row with verdict "cannot_judge" and its reason (the study
/// then cannot judge, study.hpp). InputError("--h"/"--dt") when a file
/// states no resolution and none is given, or two runs share one.
std::vector<StudyRow> judge_study_files(const ResolvedCase& rc, const StudyFiles& s);

}  // namespace tbeam::verify
