// cli/commands_export.cpp — `tbeam export calculix CASE DIR`: one call to
// verify::export_calculix, and what to run next.
#include <fmt/format.h>

#include "commands.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/export_calculix.hpp"
#include "tbeam/verify/process.hpp"

namespace tbeam::cli {

int cmd_export_calculix(const CaseArgs& a, const std::string& dir, const std::string& name,
                        bool section_forces) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  const auto files = verify::calculix_export_files(dir, name);
  check_output_dir(dir, "DIR");
  check_distinct_paths({{"DIR", files[0]}, {"DIR", files[1]}}, {{"CASE", a.case_path}});
  const auto e = verify::export_calculix(rc, dir, name, section_forces);
  fmt::print(
      "wrote {} ({} beam nodes, {} increments of {:.4g} s, output every {}, {} output "
      "nodes)\n  and {}\n",
      e.deck_path, e.deck.beam_nodes, e.deck.increments, e.dt, e.deck.output_stride,
      e.deck.output_nodes, e.run_info_path);
  fmt::print(
      "ccx:    ~{:.0f} s predicted (measured {:g} s per beam node and increment, ccx "
      "2.20, one core)\n",
      e.deck.predicted_seconds, interop::kCalculixSecondsPerNodeIncrement);
  std::string sets;
  for (const auto& set : a.sets) sets += " --set " + verify::shell_word(set);
  fmt::print("run:    cd {} && ccx -i {}\nverify: tbeam verify {}{} --fe-results {}\n",
             verify::shell_word(e.dir), verify::shell_word(name), verify::shell_word(a.case_path),
             sets, verify::shell_word(e.results_path));
  for (const auto& note : e.notes) fmt::print("note:   {}\n", note);
  return 0;
}

}  // namespace tbeam::cli
