// A CalculiX deck family and its study file (calculix_study.hpp).
#include "tbeam/verify/calculix_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"

namespace tbeam::verify {
namespace {

constexpr const char* kFormat = "tbeam-calculix-study";
constexpr int kVersion = 1;
constexpr const char* kFlag = "--study";

/// `dir` without trailing slashes ("run/" and "run" name one directory).
std::string without_trailing_slash(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

std::string run_dir_name(std::size_t i) {
  return fmt::format("run_{:02d}", i + 1);
}

InputError bad(const std::string& path, const std::string& what) {
  return InputError(kFlag, fmt::format("{}: {}", path, what));
}

/// The run `i` of the study file, checked.
std::pair<double, std::string> study_run(const nlohmann::json& run, const std::string& path,
                                         std::size_t i) {
  if (!run.is_object() || !run.contains("value") || !run["value"].is_number() ||
      !run.contains("results") || !run["results"].is_string())
    throw bad(path, fmt::format("runs[{}] needs a number \"value\" and a string \"results\"", i));
  const double value = run["value"].get<double>();
  const std::string results = run["results"].get<std::string>();
  if (!(value > 0) || results.empty() || results[0] == '/' ||
      results.find("..") != std::string::npos)
    throw bad(path, fmt::format("runs[{}]: value > 0 and a results path inside the directory", i));
  return {value, results};
}

}  // namespace

std::vector<std::string> calculix_study_files(const std::string& dir_given, const std::string& name,
                                              std::size_t runs) {
  const std::string dir = without_trailing_slash(dir_given);
  std::vector<std::string> files = {dir + "/" + kCalculixStudyFile};
  for (std::size_t i = 0; i < runs; ++i)
    for (auto& f : calculix_export_files(dir + "/" + run_dir_name(i), name))
      files.push_back(std::move(f));
  return files;
}

CalculixStudyExport export_calculix_study(const ResolvedCase& rc, const std::string& dir_given,
                                          const std::string& name, bool section_forces,
                                          const StudyValues& values) {
  const std::string dir = without_trailing_slash(dir_given);
  if (values.param == StudyParameter::rtol)
    throw InputError("--rtol", "a deck family is in --h or --dt (ccx runs fixed increments)");
  check_effective_steps(rc, values);
  std::vector<double> sorted = values.values;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());  // coarse to fine
  const fem::FemOptions base = fem_options(rc.c);
  std::vector<fem::FemOptions> options;
  for (double v : sorted) {
    fem::FemOptions o = base;
    (values.param == StudyParameter::h ? o.h : o.dt) = v;
    plan_calculix(rc, o);  // every refusal before anything is created
    options.push_back(o);
  }
  CalculixStudyExport e;
  nlohmann::json study = {{"format", kFormat},
                          {"version", kVersion},
                          {"case", rc.c.name},
                          {"parameter", to_string(values.param)},
                          {"runs", nlohmann::json::array()}};
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const std::string sub = run_dir_name(i);
    e.runs.push_back(export_calculix(rc, dir + "/" + sub, name, section_forces, options[i]));
    e.run_dirs.push_back(dir + "/" + sub);
    e.predicted_seconds += e.runs.back().deck.predicted_seconds;
    // the value the deck runs: fem.dt is rounded to whole steps per sample (fem plan)
    const double value = values.param == StudyParameter::h ? sorted[i] : e.runs.back().dt;
    study["runs"].push_back({{"value", value},
                             {"deck", sub + "/" + name + ".inp"},
                             {"results", sub + "/" + name + ".frd"}});
  }
  e.study_path = dir + "/" + kCalculixStudyFile;
  write_json(e.study_path, study);
  return e;
}

StudyFiles read_calculix_study(const std::string& dir_given, const std::string& case_name) {
  const std::string dir = without_trailing_slash(dir_given);
  const std::string path = dir + "/" + kCalculixStudyFile;
  constexpr std::size_t kMaxStudyFile = 1 << 20;  // ~100 bytes per run
  const nlohmann::json j =
      parse_json_text(read_regular_file(path, kMaxStudyFile, kFlag), kFlag, path);
  if (!j.is_object() || j.value("format", std::string()) != kFormat ||
      j.value("version", 0) != kVersion)
    throw bad(path, fmt::format("not a study file (\"format\": \"{}\", \"version\": {})", kFormat,
                                kVersion));
  if (j.value("case", std::string()) != case_name)
    throw bad(path, fmt::format("the decks were exported from case '{}', not '{}': judge them "
                                "against the case they were exported from",
                                j.value("case", std::string()), case_name));
  StudyFiles s;
  s.param = study_parameter(j.value("parameter", std::string()), kFlag);
  if (s.param == StudyParameter::rtol) throw bad(path, "\"parameter\" must be h or dt");
  const auto& runs = j.contains("runs") ? j["runs"] : nlohmann::json();
  if (!runs.is_array() || runs.empty() || runs.size() > kMaxStudyRuns)
    throw bad(path, fmt::format("\"runs\" must be a list of 1 to {} runs", kMaxStudyRuns));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto [value, results] = study_run(runs[i], path, i);
    const std::string file = dir + "/" + results;
    if (!std::filesystem::exists(file))
      throw InputError(kFlag,
                       fmt::format("{} is not there: run ccx first (cd {} && ccx -i {})", file,
                                   (std::filesystem::path(file).parent_path()).string(),
                                   std::filesystem::path(file).stem().string()));
    if (std::find(s.files.begin(), s.files.end(), file) != s.files.end())
      throw bad(path, fmt::format("runs[{}]: the results {} are another run's too", i, results));
    s.files.push_back(file);
    s.values.push_back(value);  // checked against the run information's own (study_files)
  }
  return s;
}

}  // namespace tbeam::verify
