#include "tbeam/verify/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <map>

#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/plots.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;
using compare::kQuantityNames;

/// sqrt(mean |q|²); NaN for an empty series.
double rms(const std::vector<std::complex<double>>& q) {
  if (q.empty()) return std::nan("");
  double sum = 0;
  for (const auto& z : q) sum += std::norm(z);
  return std::sqrt(sum / static_cast<double>(q.size()));
}

/// Each quantity's steadiness floor from a verify JSON's "fem": another code's
/// measured drift, tbeam's planned transient; NaN where not known.
std::array<double, kQuantities> evidence_floor(const nlohmann::json& fem) {
  std::array<double, kQuantities> floor;
  floor.fill(std::nan(""));
  if (!fem.is_object()) return floor;
  if (fem.contains("steady") && fem["steady"].contains("drift"))
    for (int k = 0; k < kQuantities; ++k)
      if (fem["steady"]["drift"].contains(kQuantityNames[k]))
        floor[k] = fem["steady"]["drift"][kQuantityNames[k]].get<double>();
  if (fem.contains("transient_floor") && fem["transient_floor"].is_number())
    floor.fill(fem["transient_floor"].get<double>());
  return floor;
}

/// An error norm as verify's JSON writes it: a number, or null for NaN (a
/// quantity that was not judged).
double error_or_nan(const nlohmann::json& v) {
  return v.is_null() ? std::nan("") : v.get<double>();
}

StudyRow row_from_json_unchecked(const nlohmann::json& j, StudyParameter param) {
  StudyRow r{};
  r.rms_fe.fill(std::nan(""));
  r.rms_exact.fill(std::nan(""));
  if (param == StudyParameter::h)
    r.param = j.at("h").get<double>();
  else if (param == StudyParameter::rtol)
    r.param = j.at("fem").at("rtol").get<double>();
  else
    r.param = j.at("fem").at("time").at("newmark_dt").get<double>();
  const auto left_out = j.contains("gate") && j["gate"].contains("left_out")
                            ? j["gate"]["left_out"]
                            : nlohmann::json::array();
  for (int k = 0; k < kQuantities; ++k) {
    const auto& q = j.at("quantities");
    r.present[k] = q.contains(kQuantityNames[k]) &&
                   std::find(left_out.begin(), left_out.end(), kQuantityNames[k]) == left_out.end();
    if (!r.present[k]) continue;
    r.away[k] = error_or_nan(q.at(kQuantityNames[k]).at("away").at("rel_max"));
    r.full[k] = error_or_nan(q.at(kQuantityNames[k]).at("full").at("rel_max"));
  }
  if (j.contains("functional")) {
    r.functional_fe = j["functional"]["fe"].get<double>();
    r.functional_exact = j["functional"]["exact"].get<double>();
  }
  if (j.contains("fem") && j["fem"].contains("wall_seconds"))
    r.wall = j["fem"]["wall_seconds"].get<double>();
  if (j.contains("fem") && j["fem"].contains("integrator"))
    r.integrator = j["fem"]["integrator"].get<std::string>();
  if (j.contains("fem") && j["fem"].contains("rho_inf"))
    r.rho_inf = j["fem"]["rho_inf"].get<double>();
  r.verdict = j.value("verdict", std::string("pass"));
  r.reason = j.value("cannot_judge", std::string());
  r.floor = evidence_floor(j.contains("fem") ? j["fem"] : nlohmann::json());
  r.source = j.value("source", std::string());
  if (j.value("whole_run", false)) return r;  // the run's reason, no quantity's own
  for (int k = 0; k < kQuantities; ++k)
    if (r.present[k] && j["quantities"][kQuantityNames[k]].contains("cannot_judge"))
      r.quantity_reason[k] = j["quantities"][kQuantityNames[k]]["cannot_judge"].get<std::string>();
  return r;
}

