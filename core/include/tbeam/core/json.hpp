// tbeam/core/json.hpp — JSON output with round-trip-exact numbers.
//
// nlohmann::json builds the document; this serializer writes every double with
// format_exact (the shortest decimal that reads back to the same double), which
// nlohmann's own Grisu2 output does not guarantee to be.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tbeam {

std::string dump_exact(const nlohmann::json& j, int indent = 2);
/// Atomic write (temp file + rename) of dump_exact(j).
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace tbeam
