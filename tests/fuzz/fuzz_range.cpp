// libFuzzer target: the FROM:TO:STEP parser of the command line (core/range).
// Every input ends in at most 1e7 finite, ascending values or in InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/core/range.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256) return 0;  // a range is a short flag value
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto v = tbeam::parse_range(text, "--x1");
    if (v.empty() || v.size() > 10'000'000) std::abort();
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) std::abort();
  } catch (const tbeam::InputError&) {
  }
  return 0;
}
