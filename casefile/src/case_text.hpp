// casefile/src/case_text.hpp — a case's text before and after parsing:
// the checks that keep toml11 safe (UTF-8, bounded nesting and lines), a
// --set value's TOML, and the quoting that echoes text back. Private to
// casefile.
#pragma once

#include <string>
#include <toml.hpp>

namespace tbeam {

/// InputError naming `field` unless `text` is valid UTF-8 (with the line).
void require_utf8(const std::string& text, const std::string& field);
/// InputError naming `field` for arrays or tables nested deeper than toml11
/// can take, or a line longer than a case line may be.
void require_shallow(const std::string& s, const std::string& field);
/// A --set value as TOML (one line; a bare word is a string).
toml::value parse_value_text(const std::string& key, const std::string& text);
/// A TOML basic string of `s`, every quote, backslash and control character escaped.
std::string toml_quote(const std::string& s);

}  // namespace tbeam
