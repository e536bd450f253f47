// libFuzzer target: a sweep directory's files as `collect` and `sweep-point`
// read them back (verify/src/sweep_files.hpp) — the manifest, then a point
// result, the input split at the first "\n%%\n". A manifest is refused with
// tbeam::InputError or passes every check; a checked manifest then gives the
// --dry-run table, and a point result is judged against its first point,
// without any other exception. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sweep_files.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/verify/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find("\n%%\n");
  const std::string manifest = text.substr(0, split);
  const std::string point = split == std::string::npos ? "" : text.substr(split + 4);
  nlohmann::json m;
  try {
    m = tbeam::verify::parse_manifest(manifest, "fuzz/manifest.json");
  } catch (const tbeam::InputError&) {
    return 0;
  }
  (void)tbeam::verify::sweep_plan_table(m);
  try {
    const auto j = tbeam::verify::parse_sweep_json(point, "fuzz/p00000.json");
    (void)tbeam::verify::point_result_problem(j, m, 0);
  } catch (const tbeam::InputError&) {
  }
  return 0;
}
