// libFuzzer target: the CalculiX readers (interop/calculix_results.hpp) on arbitrary
// bytes — the run-information JSON, the .frd, and the .dat with a deck (the
// input split at the first "%%\n": deck before, .dat after). Every input must
// end in a history (then extracted at a fixed load on a small window) or in
// tbeam::InputError; anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "tbeam/compare/external.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/interop/calculix_results.hpp"

namespace {

void extract(const tbeam::interop::ExternalHistory& h, std::size_t size) {
  tbeam::MovingLoad L;
  L.v = 200.0;
  L.omega = (size % 2) ? 391.5 : 0.0;
  try {
    const auto s = tbeam::compare::extract_steady_state(h, L, {-0.5, 0.0, 0.5}, 1);
    for (const auto& z : s.q[0])
      if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) std::abort();  // no silent NaN
  } catch (const tbeam::InputError&) {
  } catch (const tbeam::CannotJudge&) {  // too few samples to show it is steady
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tbeam::interop::CalculixRunInfo info;
  info.x_start = 0.0;
  info.dt = 2.5e-4;
  info.M_component = "SZX";
  info.V_component = "-SXX";
  try {
    (void)tbeam::interop::parse_calculix_run_info(text, "fuzz.tbeam.json");
  } catch (const tbeam::InputError&) {
  }
  try {
    std::istringstream in(text);
    extract(tbeam::interop::read_calculix_frd(in, "fuzz.frd", info), size);
  } catch (const tbeam::InputError&) {
  }
  const auto cut = text.find("%%\n");
  if (cut == std::string::npos) return 0;
  try {
    std::istringstream deck(text.substr(0, cut)), dat(text.substr(cut + 3));
    extract(tbeam::interop::read_calculix_dat(dat, "fuzz.dat", deck, "fuzz.inp", info), size);
  } catch (const tbeam::InputError&) {
  }
  return 0;
}
