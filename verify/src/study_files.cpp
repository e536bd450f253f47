// An order study of another code's result files (study_files.hpp).
#include "tbeam/verify/study_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "tbeam/compare/gate.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "tbeam/verify/study_runner.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::verify {
namespace {

constexpr const char* kFilesFlag = "--fe-results";
/// A value and a file's statement of it agree to this relative difference:
/// both are written round-trip exact, so only a decimal given by hand differs.
constexpr double kSameValue = 1e-9;

std::vector<std::string> split_commas(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) items.push_back(item);
  return items;
}

/// The values of `--h` or `--dt`, one per file.
std::vector<double> file_values(const std::string& list, const std::string& flag,
                                std::size_t files) {
  const std::vector<double> values =
      parse_value_list(list, flag, static_cast<double>(kMaxStudyRuns));
  if (values.size() != files)
    throw InputError(flag, fmt::format("{} values for {} files: give one per file of {}, in the "
                                       "same order",
                                       values.size(), files, kFilesFlag));
  for (double v : values)
    if (!(v > 0)) throw InputError(flag, fmt::format("values must be > 0; got {}", v));
  require_distinct(values, flag);
  return values;
}

/// The value a run of `param` has: given, or stated by its file.
double run_value(const StudyFiles& s, std::size_t i, const VerifyRun& run) {
  const char* name = to_string(s.param);
  const bool has =
      run.fem.is_object() && run.fem.contains("resolution") && run.fem["resolution"].contains(name);
  if (!std::isnan(s.values[i])) {
    const double given = s.values[i];
    if (has) {  // a value given must be the one the file states
      const double stated = run.fem["resolution"][name].get<double>();
      if (!(std::abs(stated - given) <= kSameValue * std::max(std::abs(stated), given)))
        throw InputError(std::string("--") + name,
                         fmt::format("{} states {} = {}, the study gives {}: the files and "
                                     "their values are out of step",
                                     s.files[i], name, format_exact(stated), format_exact(given)));
    }
    return given;
  }
  if (run.v.gate.verdict == compare::Verdict::cannot_judge && run.v.gate.whole_run && !has)
    return std::nan("");  // not read far enough to state it; the row says why
  const auto& stated = has ? run.fem["resolution"] : nlohmann::json();
  if (!stated.contains(name))
    throw InputError(std::string("--") + name,
                     fmt::format("{} states no {} (the FE history's '# {} = …' comment, the "
                                 "CalculiX run information's \"{}\"): give --{} with one value "
                                 "per file",
                                 s.files[i], name, name, name, name));
  return stated[name].get<double>();
}

}  // namespace

StudyFiles study_files(const std::string& fe_results, const std::string& h_list,
                       const std::string& dt_list, const std::string& param_name) {
  StudyFiles s;
  s.files = split_commas(fe_results);
  if (s.files.size() > kMaxStudyRuns)
    throw InputError(kFilesFlag, fmt::format("{} files; a study reads at most {}", s.files.size(),
                                             kMaxStudyRuns));
  std::set<std::string> seen;
  for (const auto& f : s.files) {
    if (f.empty()) throw InputError(kFilesFlag, "an empty file name in the list (FILE1,FILE2,…)");
    if (!seen.insert(f).second) throw InputError(kFilesFlag, fmt::format("'{}' is given twice", f));
  }
  if (!h_list.empty() && !dt_list.empty())
    throw InputError("--dt", "give at most one of --h and --dt with --fe-results");
  s.param = !h_list.empty()    ? StudyParameter::h
            : !dt_list.empty() ? StudyParameter::dt
                               : study_parameter(param_name, "--param");
  if (s.param == StudyParameter::rtol)
    throw InputError("--param",
                     "an order study of result files is in h or dt (an IDA "
                     "tolerance is not another code's resolution)");
  const std::string& list = !h_list.empty() ? h_list : dt_list;
  s.values = list.empty()
                 ? std::vector<double>(s.files.size(), std::nan(""))
                 : file_values(list, std::string("--") + to_string(s.param), s.files.size());
  return s;
}

std::vector<std::string> study_file_inputs(const StudyFiles& s) {
  std::vector<std::string> inputs;
  for (const auto& f : s.files)
    for (auto& p : interop::fe_results_inputs(f)) inputs.push_back(std::move(p));
  return inputs;
}

std::vector<StudyRow> judge_study_files(const ResolvedCase& rc, const StudyFiles& s) {
  std::vector<StudyRow> rows;
  std::vector<double> values;
  for (std::size_t i = 0; i < s.files.size(); ++i) {
    VerifyRequest request;
    request.fe_results = s.files[i];
    const VerifyRun run = run_verify_reported(rc, request);
    StudyRow row = study_row_at(run, run_value(s, i, run));
    row.source = s.files[i];
    if (!std::isnan(row.param)) values.push_back(row.param);
    rows.push_back(std::move(row));
  }
  require_distinct(values, std::string("--") + to_string(s.param));
  return rows;
}

}  // namespace tbeam::verify
