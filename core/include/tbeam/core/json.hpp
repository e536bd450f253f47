// tbeam/core/json.hpp — JSON output with round-trip-exact numbers.
//
// nlohmann::json builds the document; this serializer writes every double with
// format_exact (the shortest decimal that reads back to the same double), which
// nlohmann's own Grisu2 output does not guarantee to be. Strings are written as
// valid UTF-8 whatever bytes they hold: bytes that are not UTF-8 become U+FFFD
// (core/text.hpp), so a report naming a file with such a name is still JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tbeam {

std::string dump_exact(const nlohmann::json& j, int indent = 2);
/// Atomic write (temp file + rename) of dump_exact(j).
void write_json(const std::string& path, const nlohmann::json& j);

/// A JSON document read back from a file tbeam or another tool wrote: the
/// whole text is one value (nothing but blanks after it; a NUL byte, which
/// nlohmann's parser takes as the end, is refused), nested at most
/// `max_depth` deep. InputError(field, "<where> is not JSON: …") otherwise.
nlohmann::json parse_json_text(const std::string& text, const std::string& field,
                               const std::string& where, int max_depth = 32);

}  // namespace tbeam
