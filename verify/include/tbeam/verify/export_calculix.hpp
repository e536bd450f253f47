// tbeam/verify/export_calculix.hpp — the FE run tbeam plans for a case, written
// as a CalculiX deck DIR/NAME.inp with its run information NAME.tbeam.json
// (interop/calculix_deck.hpp, calculix_run_info.hpp), so that `verify
// --fe-results DIR/NAME.frd` reads ccx's results back (docs/external-codes.md).
#pragma once

#include <string>
#include <vector>

#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"
#include "tbeam/interop/calculix_deck.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

struct CalculixExport {
  std::string deck_path, run_info_path;
  std::string results_path;  ///< the .frd ccx writes beside the deck
  std::string dir;           ///< the directory as given, its repeated and trailing '/' dropped
  interop::CalculixDeckInfo deck;
  double dt = 0.0;                 ///< the deck's fixed increment [s]
  double setup_h = 0.0;            ///< the deck's element size [m]
  std::vector<std::string> notes;  ///< where the deck's element differs from the case's model
};

/// `dir` with repeated '/' collapsed and a trailing '/' dropped ("run/" →
/// "run"; "/" stays), so that the paths made from it print as they are meant.
std::string normal_dir(const std::string& dir);

/// The deck's, the run information's and the results' paths in `dir`
/// (normal_dir); InputError naming --name for a stem with '/' or a leading '.'.
std::vector<std::string> calculix_export_files(const std::string& dir, const std::string& name);

/// Plans the run (the export's options, interop::calculix_options), refuses
/// what the deck cannot model before anything is created, then writes both
/// files (each whole or not at all, core/output.hpp). `dir` is created.
CalculixExport export_calculix(const ResolvedCase& rc, const std::string& dir,
                               const std::string& name, bool section_forces);
/// The same with the FE options given (a run of a deck family, calculix_study.hpp).
CalculixExport export_calculix(const ResolvedCase& rc, const std::string& dir,
                               const std::string& name, bool section_forces,
                               const fem::FemOptions& options);
/// The plan and refusals alone (nothing written): the deck's setup.
fem::FemSetup plan_calculix(const ResolvedCase& rc, const fem::FemOptions& options);

/// The --set assignments for the commands that judge the deck's results: the
/// export's `sets` without the fem.defect* keys (the deck's deliberate error:
/// its results are judged against the case as given), plus those undoing a
/// defect the case file of `rc` itself holds.
std::vector<std::string> judging_sets(const ResolvedCase& rc, const std::vector<std::string>& sets);

}  // namespace tbeam::verify
