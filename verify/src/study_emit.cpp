// A convergence study as emitted jobs, and read back (study_emit.hpp).
#include "tbeam/verify/study_emit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/process.hpp"

namespace tbeam::verify {
namespace fs = std::filesystem;
namespace {

/// A study directory's files (jobs.txt, run_NN.toml, run_NN.json) are a few
/// kB each; anything larger is not one of them.
constexpr std::size_t kMaxStudyFile = std::size_t{16} << 20;

/// "run_07": the stem of run 7's files.
std::string run_stem(std::size_t i) {
  return fmt::format("run_{:02d}", i);
}

bool is_result_name(const fs::path& p) {
  return p.extension() == ".json" && p.filename().string().rfind("run_", 0) == 0;
}

/// "fem.h = ": on an emitted case's first line, followed by the run's value.
std::string value_tag(StudyParameter param) {
  return std::string("fem.") + to_string(param) + " = ";
}

/// The value an emitted case's first line names, or nullopt when the case
/// was not emitted by converge.
std::optional<double> emitted_value(const std::string& toml, StudyParameter param) {
  std::istringstream in(toml);
  std::string first;
  std::getline(in, first);
  const std::string tag = value_tag(param);
  const auto at = first.rfind(tag);
  if (at == std::string::npos) return std::nullopt;
  return std::strtod(first.c_str() + at + tag.size(), nullptr);
}

/// The number of commands in DIR/jobs.txt, or -1 without one.
int jobs_listed(const std::string& dir) {
  const auto text =
      read_regular_file_if_present((fs::path(dir) / "jobs.txt").string(), kMaxStudyFile, "DIR");
  if (!text) return -1;
  std::istringstream jobs(*text);
  int n = 0;
  for (std::string line; std::getline(jobs, line);) ++n;
  return n;
}

/// A run_NN.json of an emitted study must be one of jobs.txt's runs and hold
/// the parameter value its run_NN.toml was emitted with (a stale result of an
/// earlier study in the same directory would otherwise be mixed in). `got` is
/// the value the study row read from the JSON; NaN (a run not judged that wrote
/// none) is set to the emitted value.
void check_belongs_to_study(const fs::path& json, StudyParameter param, double& got, int listed) {
  if (listed < 0) return;
  const std::string stem = json.stem().string();  // run_NN
  int index = -1;
  if (std::sscanf(stem.c_str(), "run_%d", &index) != 1 || index < 0 || index >= listed)
    throw InputError("DIR", fmt::format("{} is not one of the {} runs jobs.txt lists (a result of "
                                        "an earlier study?)",
                                        json.string(), listed));
  const auto text = read_regular_file_if_present((json.parent_path() / (stem + ".toml")).string(),
                                                 kMaxStudyFile, "DIR");
  const auto emitted = emitted_value(text.value_or(""), param);
  if (!emitted) return;   // not emitted by converge: nothing to compare
  if (std::isnan(got)) {  // a run not judged, that wrote no value: the job's
    got = *emitted;
    return;
  }
  // h and rtol are used as given; a dt is rounded to whole steps per sample,
  // down by less than a factor 2 (fem plan: dt = s/ceil(s/dt))
  const double tol = param == StudyParameter::dt ? 0.5 : 1e-12;
  if (!(std::abs(got - *emitted) <= tol * std::abs(*emitted)))
    throw InputError("DIR", fmt::format("{} holds {} = {}, but its case file was emitted with {} "
                                        "(a result of an earlier study?)",
                                        json.string(), to_string(param), got, *emitted));
}

/// Every run jobs.txt lists must have its result.
void require_every_result(const std::string& dir, int listed) {
  std::string missing;
  for (int n = 0; n < listed; ++n)
    if (!fs::exists(fs::path(dir) / (run_stem(static_cast<std::size_t>(n)) + ".json")))
      missing += fmt::format("{}{}.json", missing.empty() ? "" : ", ",
                             run_stem(static_cast<std::size_t>(n)));
  if (!missing.empty())
    throw InputError("DIR", fmt::format("{}/jobs.txt lists {} runs; missing: {} (a study from "
                                        "part of its runs is not the study asked for)",
                                        dir, listed, missing));
}

}  // namespace

// The resolved lines are "section.key = value" with TOML-escaped strings
// (casefile), so the emitted case reads back as the resolved one.
std::string emit_case(const ResolvedCase& rc, StudyParameter param, double value) {
  std::vector<std::pair<std::string, std::string>> set = {
      {std::string("fem.") + to_string(param), format_exact(value)}};
  if (const auto integrator = study_integrator(param))
    set.emplace_back(keys::kFemIntegrator, fmt::format("\"{}\"", fem::to_string(*integrator)));
  // As a study run in-process: the planned travel (study_run_options).
  (void)study_run_options(fem_options(rc.c), param, value);  // refuses what a study cannot run
  set.emplace_back(keys::kFemStop, "\"planned\"");
  return case_text(rc.c, set,
                   fmt::format("generated by tbeam converge from {}; {}{}", rc.c.source,
                               value_tag(param), format_exact(value)));
}

std::vector<std::string> emitted_study_files(std::size_t runs) {
  std::vector<std::string> names = {"jobs.txt"};
  for (std::size_t i = 0; i < runs; ++i) names.push_back(run_stem(i) + ".toml");
  return names;
}

EmittedStudy emit_study(const ResolvedCase& rc, const StudyValues& s, const std::string& emit_dir) {
  // jobs.txt is one command a line: a line break in the path would split one
  // (and run its second half as a command of its own).
  if (emit_dir.find_first_of("\n\r") != std::string::npos)
    throw InputError("--emit", "the directory name contains a line break");
  std::error_code ec;
  if (fs::is_directory(emit_dir, ec))
    for (const auto& e : fs::directory_iterator(emit_dir))
      if (is_result_name(e.path()))
        throw InputError("--emit", fmt::format("'{}' holds results of an earlier study ({}): "
                                               "emit into an empty directory",
                                               emit_dir, e.path().filename().string()));
  fs::create_directories(emit_dir);
  // The build that emitted the jobs runs them, whatever is on PATH.
  EmittedStudy out{s.values.size(), self_executable()};
  const std::string tbeam = shell_word(out.tbeam);
  std::string jobs_txt;
  // Absolute paths: jobs.txt runs from wherever the user starts it.
  const std::string dir = fs::absolute(emit_dir).lexically_normal().string();
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const std::string stem = dir + "/" + run_stem(i);
    const std::string text = emit_case(rc, s.param, s.values[i]);
    write_output(stem + ".toml", [&](std::ostream& o) { o << text; });
    const std::string q = shell_word(stem);
    jobs_txt += fmt::format("{} verify {}.toml --json {}.json > {}.log 2>&1\n", tbeam, q, q, q);
  }
  write_output(emit_dir + "/jobs.txt", [&](std::ostream& o) { o << jobs_txt; });
  return out;
}

