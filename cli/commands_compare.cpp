// cli/commands_compare.cpp — `tbeam verify`, `tbeam converge`, `tbeam collect`:
// arguments in, verify/ called, text out, the verdict mapped to an exit code.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::cli {

using verify::VerifyRun;

namespace {

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "tbeam: warning: " << w << '\n';
}

int exit_code(const VerifyRun& r) {
  switch (r.v.gate.verdict) {
    case compare::Verdict::pass:
      return 0;
    case compare::Verdict::fail:
      return 1;
    case compare::Verdict::cannot_judge:
      break;
  }
  std::cerr << "tbeam: cannot judge: " << r.v.gate.reason << '\n';
  return 3;
}

}  // namespace

int cmd_verify(const CaseArgs& a, const std::string& json_path, const std::string& out_dir,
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
  request.progress = progress_wanted();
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
  return exit_code(r);
}

namespace {

struct StudyValues {
  verify::StudyParameter param = verify::StudyParameter::h;
  std::vector<double> values;
};

/// Exactly one of the lists, parsed and bounded.
StudyValues study_values(const std::string& h_list, const std::string& rtol_list,
                         const std::string& dt_list) {
  const int given = !h_list.empty() + !rtol_list.empty() + !dt_list.empty();
  if (given != 1)
    throw InputError("--h", "give exactly one of --h, --rtol, --dt (comma-separated values)");
  StudyValues s;
  s.param = !h_list.empty()      ? verify::StudyParameter::h
            : !rtol_list.empty() ? verify::StudyParameter::rtol
                                 : verify::StudyParameter::dt;
  const std::string list = !h_list.empty() ? h_list : !rtol_list.empty() ? rtol_list : dt_list;
  const std::string flag = std::string("--") + to_string(s.param);
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto r = parse_range(item, flag, 1e3);
    s.values.insert(s.values.end(), r.begin(), r.end());
  }
  if (s.values.size() < 2) throw InputError(flag, "a study needs at least two values");
  // each value is a full FE run (seconds to minutes)
  constexpr std::size_t kMaxStudyRuns = 64;
  if (s.values.size() > kMaxStudyRuns)
    throw InputError(flag, fmt::format("{} values; a study allows at most {} runs (each is a "
                                       "full FE run)",
                                       s.values.size(), kMaxStudyRuns));
  for (double v : s.values)
    if (!(v > 0)) throw InputError(flag, fmt::format("values must be > 0; got {}", v));
  verify::require_distinct(s.values, flag);
  return s;
}

int emit_study(const ResolvedCase& rc, const StudyValues& s, const std::string& emit_dir) {
  // jobs.txt is one command a line: a line break in the path would split one
  // (and run its second half as a command of its own).
  if (emit_dir.find_first_of("\n\r") != std::string::npos)
    throw InputError("--emit", "the directory name contains a line break");
  std::error_code ec;
  if (std::filesystem::is_directory(emit_dir, ec))
    for (const auto& e : std::filesystem::directory_iterator(emit_dir))
      if (e.path().extension() == ".json" && e.path().filename().string().rfind("run_", 0) == 0)
        throw InputError("--emit", fmt::format("'{}' holds results of an earlier study ({}): "
                                               "emit into an empty directory",
                                               emit_dir, e.path().filename().string()));
  std::filesystem::create_directories(emit_dir);
  // The build that emitted the jobs runs them, whatever is on PATH.
  const std::string tbeam = verify::shell_word(verify::self_executable());
  std::string jobs_txt;
  // Absolute paths: jobs.txt runs from wherever the user starts it.
  const std::string dir = std::filesystem::absolute(emit_dir).lexically_normal().string();
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const std::string stem = fmt::format("{}/run_{:02d}", dir, i);
    const std::string text = verify::emit_case(rc, s.param, s.values[i]);
    write_output(stem + ".toml", [&](std::ostream& o) { o << text; });
    const std::string q = verify::shell_word(stem);
    jobs_txt += fmt::format("{} verify {}.toml --json {}.json > {}.log 2>&1\n", tbeam, q, q, q);
  }
  write_output(emit_dir + "/jobs.txt", [&](std::ostream& o) { o << jobs_txt; });
  fmt::print(
      "wrote {} case files and {}/jobs.txt (one command per line, e.g. `parallel < {}`); then "
      "`{} collect {} --param {}`\n",
      s.values.size(), emit_dir, verify::shell_word(emit_dir + "/jobs.txt"), tbeam,
      verify::shell_word(emit_dir), to_string(s.param));
  return 0;
}

