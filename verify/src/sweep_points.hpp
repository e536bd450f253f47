// verify/src/sweep_points.hpp — a sweep's points from the command line: the
// --grid axes, the --points rows, and their product. Private to verify.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tbeam::verify::detail {

/// A point's values: (case key, TOML value text as --set takes it), in order.
using KeyValues = std::vector<std::pair<std::string, std::string>>;

/// One --grid axis.
struct Axis {
  std::string key;
  std::vector<std::string> values;  ///< TOML value text, as --set takes it
};

/// KEY=V1,V2,… or KEY=FROM:TO:STEP; InputError naming --grid.
Axis parse_grid(const std::string& text);

/// The --points file: a header of case keys, then one point a row (an empty
/// cell keeps the base value); InputError naming --points and file:line.
std::vector<KeyValues> read_points(const std::string& path);

/// A grid or points value as --set takes it: a list key's numbers are given
/// separated by ';' ("0;-2.5", commas separate a grid's values and a CSV's
/// cells) and become the TOML array "[0, -2.5]"; any other value is as given.
std::string override_value(const std::string& key, const std::string& value);

/// The key that `key` is exclusive with ("load.omega" ↔ "load.omega_ratio"), or "".
std::string alternative_of(const std::string& key);

/// The product of the points rows (or one empty row) and the axes, in order:
/// the last axis varies fastest.
std::vector<KeyValues> product(const std::vector<KeyValues>& rows, const std::vector<Axis>& axes);

}  // namespace tbeam::verify::detail
