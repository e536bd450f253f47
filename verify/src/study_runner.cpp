// A convergence study run in this process (study_runner.hpp).
#include "tbeam/verify/study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <future>

#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "tbeam/fem/plan.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::verify {
namespace {

/// What one run of a batch left: its row, or the error that ended it.
struct RunOutcome {
  StudyRow row{};
  std::vector<std::string> warnings;
  std::exception_ptr error;
};

RunOutcome run_one(const ResolvedCase& rc, const fem::FemOptions& base, StudyParameter param,
                   double value) {
  RunOutcome out;
  try {
    VerifyRequest request;
    request.options = study_run_options(base, param, value);
    const VerifyRun r = run_verify(rc, request);
    out.warnings = r.warnings;
    if (r.v.gate.verdict == compare::Verdict::cannot_judge)
      throw NumericalError(fmt::format("the run with {} = {} cannot be judged: {}",
                                       to_string(param), value, r.v.gate.reason));
    out.row = study_row(r, param);
  } catch (...) {
    out.error = std::current_exception();
  }
  return out;
}

}  // namespace

StudyValues study_values(const std::string& h_list, const std::string& rtol_list,
                         const std::string& dt_list) {
  const int given = !h_list.empty() + !rtol_list.empty() + !dt_list.empty();
  if (given != 1)
    throw InputError("--h", "give exactly one of --h, --rtol, --dt (comma-separated values)");
  StudyValues s;
  s.param = !h_list.empty()      ? StudyParameter::h
            : !rtol_list.empty() ? StudyParameter::rtol
                                 : StudyParameter::dt;
  const std::string list = !h_list.empty() ? h_list : !rtol_list.empty() ? rtol_list : dt_list;
  const std::string flag = std::string("--") + to_string(s.param);
  s.values = parse_value_list(list, flag, 1e3);
  if (s.values.size() < 2) throw InputError(flag, "a study needs at least two values");
  if (s.values.size() > kMaxStudyRuns)
    throw InputError(flag, fmt::format("{} values; a study allows at most {} runs (each is a "
                                       "full FE run)",
                                       s.values.size(), kMaxStudyRuns));
  for (double v : s.values)
    if (!(v > 0)) throw InputError(flag, fmt::format("values must be > 0; got {}", v));
  require_distinct(s.values, flag);
  return s;
}

std::optional<fem::Integrator> study_integrator(StudyParameter param) {
  switch (param) {
    case StudyParameter::rtol:
      return fem::Integrator::ida;
    case StudyParameter::dt:
      return fem::Integrator::newmark;
    case StudyParameter::h:
      break;
  }
  return std::nullopt;
}

fem::FemOptions study_run_options(fem::FemOptions o, StudyParameter param, double value) {
  switch (param) {
    case StudyParameter::h:
      o.h = value;
      break;
    case StudyParameter::rtol:
      o.rtol = value;
      break;
    case StudyParameter::dt:
      o.dt = value;
      break;
  }
  if (const auto integrator = study_integrator(param)) o.integrator = *integrator;
  // The study's finest error must stay above the start-up transient: the
  // planned travel (docs/fem.md, "Stop on evidence").
  if (o.stop == fem::StopRule::evidence)
    throw InputError(keys::kFemStop,
                     "\"evidence\": a convergence study of tbeam's own runs runs the planned "
                     "travel (its finest error must stay above the transient); allowed in a "
                     "study: \"planned\" or \"auto\"");
  o.stop = fem::StopRule::planned;
  // Its domain the same at every level: the buffers at the rule's level, not probed per run
  // (a probe may take another level at another h; docs/fem.md, "Buffers and layers").
  if (std::isnan(o.buffer_level)) o.buffer_level = fem::kBufferLevel;
  return o;
}

void check_effective_steps(const ResolvedCase& rc, const StudyValues& s) {
  if (s.param != StudyParameter::dt) return;
  const fem::FemOptions base = fem_options(rc.c);
  std::vector<std::pair<double, double>> used;  // (effective, requested)
  for (double v : s.values) {
    const double dt = plan_fem(rc, study_run_options(base, s.param, v)).dt;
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

std::vector<StudyRow> run_study(const ResolvedCase& rc, const StudyValues& s, int jobs,
                                const StudyWarnings& on_warnings) {
  const fem::FemOptions base = fem_options(rc.c);
  std::vector<StudyRow> rows(s.values.size());
  const std::size_t per_batch = static_cast<std::size_t>(std::max(1, jobs));
  for (std::size_t start = 0; start < s.values.size(); start += per_batch) {
    const std::size_t end = std::min(s.values.size(), start + per_batch);
    std::vector<std::future<RunOutcome>> batch;
    for (std::size_t i = start; i < end; ++i)
      batch.push_back(std::async(std::launch::async, run_one, std::cref(rc), std::cref(base),
                                 s.param, s.values[i]));
    std::vector<std::string> warnings;
    std::exception_ptr error;
    for (std::size_t b = 0; b < batch.size(); ++b) {
      RunOutcome r = batch[b].get();
      warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
      if (r.error && !error) error = r.error;
      rows[start + b] = std::move(r.row);
    }
    if (on_warnings && !warnings.empty()) on_warnings(warnings);
    if (error) std::rethrow_exception(error);
  }
  return rows;
}

}  // namespace tbeam::verify
