// tbeam/casefile/case.hpp — TOML case files and their command-line overrides.
//
// A case is a TOML file (see cases/ and docs/case-files.md). Key names are a
// contract shared with other tools: they may be added to, never renamed.
//
// This module reads the keys of the model, the load and the case's names
// itself (case_own_keys(): [case], [beam], [foundation], [load], [analytic]).
// The other sections belong to the modules that use them ([fem], [compare]):
// the caller passes their declarations (core/options.hpp), and this module
// checks the names and types and hands the values on in Case::options, for
// the owning module to range-check and fill its options struct from.
//
// "a | b" (OptionInfo::exclusive_with) means exactly one of the two.
// `--set section.key=value` overrides a value; setting one key of an exclusive
// pair drops the other from the file (OverrideLayer: both in one layer are
// refused). Unknown sections or keys, wrong types
// and out-of-range values throw tbeam::InputError naming the key and its
// allowed range.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tbeam/core/formulation.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/core/options.hpp"
#include "tbeam/core/train.hpp"

namespace tbeam {

struct Case {
  std::string name;
  std::string description;
  std::string tags;    ///< case.tags, e.g. "long"
  std::string source;  ///< file the case was read from
  Model model;
  MovingLoad load;  ///< load.omega is NaN when omega_ratio was given instead
  /// The loads of a train (load.offsets, load.scales, load.phases); with
  /// `irregularity_phases` the phases are the driver's to set once ω is
  /// known (core/train.hpp).
  LoadTrain train;
  bool irregularity_phases = false;  ///< load.phase_rule = "irregularity"
  /// ω / ω_r(v), ω_r the lowest resonant frequency of the undamped system at
  /// speed v; NaN when load.omega was given. The driver resolves it.
  double omega_ratio = std::numeric_limits<double>::quiet_NaN();
  Formulation formulation = Formulation::corrected;  ///< analytic.formulation
  /// The modules' keys as given (full key → number or text), typed here,
  /// range-checked by the module that declared them.
  OptionValues options;
  /// Every key as finally used, "section.key = value", for echoing in reports.
  std::vector<std::string> resolved;

  bool has_omega_ratio() const { return !std::isnan(omega_ratio); }
};

/// Overrides given together, as one layer: "section.key=value" each, in
/// order, named `origin` in messages ("--set", "the sweep point"). Layers
/// are applied in order over the file. Within one layer (as within the file)
/// both keys of an exclusive pair are refused, naming both; a later layer's
/// key replaces an earlier layer's or the file's alternative.
struct OverrideLayer {
  std::string origin;
  std::vector<std::string> assignments;
};

/// The keys this module reads itself, in echo order.
const std::vector<OptionInfo>& case_own_keys();

/// Parses `path` and applies `overrides` ("section.key=value", in order).
/// `module_keys`: the other modules' declared keys (InputError on an unknown key).
Case load_case(const std::string& path, const std::vector<OptionInfo>& module_keys,
               const std::vector<std::string>& overrides = {});

/// The same with the overrides in layers (OverrideLayer); `overrides` above is
/// the one layer "--set".
Case load_case_layers(const std::string& path, const std::vector<OptionInfo>& module_keys,
                      const std::vector<OverrideLayer>& layers);

/// Same, from TOML text (for tests and generated cases); `origin` names it in errors.
Case parse_case(const std::string& toml_text, const std::vector<OptionInfo>& module_keys,
                const std::vector<std::string>& overrides = {},
                const std::string& origin = "<string>");
Case parse_case_layers(const std::string& toml_text, const std::vector<OptionInfo>& module_keys,
                       const std::vector<OverrideLayer>& layers, const std::string& origin);

}  // namespace tbeam
