#include "xml_text.hpp"

#include "tbeam/core/text.hpp"

namespace tbeam::verify {

std::string xml_escaped(const std::string& text) {
  std::string out, utf8 = valid_utf8(text);
  for (const char* bad : {"\xEF\xBF\xBE", "\xEF\xBF\xBF"})  // U+FFFE, U+FFFF: not XML 1.0
    for (auto at = utf8.find(bad); at != std::string::npos; at = utf8.find(bad, at))
      utf8.replace(at, 3, "?");
  for (const unsigned char c : utf8) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      default:
        out += (c < 0x20 && c != '\t') ? '?' : static_cast<char>(c);  // not allowed in XML 1.0
    }
  }
  return out;
}

}  // namespace tbeam::verify
