// tbeam/verify/resolved_case.hpp — a case made ready for the solvers: the load
// frequency resolved (omega_ratio → omega), the formulation parsed, and the
// [fem] / [compare] sections turned into the modules' options structs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbeam/analytic/stiffness.hpp"
#include "tbeam/casefile/case.hpp"
#include "tbeam/compare/gate.hpp"
#include "tbeam/fem/moving_load.hpp"

namespace tbeam::verify {

/// A case with its load frequency resolved (omega_ratio → omega).
struct ResolvedCase {
  Case c;
  MovingLoad load;
  /// The loads (core/train.hpp), load.phase_rule's phases resolved with ω.
  LoadTrain train;
  analytic::Formulation formulation;
  double omega_r = 0.0;  ///< lowest undamped resonant frequency at load.v (NaN if none)
};

/// Refuses a train (load.offsets with more than one load, or one off x1 = 0,
/// scaled or phased) for `what`, which models the single load only
/// (InputError naming load.offsets).
void require_single_load(const ResolvedCase& rc, const char* what);

/// tbeam's FE plan of the case with `options` (fem::plan), its train
/// included: every command that runs or exports tbeam's FE model plans it
/// here, so none of them drops the train (the export refuses one).
fem::FemSetup plan_fem(const ResolvedCase& rc, const fem::FemOptions& options);

/// The declared keys of the modules' sections ([fem], [compare]), in the
/// order they are echoed; with casefile's own keys these are all case keys.
std::vector<OptionInfo> module_keys();

/// Reads `path` with the `sets` overrides and resolves it (InputError on bad input).
ResolvedCase resolve(const std::string& path, const std::vector<std::string>& sets);
/// The same with the overrides in layers (casefile OverrideLayer).
ResolvedCase resolve_layers(const std::string& path, const std::vector<OverrideLayer>& layers);
/// The same from TOML text with the overrides in layers (the Python module's
/// dict of keys: an empty text and one layer).
ResolvedCase resolve_text_layers(const std::string& toml, const std::vector<OverrideLayer>& layers,
                                 const std::string& origin);
/// The same from TOML text (`origin` names it in messages).
ResolvedCase resolve_text(const std::string& toml, const std::vector<std::string>& sets,
                          const std::string& origin);

/// The case's [fem] section as FE options (range-checked).
fem::FemOptions fem_options(const Case& c);
/// The case's [compare] section as gate options (range-checked).
compare::GateOptions gate_options(const Case& c);
/// The case's [compare] keys for reading another code's results (range-checked).
compare::ExternalOptions external_options(const Case& c);
/// The load periods fitted on another code's history: compare.periods, or
/// fem.periods when it is not given.
int external_periods(const compare::ExternalOptions& ext, const fem::FemOptions& o);
/// The case as a case file: its resolved keys (derived values left out), with
/// `set` (key, TOML value text) replacing or adding keys, under `comment`.
/// Strings are TOML-escaped (casefile), so the text reads back as this case.
std::string case_text(const Case& c, const std::vector<std::pair<std::string, std::string>>& set,
                      const std::string& comment);
/// Run statistics and the resolved layout of an FE run, for JSON outputs.
nlohmann::json fem_json(const fem::FemResult& r);

}  // namespace tbeam::verify
