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
#include "tbeam/verify/calculix_study.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/study_emit.hpp"
#include "tbeam/verify/study_files.hpp"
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

/// Where a study's reports go.
struct StudyOutputs {
  std::string csv, json, out, junit, case_name;
};

/// The exit code of a study: its verdict (study.hpp's study_verdict).
ExitCode study_exit(const verify::Study& s) {
  const ExitCode code = verify::exit_code(verify::study_verdict(s));
  if (code != ExitCode::cannot_judge) return code;
  std::cerr << "tbeam: cannot judge the study: "
            << (s.order ? s.order->reason
                        : std::string("a run, or a quantity of one, cannot be judged"))
            << '\n';
  return ExitCode::cannot_judge;
}

/// The study's table on stdout and its files; the rows from run_study,
/// collect_study or judge_study_files.
ExitCode report_study(std::vector<verify::StudyRow> rows, verify::StudyParameter param,
                      const StudyOutputs& to,
                      const std::optional<compare::OrderGateOptions>& order = {}) {
  const verify::Study s = verify::analyse_study(std::move(rows), param, order);
  // Files first, the table last: a failed write leaves no "ORDER: PASS" on stdout.
  if (!to.csv.empty()) verify::write_study_csv(s, to.csv);
  if (!to.json.empty()) write_json(to.json, verify::study_json(s));
  if (!to.junit.empty())
    write_output(to.junit, [&](std::ostream& o) { o << verify::study_junit(s, to.case_name); });
  std::vector<std::string> plot_warnings;
  if (!to.out.empty()) plot_warnings = verify::write_study_dir(s, to.out);
  fmt::print("{}", verify::study_table(s));
  print_warnings(plot_warnings);
  if (!to.out.empty() && plot_warnings.empty()) fmt::print("  plot: {}/convergence.png\n", to.out);
  return study_exit(s);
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

/// --csv, --json, --junit, --out and --emit can be written.
void check_study_outputs(const CaseArgs& a, const StudyArgs& study) {
  if (a.csv != "-") check_output_file(a.csv, "--csv");
  if (!study.json.empty()) check_output_file(study.json, "--json");
  if (!study.junit.empty()) check_output_file(study.junit, "--junit");
  if (!study.out.empty()) check_output_dir(study.out, "--out");
  if (!study.emit.empty()) check_output_dir(study.emit, "--emit");
}

/// The files of a study of `runs` runs are distinct from CASE and each other.
void check_study_paths(const CaseArgs& a, const StudyArgs& study, std::size_t runs,
                       const std::vector<std::string>& inputs = {}) {
  auto outputs = files_in("--out", study.out, verify::study_dir_files());
  for (const auto& f : files_in("--emit", study.emit, verify::emitted_study_files(runs)))
    outputs.push_back(f);
  outputs.insert(outputs.begin(),
                 {{"--csv", a.csv}, {"--json", study.json}, {"--junit", study.junit}});
  std::vector<std::pair<std::string, std::string>> read = {{"CASE", a.case_path}};
  for (const auto& f : inputs) read.emplace_back("--fe-results", f);
  check_distinct_paths(outputs, read);
}

/// The order gate's options, when formal orders are given; --junit needs them
/// (a JUnit report is a judgement).
std::optional<compare::OrderGateOptions> order_options(const StudyArgs& study) {
  if (study.formal_order.empty()) {
    if (!study.junit.empty())
      throw InputError("--junit", "needs --formal-order (a JUnit report judges the orders)");
    if (study.order_band != compare::kDefaultOrderBand)
      throw InputError("--order-band", "needs --formal-order (the band is around it)");
    return std::nullopt;
  }
  auto o = compare::parse_formal_orders(study.formal_order, "--formal-order");
  // Above 0.5 an order lost (P − 1) would pass: the band decides between them.
  if (!(study.order_band > 0 && study.order_band <= compare::kDefaultOrderBand))
    throw InputError("--order-band", fmt::format("{} is outside (0, {}]", study.order_band,
                                                 compare::kDefaultOrderBand));
  o.band = study.order_band;
  return o;
}

StudyOutputs study_outputs(const CaseArgs& a, const StudyArgs& study, const ResolvedCase& rc) {
  return {a.csv == "-" ? "" : a.csv, study.json, study.out, study.junit, rc.c.name};
}

/// `converge CASE --fe-results F1,F2,…`: another code's runs judged as a study.
ExitCode converge_files(const CaseArgs& a, const StudyArgs& study, const ResolvedCase& rc) {
  if (!study.rtol.empty())
    throw InputError("--rtol", "an order study of result files is in --h or --dt");
  if (!study.emit.empty())
    throw InputError("--emit", "has no effect with --fe-results (the runs are already made)");
  if (study.jobs_given)
    throw InputError("--jobs", "has no effect with --fe-results (the files are read in turn)");
  if (study.param_given_converge &&
      (!study.h.empty() || !study.dt.empty() || !study.study_dir.empty()))
    throw InputError("--param",
                     "has no effect beside --h, --dt or --study (they name the "
                     "parameter)");
  const auto order = order_options(study);
  if (!study.study_dir.empty() &&
      (!study.fe_results.empty() || !study.h.empty() || !study.dt.empty()))
    throw InputError("--study",
                     "the study file gives the runs and their values: no "
                     "--fe-results, --h or --dt beside it");
  const auto files = study.study_dir.empty()
                         ? verify::study_files(study.fe_results, study.h, study.dt, study.param)
                         : verify::read_calculix_study(study.study_dir, rc.c.name);
  auto inputs = verify::study_file_inputs(files);
  if (!study.study_dir.empty())
    inputs.push_back(study.study_dir + "/" + verify::kCalculixStudyFile);
  check_study_paths(a, study, 0, inputs);
  return report_study(verify::judge_study_files(rc, files), files.param,
                      study_outputs(a, study, rc), order);
}

}  // namespace