/// Where an error grows, or stalls, under refinement another error source
/// dominates: IDA's time error at fixed rtol in an --h study, or, for M and V
/// with undamped Newmark, the mesh's own radiation (docs/verification.md,
/// "Convergence studies").
std::vector<std::string> study_notes(const Study& s) {
  const auto& rows = s.rows;
  const auto& orders = s.orders;
  const StudyParameter param = s.param;
  std::vector<std::string> diagnostics;
  const bool ida = !rows.empty() && rows.front().integrator == to_string(fem::Integrator::ida);
  const bool undamped_newmark = !rows.empty() &&
                                rows.front().integrator == to_string(fem::Integrator::newmark) &&
                                rows.front().rho_inf == 1.0;
  for (int k = 0; k < kQuantities; ++k)
    for (std::size_t i = 0; i + 1 < rows.size(); ++i)
      if (rows[i].present[k] && orders[k][i] < 0) {
        std::string why;
        if (param == StudyParameter::h && ida)
          why =
              " (with IDA at fixed rtol the time error does not shrink with h: use "
              "fem.integrator = \"newmark\", whose default dt follows h, or tighten fem.rtol "
              "with h)";
        diagnostics.push_back(fmt::format(
            "{} (away) grows from {} = {:.4g} to {:.4g}: another error dominates there{}",
            kQuantityNames[k], to_string(param), rows[i].param, rows[i + 1].param, why));
        break;
      }
  if (param == StudyParameter::h && undamped_newmark && rows.size() >= 3) {
    // M (k = 2) or V (k = 3) stalling at the finest pair: order below a quarter.
    for (int k = 2; k < kQuantities; ++k) {
      const std::size_t i = rows.size() - 2;
      if (rows[i].present[k] && orders[k][i] >= 0 && orders[k][i] < 0.25) {
        diagnostics.push_back(fmt::format(
            "{} (away) stalls from h = {:.4g} to {:.4g} (order {:.2f}): with undamped Newmark "
            "(fem.rho_inf = 1) the mesh's own radiation floors M and V; --set fem.rho_inf=0 "
            "damps it (docs/verification.md, convergence studies)",
            kQuantityNames[k], rows[i].param, rows[i + 1].param, orders[k][i]));
        break;
      }
    }
  }
  return diagnostics;
}

std::string run_name(const Study& s, std::size_t i) {
  return fmt::format("run {} ({} = {:.4g}{})", i + 1, to_string(s.param), s.rows[i].param,
                     s.rows[i].source.empty() ? "" : ", " + s.rows[i].source);
}

/// The order gate over the study's runs; a run that cannot be judged makes
/// the study cannot judge, naming it.
compare::OrderGateResult judge_study_orders(const Study& s, const compare::OrderGateOptions& o) {
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (whole_run_cannot_judge(s.rows[i])) {
      compare::OrderGateResult g;
      g.reason = fmt::format("{} cannot be judged: {}", run_name(s, i), s.rows[i].reason);
      return g;
    }
  std::array<bool, kQuantities> present{}, some{};
  for (int k = 0; k < kQuantities; ++k) {
    const auto given = [k](const StudyRow& r) { return r.present[k]; };
    present[k] = std::all_of(s.rows.begin(), s.rows.end(), given);
    some[k] = std::any_of(s.rows.begin(), s.rows.end(), given);
  }
  compare::ErrorFloors floors;
  for (int k = 0; k < kQuantities; ++k)
    for (const auto& r : s.rows) floors[k].push_back(r.floor[k]);
  auto g = compare::judge_orders(s.p, s.away, present, o, floors);
  // A quantity a run could not judge (its own reason) cannot be judged here,
  // nor one given a formal order that not every run gives (a bare order skips
  // only the quantities no run gives).
  bool overridden = false;
  for (int k = 0; k < kQuantities; ++k)
    if (o.formal[k] && !present[k] && (some[k] || !o.all) && s.rows.size() >= 3) {
      g.q[k].judged = true;
      g.q[k].verdict = compare::Verdict::cannot_judge;
      g.q[k].reason = some[k] ? "given by some runs only" : "given by no run";
      overridden = true;
    }
  for (int k = 0; k < kQuantities; ++k)
    for (std::size_t i = 0; i < s.rows.size() && g.q[k].judged; ++i)
      if (!s.rows[i].quantity_reason[k].empty()) {
        g.q[k].verdict = compare::Verdict::cannot_judge;
        g.q[k].reason =
            fmt::format("{} cannot judge it: {}", run_name(s, i), s.rows[i].quantity_reason[k]);
        overridden = true;
        break;
      }
  if (overridden) compare::settle_order_verdict(g);
  return g;
}

}  // namespace

/// Orders need two different parameter values: equal ones give ln(1) = 0 in a denominator.
void require_distinct(std::vector<double> values, const std::string& field) {
  std::sort(values.begin(), values.end());
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] == values[i - 1])
      throw InputError(field, fmt::format("the value {} appears twice: a study needs distinct "
                                          "values (observed orders divide by ln of their ratio)",
                                          format_exact(values[i])));
}