std::vector<std::string> study_result_files(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("DIR", fmt::format("'{}' is not a directory", dir));
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (is_result_name(e.path())) files.push_back(e.path().string());
  return files;
}

std::vector<StudyRow> collect_study(const std::string& dir, const std::vector<std::string>& files,
                                    StudyParameter param) {
  const int listed = jobs_listed(dir);
  std::vector<StudyRow> rows;
  for (const auto& file : files) {
    const std::string text = read_regular_file(file, kMaxStudyFile, "DIR");
    const nlohmann::json j = parse_json_text(text, "DIR", file);
    rows.push_back(row_from_json(j, param, file));
    check_belongs_to_study(file, param, rows.back().param, listed);
    if (std::isnan(rows.back().param))
      throw InputError("DIR", fmt::format("{}: this run could not be judged ({}) and its {} is "
                                          "known neither from it nor from an emitted case file",
                                          file, rows.back().reason, to_string(param)));
  }
  // An emitted study lists its runs in jobs.txt: every one must have its result.
  require_every_result(dir, listed);
  std::vector<double> params;
  for (const auto& r : rows) params.push_back(r.param);
  if (rows.size() >= 2) require_distinct(params, std::string("--param ") + to_string(param));
  if (rows.size() < 2)
    throw InputError("DIR", fmt::format("{} has fewer than two run_*.json results", dir));
  return rows;
}

}  // namespace tbeam::verify
