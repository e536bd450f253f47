// tbeam/verify/calculix_study.hpp — a CalculiX deck family for an order
// study: one deck and run information per resolution, DIR/run_NN/NAME.inp
// and NAME.tbeam.json (export_calculix.hpp), and the study file
// DIR/study.json that `tbeam converge CASE --study DIR` reads back once ccx
// has run on each (docs/external-codes.md, "Verify the order of your code").
//
// The study file (written and read here only):
//   {"format": "tbeam-calculix-study", "version": 1,
//    "case": "ccx_fast",          the case the decks were exported from
//    "parameter": "h",            h or dt
//    "runs": [{"value": 0.4, "deck": "run_01/beam.inp", "results": "run_01/beam.frd"}, …]}
// Paths are relative to DIR; runs from coarse to fine.
#pragma once

#include <string>
#include <vector>

#include "tbeam/verify/export_calculix.hpp"
#include "tbeam/verify/study_files.hpp"
#include "tbeam/verify/study_runner.hpp"

namespace tbeam::verify {

inline constexpr const char* kCalculixStudyFile = "study.json";

struct CalculixStudyExport {
  std::vector<CalculixExport> runs;  ///< coarse to fine
  std::vector<std::string> run_dirs;
  std::string study_path;
  double predicted_seconds = 0.0;  ///< ccx's, all runs
};

/// Every file export_calculix_study writes for `runs` values.
std::vector<std::string> calculix_study_files(const std::string& dir, const std::string& name,
                                              std::size_t runs);

/// Plans every run (fem.h or fem.dt of each value) and refuses what a deck
/// cannot model before anything is created, then writes the decks and the
/// study file. InputError("--h"/"--dt") for an rtol study or two dt values
/// that run with one step.
CalculixStudyExport export_calculix_study(const ResolvedCase& rc, const std::string& dir,
                                          const std::string& name, bool section_forces,
                                          const StudyValues& values);

/// The study file in DIR as the files of an order study (their results, the
/// values); InputError("--study") naming the file and field, or a run's
/// results that are not there yet (with the ccx command that makes them).
/// `case_name`: the case judged, which must be the one exported.
StudyFiles read_calculix_study(const std::string& dir, const std::string& case_name);

}  // namespace tbeam::verify
