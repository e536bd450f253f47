// tbeam/core/range.hpp — "FROM:TO:STEP" sample ranges of the command line.
#pragma once

#include <string>
#include <vector>

namespace tbeam {

/// Parses "FROM:TO:STEP" (inclusive of TO when it falls on the grid, within a
/// relative 1e-9 of STEP) or a single number. Errors name `field`.
/// Points are FROM + k*STEP (no accumulation of round-off).
std::vector<double> parse_range(const std::string& text, const std::string& field);

}  // namespace tbeam
