// tbeam/core/model_keys.hpp — the case's own keys ([case], [beam],
// [foundation], [load], [analytic]), each named here once, with the allowed
// range of every number that is checked as given. casefile declares them to
// the parser under these names (adding unit, meaning and default), validate()
// checks the ranges, and every refusal that blames one of them names it
// through these constants. The modules' keys ([fem], [compare]) are declared
// by their modules' option tables.
#pragma once

#include <array>
#include <cmath>

#include "tbeam/core/options.hpp"

namespace tbeam::keys {

inline constexpr const char* kCaseName = "case.name";
inline constexpr const char* kCaseDescription = "case.description";
inline constexpr const char* kCaseTags = "case.tags";
inline constexpr const char* kBeamE = "beam.E";
inline constexpr const char* kBeamG = "beam.G";
inline constexpr const char* kBeamNu = "beam.nu";
inline constexpr const char* kBeamA = "beam.A";
inline constexpr const char* kBeamI = "beam.I";
inline constexpr const char* kBeamKappa = "beam.kappa";
inline constexpr const char* kBeamM = "beam.m";
inline constexpr const char* kBeamJ = "beam.J";
inline constexpr const char* kBeamN = "beam.N";
inline constexpr const char* kFoundationKs = "foundation.ks";
inline constexpr const char* kFoundationXi = "foundation.xi";
inline constexpr const char* kFoundationCd = "foundation.cd";
inline constexpr const char* kLoadF0 = "load.F0";
inline constexpr const char* kLoadM0 = "load.M0";
inline constexpr const char* kLoadV = "load.v";
inline constexpr const char* kLoadOmega = "load.omega";
inline constexpr const char* kLoadOmegaRatio = "load.omega_ratio";
inline constexpr const char* kLoadOffsets = "load.offsets";
inline constexpr const char* kLoadScales = "load.scales";
inline constexpr const char* kLoadPhases = "load.phases";
inline constexpr const char* kLoadPhaseRule = "load.phase_rule";
inline constexpr const char* kAnalyticFormulation = "analytic.formulation";

/// A key whose value must lie in a fixed interval (beam.N, load.F0 and
/// load.M0 have ranges that depend on other values, and load.v an upper bound
/// that does: validate() states and checks those).
struct KeyRange {
  const char* key;
  Interval range;
};
inline const std::array<KeyRange, 14> kKeyRanges = {{
    {kBeamE, Interval::open(0, INFINITY)},
    {kBeamG, Interval::open(0, INFINITY)},
    {kBeamNu, Interval::open_closed(-1, 0.5)},
    {kBeamA, Interval::open(0, INFINITY)},
    {kBeamI, Interval::open(0, INFINITY)},
    {kBeamKappa, Interval::open(0, INFINITY)},
    {kBeamM, Interval::open(0, INFINITY)},
    {kBeamJ, Interval::closed_open(0, INFINITY)},
    {kFoundationKs, Interval::open(0, INFINITY)},
    {kFoundationXi, Interval::closed_open(0, INFINITY)},
    {kFoundationCd, Interval::closed_open(0, INFINITY)},
    {kLoadV, Interval::closed_open(0, INFINITY)},
    {kLoadOmega, Interval::closed_open(0, INFINITY)},
    {kLoadOmegaRatio, Interval::closed_open(0, INFINITY)},
}};

/// The declared range of `key` (std::logic_error if it has none: a
/// programming error).
const Interval& range_of(const char* key);

}  // namespace tbeam::keys
