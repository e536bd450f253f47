// verify/src/xml_text.hpp — text for the JUnit reports (verify's and a study's).
#pragma once

#include <string>

namespace tbeam::verify {

/// Text as XML attribute content (also valid as element content): valid
/// UTF-8 (core/text.hpp), markup escaped, control characters XML 1.0 forbids
/// shown as '?'.
std::string xml_escaped(const std::string& text);

}  // namespace tbeam::verify
