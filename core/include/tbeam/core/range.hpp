// tbeam/core/range.hpp — "FROM:TO:STEP" sample ranges of the command line.
#pragma once

#include <string>
#include <vector>

namespace tbeam {

/// Parses "FROM:TO:STEP" (inclusive of TO when it falls on the grid, within a
/// relative 1e-9 of STEP) or a single number. Errors name `field`.
/// Points are FROM + k*STEP (no accumulation of round-off), at most
/// `max_points` (the command's work bound; default 1e7 cheap points).
std::vector<double> parse_range(const std::string& text, const std::string& field,
                                double max_points = 1e7);

/// A comma-separated list "V1,V2,…" whose items are each a number or a
/// FROM:TO:STEP range (parse_range, each bounded by `max_points`), in order.
std::vector<double> parse_value_list(const std::string& text, const std::string& field,
                                     double max_points = 1e7);

/// from, from + step, … ≤ to (within 1e-9 step), each snapped to the decimal
/// places of from, to and step (−20:20:0.1 gives 12.3, not 12.300000000000004).
/// The caller bounds the count.
std::vector<double> decimal_grid(double from, double to, double step);

}  // namespace tbeam