/// Newmark's step is rounded to a whole number of steps per sample spacing
/// (fem/plan): two requested steps that round to one would repeat a run and
/// give orders of 0/0. Refused, naming both.
void check_effective_steps(const ResolvedCase& rc, const StudyValues& s) {
  fem::FemOptions o = verify::fem_options(rc.c);
  o.integrator = fem::Integrator::newmark;
  std::vector<std::pair<double, double>> used;  // (effective, requested)
  for (double v : s.values) {
    o.dt = v;
    const double dt = fem::plan(rc.c.model, rc.load, o).dt;
    for (const auto& [eff, req] : used)
      if (eff == dt)
        throw InputError("--dt", fmt::format("{} s and {} s both run with the step {} s (a whole "
                                             "number of steps per sample): give steps that "
                                             "stay distinct, e.g. the sample spacing over 1, 2, "
                                             "4, … steps",
                                             format_exact(req), format_exact(v), format_exact(dt)));
    used.emplace_back(dt, v);
  }
}

/// Independent verify runs, `jobs` at a time.
std::vector<verify::StudyRow> run_study(const ResolvedCase& rc, const StudyValues& s, int jobs) {
  const fem::FemOptions base = verify::fem_options(rc.c);
  std::vector<verify::StudyRow> rows(s.values.size());
  std::size_t next = 0;
  while (next < s.values.size()) {
    std::vector<std::future<verify::StudyRow>> batch;
    const std::size_t start = next;
    for (int b = 0; b < jobs && next < s.values.size(); ++b, ++next)
      batch.push_back(std::async(std::launch::async, [&, i = next] {
        verify::VerifyRequest request;
        request.options = base;
        fem::FemOptions& o = *request.options;
        if (s.param == verify::StudyParameter::h) o.h = s.values[i];
        if (s.param == verify::StudyParameter::rtol)
          o.rtol = s.values[i], o.integrator = fem::Integrator::ida;
        if (s.param == verify::StudyParameter::dt)
          o.dt = s.values[i], o.integrator = fem::Integrator::newmark;
        const VerifyRun r = verify::run_verify(rc, request);
        print_warnings(r.warnings);
        if (r.v.gate.verdict == compare::Verdict::cannot_judge)
          throw NumericalError(fmt::format("the run with {} = {} cannot be judged: {}",
                                           to_string(s.param), s.values[i], r.v.gate.reason));
        return verify::study_row(r, s.param);
      }));
    for (std::size_t b = 0; b < batch.size(); ++b) rows[start + b] = batch[b].get();
  }
  return rows;
}

int report_study(std::vector<verify::StudyRow> rows, verify::StudyParameter param,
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
  return 0;
}

}  // namespace

int cmd_converge(const CaseArgs& a, const StudyArgs& study) {
  const std::string& json_path = study.json;
  const std::string& out_dir = study.out;
  const std::string& emit_dir = study.emit;
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (a.csv != "-") check_output_file(a.csv, "--csv");
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  if (!emit_dir.empty()) check_output_dir(emit_dir, "--emit");
  const StudyValues s = study_values(study.h, study.rtol, study.dt);
  {
    auto outputs = files_in("--out", out_dir, verify::study_dir_files());
    std::vector<std::string> emitted = {"jobs.txt"};
    for (std::size_t i = 0; i < s.values.size(); ++i)
      emitted.push_back(fmt::format("run_{:02d}.toml", i));
    for (const auto& f : files_in("--emit", emit_dir, emitted)) outputs.push_back(f);
    outputs.insert(outputs.begin(), {{"--csv", a.csv}, {"--json", json_path}});
    check_distinct_paths(outputs, {{"CASE", a.case_path}});
  }
  if (!emit_dir.empty()) {
    if (a.csv != "-" || !json_path.empty() || !out_dir.empty())
      throw InputError(a.csv != "-"         ? "--csv"
                       : !json_path.empty() ? "--json"
                                            : "--out",
                       "has no effect with --emit (no run is made; `tbeam collect` writes the "
                       "study)");
    return emit_study(rc, s, emit_dir);
  }
  if (s.param == verify::StudyParameter::dt) check_effective_steps(rc, s);
  return report_study(run_study(rc, s, study.jobs), s.param, a.csv == "-" ? "" : a.csv, json_path,
                      out_dir);
}