namespace {

/// A verify JSON of a run not judged as a whole: its "whole_run", or (a file
/// written before it) every quantity's reason the run's own.
bool whole_run_unjudged_json(const nlohmann::json& j) {
  if (j.value("verdict", std::string()) != "cannot_judge") return false;
  if (j.contains("whole_run")) return j["whole_run"] == true;
  const std::string reason = j.value("cannot_judge", std::string());
  if (!j.contains("quantities") || !j["quantities"].is_object()) return true;
  for (const auto& [name, q] : j["quantities"].items())
    if (!q.is_object() || q.value("cannot_judge", std::string()) != reason) return false;
  return true;
}

/// The row of a run not judged as a whole: its verdict, reason and source;
/// its value when the JSON has a usable one, else NaN (the caller knows it
/// from the job that ran it: a run in numerical trouble writes h = 0).
StudyRow unjudged_row(const nlohmann::json& j, StudyParameter param) {
  StudyRow r{};
  r.verdict = compare::to_string(compare::Verdict::cannot_judge);
  r.reason = j.value("cannot_judge", std::string("no reason given"));
  r.source = j.value("source", std::string());
  r.away.fill(std::nan(""));
  r.full.fill(std::nan(""));
  r.rms_fe.fill(std::nan(""));
  r.rms_exact.fill(std::nan(""));
  r.param = std::nan("");
  try {
    const double value = row_from_json_unchecked(j, param).param;
    if (std::isfinite(value) && value > 0) r.param = value;
  } catch (const nlohmann::json::exception&) {  // no value in the file: the job's
  }
  return r;
}

}  // namespace

/// One study row from a verify JSON; `origin` names the file in errors.
StudyRow row_from_json(const nlohmann::json& j, StudyParameter param, const std::string& origin) {
  if (whole_run_unjudged_json(j)) return unjudged_row(j, param);
  try {
    // A run that cannot be judged (as a whole or in a quantity) is a row of
    // the study with its reason, as in a study run here: the study cannot
    // judge what it could not (judge_study_orders), never a refused input.
    StudyRow r = row_from_json_unchecked(j, param);
    if (!(std::isfinite(r.param) && r.param > 0))
      throw InputError(origin, fmt::format("{} = {} is not a usable study parameter (finite, > 0)",
                                           to_string(param), r.param));
    if (r.verdict != "pass" && r.verdict != "fail" && r.verdict != "cannot_judge")
      throw InputError(origin,
                       fmt::format("verdict \"{}\" is not pass, fail or cannot_judge", r.verdict));
    for (int k = 0; k < kQuantities; ++k)
      if (r.present[k] && r.quantity_reason[k].empty() &&
          !(r.away[k] >= 0 && r.full[k] >= 0))  // NaN or negative, yet said to be judged
        throw InputError(origin, fmt::format("{} has no finite error though its run was judged",
                                             kQuantityNames[k]));
    return r;
  } catch (const nlohmann::json::exception& e) {
    const char* where = param == StudyParameter::h      ? "\"h\""
                        : param == StudyParameter::rtol ? "\"fem\".\"rtol\""
                                                        : "\"fem\".\"time\".\"newmark_dt\"";
    throw InputError(origin, fmt::format("not a usable tbeam verify JSON for a study in {} (needs "
                                         "{} and \"quantities\"): {}",
                                         to_string(param), where, e.what()));
  }
}

StudyRow study_row(const VerifyRun& run, StudyParameter param) {
  const auto& fem = run.fem;
  return study_row_at(run, param == StudyParameter::h ? run.v.h
                           : param == StudyParameter::rtol
                               ? fem.at("rtol").get<double>()
                               : fem.at("time").at("newmark_dt").get<double>());
}

