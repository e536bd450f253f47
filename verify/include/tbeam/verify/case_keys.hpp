// tbeam/verify/case_keys.hpp — every case key, and the key reference generated
// from their declarations (docs/case-files.md is this text; a test keeps the
// committed file equal to it, so the reference cannot drift from the code).
#pragma once

#include <string>
#include <vector>

#include "tbeam/core/options.hpp"

namespace tbeam::verify {

/// casefile's own keys, then the modules' (module_keys()), in echo order.
std::vector<OptionInfo> all_case_keys();

/// docs/case-files.md: one table per section, with the prose around it.
std::string case_keys_markdown();

/// One line per key for a terminal: key, type, default, allowed, help.
std::string case_keys_text();

}  // namespace tbeam::verify
