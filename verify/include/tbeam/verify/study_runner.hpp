// tbeam/verify/study_runner.hpp — a convergence study run in this process:
// the values asked for (one of h, rtol, dt), the FE options of each run, and
// the runs themselves, several at a time (`tbeam converge`; the analysis of
// the rows is study.hpp's, the emitted twin study_emit.hpp's).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tbeam/fem/options.hpp"
#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/study.hpp"

namespace tbeam::verify {

/// The values of a study in one parameter.
struct StudyValues {
  StudyParameter param = StudyParameter::h;
  std::vector<double> values;
};

/// Each value a full FE run: at most this many.
inline constexpr std::size_t kMaxStudyRuns = 64;

/// Exactly one of the lists `--h`, `--rtol`, `--dt` (comma-separated values
/// or FROM:TO:STEP ranges), parsed and bounded: at least two values, at most
/// kMaxStudyRuns, each > 0, distinct (InputError naming the flag).
StudyValues study_values(const std::string& h_list, const std::string& rtol_list,
                         const std::string& dt_list);

/// The integrator a study in `param` runs, whatever the case says: an rtol
/// study IDA's, a dt study Newmark's (each parameter belongs to one); an h
/// study the case's (nullopt).
std::optional<fem::Integrator> study_integrator(StudyParameter param);

/// `base` with fem.<param> = value and the study's integrator.
fem::FemOptions study_run_options(fem::FemOptions base, StudyParameter param, double value);

/// Newmark's step is rounded to a whole number of steps per sample spacing
/// (fem plan): two steps of a dt study that round to one would repeat a run
/// and give orders of 0/0. InputError("--dt") naming both.
void check_effective_steps(const ResolvedCase& rc, const StudyValues& s);

/// One batch's warnings (from planning each FE run), in run order.
using StudyWarnings = std::function<void(const std::vector<std::string>&)>;

/// Each value one verify run of `rc` (study_run_options), `jobs` at a time,
/// rows in the order of the values. Each run's warnings are collected and
/// handed to `on_warnings` on the calling thread when its batch has ended
/// (nothing is printed from a worker). A run that cannot be judged throws
/// NumericalError naming its value, once its batch has ended.
std::vector<StudyRow> run_study(const ResolvedCase& rc, const StudyValues& s, int jobs,
                                const StudyWarnings& on_warnings = {});

}  // namespace tbeam::verify
