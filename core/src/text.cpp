#include "tbeam/core/text.hpp"

#include <fmt/format.h>

#include "tbeam/core/error.hpp"

namespace tbeam {

std::size_t utf8_sequence_length(const std::string& s, std::size_t i) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const unsigned c = p[i];
  const std::size_t len = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xE  ? 3
                          : (c >> 3) == 0x1E ? 4
                                             : 0;
  if (len == 0 || i + len > s.size()) return 0;
  unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
  for (std::size_t k = 1; k < len; ++k) {
    if ((p[i + k] & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (p[i + k] & 0x3F);
  }
  const unsigned min[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

std::size_t first_invalid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8_sequence_length(s, i);
    if (len == 0) return i;
    i += len;
  }
  return std::string::npos;
}

std::string valid_utf8(const std::string& s) {
  if (first_invalid_utf8(s) == std::string::npos) return s;
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8_sequence_length(s, i);
    if (len == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
      ++i;
    } else {
      out.append(s, i, len);
      i += len;
    }
  }
  return out;
}

void require_utf8_text(const std::string& s, const std::string& field, const std::string& what) {
  const std::size_t at = first_invalid_utf8(s);
  if (at == std::string::npos) return;
  throw InputError(field, fmt::format("'{}' is not valid UTF-8 (byte 0x{:02X} at offset {}): {}",
                                      valid_utf8(s), static_cast<unsigned char>(s[at]), at, what));
}

}  // namespace tbeam
