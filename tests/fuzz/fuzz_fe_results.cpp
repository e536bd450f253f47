// libFuzzer target: the --fe-results reader and the steady-state extraction
// (interop/fe_history.hpp, compare/external.hpp) on arbitrary bytes. Every input must end in a
// history (then extracted at a fixed load on a small window) or in
// tbeam::InputError; anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "tbeam/compare/external.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/interop/fe_history.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto h = tbeam::interop::read_external_history(in, "fuzz.csv");
    tbeam::MovingLoad L;
    L.v = 200.0;
    L.omega = (size % 2) ? 391.5 : 0.0;
    const auto s = tbeam::compare::extract_steady_state(h, L, {-0.5, 0.0, 0.5}, 2);
    for (const auto& z : s.q[0])
      if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) std::abort();  // no silent NaN
  } catch (const tbeam::InputError&) {
  } catch (const tbeam::CannotJudge&) {  // too few samples to show it is steady
  }
  return 0;
}