namespace {

/// A study directory's files (jobs.txt, run_NN.toml, run_NN.json) are a few
/// kB each; anything larger is not one of them.
constexpr std::size_t kMaxStudyFile = std::size_t{16} << 20;

/// The number of commands in DIR/jobs.txt, or -1 without one.
int jobs_listed(const std::string& dir) {
  const auto text = read_regular_file_if_present((std::filesystem::path(dir) / "jobs.txt").string(),
                                                 kMaxStudyFile, "DIR");
  if (!text) return -1;
  std::istringstream jobs(*text);
  int n = 0;
  for (std::string line; std::getline(jobs, line);) ++n;
  return n;
}

/// A run_NN.json of an emitted study must be one of jobs.txt's runs and hold
/// the parameter value its run_NN.toml was emitted with (a stale result of an
/// earlier study in the same directory would otherwise be mixed in). `got` is
/// the value the study row read from the JSON.
void check_belongs_to_study(const std::filesystem::path& json, verify::StudyParameter param,
                            double got, int listed) {
  if (listed < 0) return;
  const std::string stem = json.stem().string();  // run_NN
  int index = -1;
  if (std::sscanf(stem.c_str(), "run_%d", &index) != 1 || index < 0 || index >= listed)
    throw InputError("DIR", fmt::format("{} is not one of the {} runs jobs.txt lists (a result of "
                                        "an earlier study?)",
                                        json.string(), listed));
  const auto text = read_regular_file_if_present((json.parent_path() / (stem + ".toml")).string(),
                                                 kMaxStudyFile, "DIR");
  std::istringstream toml(text.value_or(""));
  std::string header;
  std::getline(toml, header);
  const std::string key = std::string("fem.") + to_string(param) + " = ";
  const auto at = header.rfind(key);
  if (at == std::string::npos) return;  // not emitted by converge: nothing to compare
  const double emitted = std::strtod(header.c_str() + at + key.size(), nullptr);
  // h and rtol are used as given; a dt is rounded to whole steps per sample,
  // down by less than a factor 2 (fem/plan: dt = s/ceil(s/dt))
  const double tol = param == verify::StudyParameter::dt ? 0.5 : 1e-12;
  if (!(std::abs(got - emitted) <= tol * std::abs(emitted)))
    throw InputError("DIR", fmt::format("{} holds {} = {}, but its case file was emitted with {} "
                                        "(a result of an earlier study?)",
                                        json.string(), to_string(param), got, emitted));
}

}  // namespace

int cmd_collect(const std::string& dir, verify::StudyParameter param, const std::string& json_path,
                const std::string& out_dir) {
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("DIR", fmt::format("'{}' is not a directory", dir));
  std::vector<verify::StudyRow> rows;
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json" && e.path().filename().string().rfind("run_", 0) == 0)
      inputs.emplace_back("DIR", e.path().string());
  auto outputs = files_in("--out", out_dir, verify::study_dir_files());
  outputs.insert(outputs.begin(), {"--json", json_path});
  check_distinct_paths(outputs, inputs);
  const int listed = jobs_listed(dir);
  for (const auto& [flag, file] : inputs) {
    const std::string text = read_regular_file(file, kMaxStudyFile, "DIR");
    const nlohmann::json j = parse_json_text(text, "DIR", file);
    rows.push_back(verify::row_from_json(j, param, file));
    check_belongs_to_study(file, param, rows.back().param, listed);
  }
  // An emitted study lists its runs in jobs.txt: every one must have its result.
  std::string missing;
  for (int n = 0; n < listed; ++n)
    if (!std::filesystem::exists(std::filesystem::path(dir) / fmt::format("run_{:02d}.json", n)))
      missing += fmt::format("{}run_{:02d}.json", missing.empty() ? "" : ", ", n);
  if (!missing.empty())
    throw InputError("DIR", fmt::format("{}/jobs.txt lists {} runs; missing: {} (a study from "
                                        "part of its runs is not the study asked for)",
                                        dir, listed, missing));
  std::vector<double> params;
  for (const auto& r : rows) params.push_back(r.param);
  if (rows.size() >= 2)
    verify::require_distinct(params, std::string("--param ") + to_string(param));
  if (rows.size() < 2)
    throw InputError("DIR", fmt::format("{} has fewer than two run_*.json results", dir));
  return report_study(rows, param, "", json_path, out_dir);
}

}  // namespace tbeam::cli