StudyRow study_row_at(const VerifyRun& run, double value) {
  StudyRow r{};
  const auto& fem = run.fem;
  r.param = value;
  r.verdict = compare::to_string(run.v.gate.verdict);
  r.reason = run.v.gate.reason;
  if (!run.v.gate.whole_run)
    for (int k = 0; k < kQuantities; ++k)
      if (run.v.fe.present[k] && run.v.gate.quantity_verdict[k] == compare::Verdict::cannot_judge)
        r.quantity_reason[k] = run.v.gate.quantity_reason[k];
  if (run.v.gate.verdict != compare::Verdict::cannot_judge) {
    const auto& ref = compare::reference_series(run.v);
    for (int k = 0; k < kQuantities; ++k) {
      r.rms_fe[k] = rms(run.v.fe.q[k]);
      r.rms_exact[k] = rms(ref.q[k]);
    }
  } else {
    r.rms_fe.fill(std::nan(""));
    r.rms_exact.fill(std::nan(""));
  }
  r.floor = evidence_floor(fem);
  for (int k = 0; k < kQuantities; ++k) {
    r.present[k] = run.v.fe.present[k] && run.gate.judged[static_cast<std::size_t>(k)];
    r.away[k] = run.v.away.q[k].rel_max;
    r.full[k] = run.v.full.q[k].rel_max;
  }
  const auto& x1 = run.v.fe.x1;
  if (const auto it = std::find(x1.begin(), x1.end(), 0.0); it != x1.end()) {
    const auto idx = static_cast<std::size_t>(it - x1.begin());
    r.functional_fe = run.v.fe.q[0][idx].real();
    r.functional_exact = compare::reference_series(run.v).q[0][idx].real();
  }
  r.wall = fem.is_object() ? fem.value("wall_seconds", 0.0) : 0.0;
  r.integrator = fem.is_object() ? fem.value("integrator", std::string()) : std::string();
  r.rho_inf = fem.is_object() ? fem.value("rho_inf", 1.0) : 1.0;
  return r;
}

StudyParameter study_parameter(const std::string& name, const std::string& field) {
  return choice_value(kStudyParameters, name, field);
}

Study analyse_study(std::vector<StudyRow> rows, StudyParameter param,
                    const std::optional<compare::OrderGateOptions>& order) {
  Study s;
  s.param = param;
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (std::isnan(a.param) || std::isnan(b.param))
      return std::isnan(b.param) && !std::isnan(a.param);
    return a.param > b.param;
  });  // coarse to fine; a run whose value is unknown (it cannot be judged) last
  s.rows = std::move(rows);
  for (const auto& r : s.rows) {
    s.p.push_back(r.param);
    for (int k = 0; k < kQuantities; ++k) s.away[k].push_back(r.away[k]);
    s.full.push_back(r.full[0]);
  }
  for (int k = 0; k < kQuantities; ++k) s.orders[k] = compare::observed_orders(s.p, s.away[k]);
  s.full_orders = compare::observed_orders(s.p, s.full);
  s.notes = study_notes(s);
  const bool finite_params =
      std::all_of(s.p.begin(), s.p.end(), [](double x) { return std::isfinite(x); });
  std::vector<double> f;
  for (const auto& r : s.rows) f.push_back(r.functional_fe);
  if (finite_params) s.richardson = compare::richardson(s.p, f);
  s.exact = s.rows.empty() ? 0 : s.rows.front().functional_exact;
  for (int k = 0; k < kQuantities; ++k) {
    std::vector<double> fk;
    for (const auto& r : s.rows) fk.push_back(r.rms_fe[k]);
    if (finite_params &&
        std::all_of(fk.begin(), fk.end(), [](double x) { return std::isfinite(x) && x > 0; }))
      s.rms_richardson[k] = compare::richardson(s.p, fk);
  }
  if (order) {
    s.order_options = order;
    s.order = judge_study_orders(s, *order);
  }
  return s;
}

bool whole_run_cannot_judge(const StudyRow& r) {
  return r.verdict == compare::to_string(compare::Verdict::cannot_judge) &&
         std::all_of(r.quantity_reason.begin(), r.quantity_reason.end(),
                     [](const std::string& q) { return q.empty(); });
}

compare::Verdict study_verdict(const Study& s) {
  if (s.order) return s.order->verdict;
  // unjudged: a run, or a quantity of one, that could not be judged (its
  // errors are not the study's); a run that failed the gate is a study's row
  for (const auto& r : s.rows) {
    if (whole_run_cannot_judge(r)) return compare::Verdict::cannot_judge;
    for (int k = 0; k < kQuantities; ++k)  // a failed run's unjudged quantities too
      if (r.present[k] && !r.quantity_reason[k].empty()) return compare::Verdict::cannot_judge;
  }
  return compare::Verdict::pass;
}

}  // namespace tbeam::verify
