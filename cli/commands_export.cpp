// cli/commands_export.cpp — `tbeam export calculix CASE DIR`: one call to
// verify::export_calculix, and what to run next.
#include <fmt/format.h>

#include "commands.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/calculix_study.hpp"
#include "tbeam/verify/export_calculix.hpp"
#include "tbeam/verify/process.hpp"

namespace tbeam::cli {

namespace {

/// " --set A --set B" for the commands that judge the deck's results.
std::string judging_words(const ResolvedCase& rc, const std::vector<std::string>& sets) {
  std::string out;
  for (const auto& set : verify::judging_sets(rc, sets)) out += " --set " + verify::shell_word(set);
  return out;
}

/// `export calculix CASE DIR --h LIST` (or --dt): the deck family.
int export_calculix_study(const CaseArgs& a, const ResolvedCase& rc, const std::string& dir,
                          const std::string& name, bool section_forces,
                          const verify::StudyValues& values) {
  check_output_dir(dir, "DIR");
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const auto& f : verify::calculix_study_files(dir, name, values.values.size()))
    outputs.emplace_back("DIR", f);
  check_distinct_paths(outputs, {{"CASE", a.case_path}});
  const auto e = verify::export_calculix_study(rc, dir, name, section_forces, values);
  for (std::size_t i = 0; i < e.runs.size(); ++i) {
    const auto& r = e.runs[i];
    fmt::print("wrote {} ({} = {:.4g}: {} beam nodes, {} increments of {:.4g} s, ccx ~{:.0f} s)\n",
               r.deck_path, to_string(values.param),
               values.param == verify::StudyParameter::h ? r.setup_h : r.dt, r.deck.beam_nodes,
               r.deck.increments, r.dt, r.deck.predicted_seconds);
  }
  const std::string sets = judging_words(rc, a.sets);
  const std::string where = std::filesystem::path(e.study_path).parent_path().string();
  fmt::print("  and {} (the study file)\nccx:    ~{:.0f} s predicted for all {} runs\n",
             e.study_path, e.predicted_seconds, e.runs.size());
  fmt::print("run:    for d in {}/run_*/; do (cd \"$d\" && ccx -i {}); done\n",
             verify::shell_word(where), verify::shell_word(name));
  fmt::print("order:  tbeam converge {}{} --study {} --formal-order P\n",
             verify::shell_word(a.case_path), sets, verify::shell_word(where));
  for (const auto& note : e.runs.front().notes) fmt::print("note:   {}\n", note);
  return 0;
}

}  // namespace

int cmd_export_calculix(const CaseArgs& a, const std::string& dir, const std::string& name,
                        bool section_forces, const std::string& h_list,
                        const std::string& dt_list) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (!h_list.empty() || !dt_list.empty())
    return export_calculix_study(a, rc, dir, name, section_forces,
                                 verify::study_values(h_list, "", dt_list));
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
  const std::string sets = judging_words(rc, a.sets);
  fmt::print("run:    cd {} && ccx -i {}\nverify: tbeam verify {}{} --fe-results {}\n",
             verify::shell_word(e.dir), verify::shell_word(name), verify::shell_word(a.case_path),
             sets, verify::shell_word(e.results_path));
  for (const auto& note : e.notes) fmt::print("note:   {}\n", note);
  return 0;
}

}  // namespace tbeam::cli
