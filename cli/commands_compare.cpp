// cli/commands_compare.cpp — `tbeam verify`, `tbeam converge`, `tbeam collect`:
// arguments in, verify/ called, text out, the verdict mapped to an exit code.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/study_emit.hpp"
#include "tbeam/verify/study_runner.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::cli {

using verify::VerifyRun;

namespace {

/// The verdict's exit code, and why it cannot judge on stderr.
ExitCode verdict_exit(const VerifyRun& r) {
  const ExitCode code = verify::exit_code(r);
  if (code == ExitCode::cannot_judge)
    std::cerr << "tbeam: cannot judge: " << r.v.gate.reason << '\n';
  return code;
}

}  // namespace

ExitCode cmd_verify(const CaseArgs& a, const std::string& json_path, const std::string& out_dir,
                    const std::string& fe_results, const std::string& junit_path) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!junit_path.empty()) check_output_file(junit_path, "--junit");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  auto outputs = files_in("--out", out_dir, verify::report_files());
  outputs.insert(outputs.begin(), {"--json", json_path});
  outputs.insert(outputs.begin(), {"--junit", junit_path});
  std::vector<std::pair<std::string, std::string>> inputs = {{"CASE", a.case_path}};
  for (const auto& path : interop::fe_results_inputs(fe_results))
    inputs.emplace_back("--fe-results", path);
  check_distinct_paths(outputs, inputs);
  verify::VerifyRequest request;
  request.fe_results = fe_results;
  request.progress = progress_wanted() ? &terminal_progress() : nullptr;
  request.on_plan = announce_plan;
  // Every verdict, exit 3 included, leaves its --json and --junit report.
  const VerifyRun r = verify::run_verify_reported(rc, request);
  print_warnings(r.warnings);
  // Files first, the table last: a failed write leaves no "RESULT: PASS" on stdout.
  if (!json_path.empty()) write_json(json_path, verify::verify_json(rc, r));
  if (!junit_path.empty())
    write_output(junit_path, [&](std::ostream& out) { out << verify::verify_junit(rc, r); });
  if (!out_dir.empty()) print_warnings(verify::write_report(rc, r, out_dir));
  fmt::print("{}", verify::verify_table(rc, r));
  if (!out_dir.empty()) fmt::print("  report: {}/report.md\n", out_dir);
  return verdict_exit(r);
}

namespace {

/// The study's table on stdout and its files; the rows from run_study or collect_study.
ExitCode report_study(std::vector<verify::StudyRow> rows, verify::StudyParameter param,
                      const std::string& csv_path, const std::string& json_path,
                      const std::string& out_dir) {
  const verify::Study s = verify::analyse_study(std::move(rows), param);
  fmt::print("{}", verify::study_table(s));
  if (!csv_path.empty()) verify::write_study_csv(s, csv_path);
  if (!json_path.empty()) write_json(json_path, verify::study_json(s));
  if (!out_dir.empty()) {
    const auto warnings = verify::write_study_dir(s, out_dir);
    print_warnings(warnings);
    if (warnings.empty()) fmt::print("  plot: {}/convergence.png\n", out_dir);
  }
  return ExitCode::ok;
}

/// `converge --emit`: the jobs written, and how to run and collect them.
ExitCode print_emitted_study(const ResolvedCase& rc, const verify::StudyValues& s,
                             const std::string& emit_dir) {
  const auto e = verify::emit_study(rc, s, emit_dir);
  const std::string tbeam = verify::shell_word(e.tbeam);
  fmt::print(
      "wrote {} case files and {}/jobs.txt (one command per line, e.g. `parallel < {}`); then "
      "`{} collect {} --param {}`\n",
      e.runs, emit_dir, verify::shell_word(emit_dir + "/jobs.txt"), tbeam,
      verify::shell_word(emit_dir), to_string(s.param));
  return ExitCode::ok;
}

/// --csv, --json, --out and --emit can be written.
void check_study_outputs(const CaseArgs& a, const StudyArgs& study) {
  if (a.csv != "-") check_output_file(a.csv, "--csv");
  if (!study.json.empty()) check_output_file(study.json, "--json");
  if (!study.out.empty()) check_output_dir(study.out, "--out");
  if (!study.emit.empty()) check_output_dir(study.emit, "--emit");
}

/// The files of a study of `runs` runs are distinct from CASE and each other.
void check_study_paths(const CaseArgs& a, const StudyArgs& study, std::size_t runs) {
  auto outputs = files_in("--out", study.out, verify::study_dir_files());
  for (const auto& f : files_in("--emit", study.emit, verify::emitted_study_files(runs)))
    outputs.push_back(f);
  outputs.insert(outputs.begin(), {{"--csv", a.csv}, {"--json", study.json}});
  check_distinct_paths(outputs, {{"CASE", a.case_path}});
}

}  // namespace

ExitCode cmd_converge(const CaseArgs& a, const StudyArgs& study) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_study_outputs(a, study);
  const verify::StudyValues s = verify::study_values(study.h, study.rtol, study.dt);
  check_study_paths(a, study, s.values.size());
  if (!study.emit.empty()) {
    if (a.csv != "-" || !study.json.empty() || !study.out.empty())
      throw InputError(a.csv != "-"          ? "--csv"
                       : !study.json.empty() ? "--json"
                                             : "--out",
                       "has no effect with --emit (no run is made; `tbeam collect` writes the "
                       "study)");
    return print_emitted_study(rc, s, study.emit);
  }
  verify::check_effective_steps(rc, s);
  const auto rows = verify::run_study(rc, s, study.jobs, print_warnings);
  return report_study(rows, s.param, a.csv == "-" ? "" : a.csv, study.json, study.out);
}

ExitCode cmd_collect(const std::string& dir, verify::StudyParameter param,
                     const std::string& json_path, const std::string& out_dir) {
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  std::vector<std::pair<std::string, std::string>> inputs;
  const auto files = verify::study_result_files(dir);
  for (const auto& f : files) inputs.emplace_back("DIR", f);
  auto outputs = files_in("--out", out_dir, verify::study_dir_files());
  outputs.insert(outputs.begin(), {"--json", json_path});
  check_distinct_paths(outputs, inputs);
  return report_study(verify::collect_study(dir, files, param), param, "", json_path, out_dir);
}

}  // namespace tbeam::cli
