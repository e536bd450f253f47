// A case's text before and after parsing (case_text.hpp).
#include "case_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/text.hpp"

namespace tbeam {
namespace {

/// 0 when `s` is valid UTF-8 (core/text.hpp), else the 1-based line of the
/// first bad byte. toml11 3.7's own check reads out of bounds on some invalid
/// sequences (found by tests/fuzz/fuzz_case), so the text is checked before it
/// reaches the parser.
std::size_t invalid_utf8_line(const std::string& s) {
  const std::size_t at = first_invalid_utf8(s);
  if (at == std::string::npos) return 0;
  return 1 +
         static_cast<std::size_t>(std::count(s.begin(), s.begin() + static_cast<long>(at), '\n'));
}

}  // namespace

void require_utf8(const std::string& text, const std::string& field) {
  if (const auto line = invalid_utf8_line(text))
    throw InputError(field,
                     fmt::format("line {}: not valid UTF-8 (a case file is UTF-8 TOML)", line));
}

/// toml11 parses arrays and inline tables recursively: nesting 10 000 deep
/// overflows the stack (a segfault, found by an adversarial review). No case
/// key takes an array or a table, so a shallow bound costs nothing. Counts
/// [ and { outside strings and comments; lines are bounded too (a dotted key
/// is one table level per component).
constexpr int kMaxNesting = 32;
constexpr std::size_t kMaxLine = 4096;

void require_shallow(const std::string& s, const std::string& field) {
  int depth = 0;
  std::size_t line = 1, line_start = 0;
  enum class In { code, basic, literal, ml_basic, ml_literal, comment } in = In::code;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      if (i - line_start > kMaxLine)
        throw InputError(field,
                         fmt::format("line {} is longer than {} characters", line, kMaxLine));
      ++line;
      line_start = i + 1;
      if (in == In::comment || in == In::basic || in == In::literal) in = In::code;
      continue;
    }
    switch (in) {
      case In::comment:
        break;
      case In::basic:
        if (c == '\\')
          ++i;
        else if (c == '"')
          in = In::code;
        break;
      case In::literal:
        if (c == '\'') in = In::code;
        break;
      case In::ml_basic:
        if (c == '\\')
          ++i;
        else if (s.compare(i, 3, "\"\"\"") == 0)
          in = In::code, i += 2;
        break;
      case In::ml_literal:
        if (s.compare(i, 3, "'''") == 0) in = In::code, i += 2;
        break;
      case In::code:
        if (c == '#')
          in = In::comment;
        else if (s.compare(i, 3, "\"\"\"") == 0)
          in = In::ml_basic, i += 2;
        else if (s.compare(i, 3, "'''") == 0)
          in = In::ml_literal, i += 2;
        else if (c == '"')
          in = In::basic;
        else if (c == '\'')
          in = In::literal;
        else if (c == '[' || c == '{') {
          if (++depth > kMaxNesting)
            throw InputError(field, fmt::format("line {}: arrays or tables nested more than {} "
                                                "deep (no case key takes one)",
                                                line, kMaxNesting));
        } else if ((c == ']' || c == '}') && depth > 0) {
          --depth;
        }
        break;
    }
  }
  if (s.size() - line_start > kMaxLine)
    throw InputError(field, fmt::format("line {} is longer than {} characters", line, kMaxLine));
}

toml::value parse_value_text(const std::string& key, const std::string& text) {
  require_utf8(text, key);
  if (text.find_first_of("\n\r") != std::string::npos)
    throw InputError(key, "a --set value must be one line");
  require_shallow(text, key);
  // A TOML value ("1e7", "\"paper\"", "true"); bare words are taken as strings.
  try {
    std::istringstream in("x = " + text);
    const auto doc = toml::parse(in, "--set " + key);
    return toml::find(doc, "x");
  } catch (const std::exception&) {
    return toml::value(text);
  }
}

/// A TOML basic string: quotes, backslashes and control characters escaped,
/// so echoed and emitted case text reads back as the same value (an unescaped
/// quote in case.description let a crafted value inject [compare] keys into
/// the case files that `converge --emit` writes).
std::string toml_quote(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\')
      out += std::string("\\") + static_cast<char>(c);
    else if (c < 0x20 || c == 0x7F)
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
    else
      out += static_cast<char>(c);
  }
  return out + "\"";
}

}  // namespace tbeam
