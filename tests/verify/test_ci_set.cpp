// The CI set (cases/ci_*.toml; docs/verification.md, "A CI set that detects
// every input"): by the closed form's sensitivity on each case's own window,
// gate and planned mesh (compare/sensitivity.hpp), the three cases together
// detect a 3 % error in every physical input, and the ccx-compatible case
// does so on Φ alone (a deck's .dat gives U only). That the FE fails with each
// input wrong is the `long` test tests/cli/ci_set_detects.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "tbeam/compare/sensitivity.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/fem/plan.hpp"
#include "tbeam/verify/resolved_case.hpp"

using namespace tbeam;
using namespace tbeam::verify;

namespace {

/// The names of the inputs case `stem` detects, with the quantities `gated`.
std::set<std::string> detected(const std::string& stem,
                               std::array<bool, compare::kQuantities> gated = {true, true, true,
                                                                               true}) {
  const ResolvedCase rc = resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/" + stem + ".toml", {});
  const fem::FemOptions o = fem_options(rc.c);
  const compare::GateOptions g = gate_options(rc.c);
  const double h = fem::plan(rc.c.model, rc.load, o).layout.h;
  const std::vector<double> x1 = fem::window_points(o);  // verify's window
  const auto s = compare::case_sensitivity(rc.c.model, rc.load, rc.formulation, x1,
                                           g.exclude_elements * h, g, gated);
  std::set<std::string> out;
  for (const auto& i : s.inputs)
    if (i.detectable) out.insert(i.input.name);
  return out;
}

}  // namespace

TEST(CiSet, TogetherTheThreeCasesDetectEveryInput) {
  std::set<std::string> all;
  for (const char* stem : {"ci_harmonic", "ci_shear_speed", "ci_axial_couple"}) {
    const auto d = detected(stem);
    all.insert(d.begin(), d.end());
  }
  for (const char* name : kPhysicalInputNames) EXPECT_TRUE(all.count(name)) << name;
}

// The set's design (the cases' headers): J and k'AG need the shear-speed case.
TEST(CiSet, OnlyTheShearSpeedCaseDetectsJAndShearStiffness) {
  const auto fast = detected("ci_shear_speed");
  EXPECT_TRUE(fast.count("J") && fast.count("k'AG"));
  for (const char* stem : {"ci_harmonic", "ci_axial_couple"}) {
    const auto d = detected(stem);
    EXPECT_FALSE(d.count("J") || d.count("k'AG")) << stem;
  }
}

// What a CalculiX deck without section forces is checked on: the seven
// inputs ci_harmonic's header names, from Φ alone.
TEST(CiSet, TheHarmonicCaseDetectsItsInputsOnDeflectionAlone) {
  const std::set<std::string> expected = {"m", "EI", "k_s", "c_d", "F0", "v", "omega"};
  EXPECT_EQ(detected("ci_harmonic", {true, false, false, false}), expected);
}
