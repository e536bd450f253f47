// tbeam/core/text.hpp — text that reaches JSON, XML and TOML: UTF-8 checked.
//
// JSON and XML are UTF-8; a name a user gave (a path, a case value) may hold
// any bytes. Where a value must read back as given (a sweep manifest, a case
// file) it is refused unless valid UTF-8; where it is only reported (a verify
// JSON or JUnit naming a file) its invalid bytes are shown as U+FFFD.
#pragma once

#include <cstddef>
#include <string>

namespace tbeam {

/// The length of the valid UTF-8 sequence (RFC 3629: no overlongs, no
/// surrogates, at most U+10FFFF) that starts at s[i], or 0 when none does.
std::size_t utf8_sequence_length(const std::string& s, std::size_t i);

/// The offset of the first byte of `s` that starts no valid UTF-8 sequence,
/// or std::string::npos when `s` is valid UTF-8.
std::size_t first_invalid_utf8(const std::string& s);

/// `s` with every byte that starts no valid sequence replaced by U+FFFD.
std::string valid_utf8(const std::string& s);

/// Throws InputError(field, …) when `s` is not valid UTF-8, naming the byte
/// and `what` (e.g. "a sweep manifest is JSON").
void require_utf8_text(const std::string& s, const std::string& field, const std::string& what);

}  // namespace tbeam