ExitCode cmd_converge(const CaseArgs& a, const StudyArgs& study) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_study_outputs(a, study);
  if (!study.fe_results.empty() || !study.study_dir.empty()) return converge_files(a, study, rc);
  const auto order = order_options(study);
  if (order && !study.rtol.empty())
    throw InputError("--formal-order",
                     "an rtol study has no formal order (IDA's tolerance is "
                     "not a step): judge --h or --dt studies");
  const verify::StudyValues s = verify::study_values(study.h, study.rtol, study.dt);
  check_study_paths(a, study, s.values.size());
  if (!study.emit.empty()) {
    if (a.csv != "-" || !study.json.empty() || !study.out.empty() || order)
      throw InputError(a.csv != "-"          ? "--csv"
                       : !study.json.empty() ? "--json"
                       : !study.out.empty()  ? "--out"
                                             : "--formal-order",
                       "has no effect with --emit (no run is made; `tbeam collect` writes the "
                       "study)");
    return print_emitted_study(rc, s, study.emit);
  }
  verify::check_effective_steps(rc, s);
  const auto rows = verify::run_study(rc, s, study.jobs, print_warnings);
  return report_study(rows, s.param, study_outputs(a, study, rc), order);
}

ExitCode cmd_collect_sweep_orders(const std::string& dir, const StudyArgs& study) {
  if (study.collect_outputs_given)
    throw InputError("--study",
                     "writes orders.csv and orders.json in DIR: --json, --out, --map "
                     "and --param have no effect beside it");
  if (study.formal_order.empty())
    throw InputError("--formal-order", "--study needs the formal order(s) it judges");
  const auto order = order_options(study);
  const auto param = verify::study_parameter(study.param_given, "--study");
  if (param == verify::StudyParameter::rtol)
    throw InputError("--study", "an order map is in h or dt");
  ExitCode code = ExitCode::ok;
  fmt::print("{}", verify::collect_sweep_orders(dir, param, *order, code));
  return code;
}

ExitCode cmd_collect(const std::string& dir, verify::StudyParameter param,
                     const std::string& json_path, const std::string& out_dir,
                     const StudyArgs& study) {
  const auto order = order_options(study);
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  std::vector<std::pair<std::string, std::string>> inputs;
  const auto files = verify::study_result_files(dir);
  for (const auto& f : files) inputs.emplace_back("DIR", f);
  auto outputs = files_in("--out", out_dir, verify::study_dir_files());
  outputs.insert(outputs.begin(), {"--json", json_path});
  check_distinct_paths(outputs, inputs);
  return report_study(verify::collect_study(dir, files, param), param,
                      {"", json_path, out_dir, "", ""}, order);
}

}  // namespace tbeam::cli
