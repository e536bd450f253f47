// libFuzzer target: the case-file parser with --set overrides (casefile/), and
// the FE and comparison options filled from the case (their declared ranges).
//
// Input: TOML text, optionally followed by a line "%%" and one override
// "section.key=value" per line. Every input must end in a Case or in
// tbeam::InputError (a message naming the key); anything else — another
// exception, a crash, a sanitizer report, a hang — is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tbeam/casefile/case.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/verify/resolved_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto split = input.find("\n%%\n");
  const std::string toml = input.substr(0, split);
  std::vector<std::string> sets;
  if (split != std::string::npos) {
    std::istringstream in(input.substr(split + 4));
    for (std::string line; std::getline(in, line);) sets.push_back(line);
  }
  try {
    static const auto keys = tbeam::verify::module_keys();
    const tbeam::Case c = tbeam::parse_case(toml, keys, sets, "fuzz");
    (void)tbeam::verify::fem_options(c);
    (void)tbeam::verify::gate_options(c);
    (void)tbeam::verify::external_options(c);
  } catch (const tbeam::InputError& e) {
    if (e.field().empty()) std::abort();  // every error names its field
  }
  return 0;
}
