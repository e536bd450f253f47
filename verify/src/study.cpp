#include "tbeam/verify/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

StudyRow row_from_json_unchecked(const nlohmann::json& j, StudyParameter param) {
  StudyRow r{};
  if (param == StudyParameter::h)
    r.param = j.at("h").get<double>();
  else if (param == StudyParameter::rtol)
    r.param = j.at("fem").at("rtol").get<double>();
  else
    r.param = j.at("fem").at("time").at("newmark_dt").get<double>();
  for (int k = 0; k < kQuantities; ++k) {
    const auto& q = j.at("quantities");
    r.present[k] = q.contains(kQuantityNames[k]);
    if (!r.present[k]) continue;
    r.away[k] = q.at(kQuantityNames[k]).at("away").at("rel_max").get<double>();
    r.full[k] = q.at(kQuantityNames[k]).at("full").at("rel_max").get<double>();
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

/// One study row from a verify JSON; `origin` names the file in errors.
StudyRow row_from_json(const nlohmann::json& j, StudyParameter param, const std::string& origin) {
  try {
    if (j.value("verdict", std::string()) == "cannot_judge")
      throw InputError(origin,
                       fmt::format("this run could not be judged ({}): a study needs "
                                   "judged runs",
                                   j.value("cannot_judge", std::string("no reason given"))));
    StudyRow r = row_from_json_unchecked(j, param);
    if (!(std::isfinite(r.param) && r.param > 0))
      throw InputError(origin, fmt::format("{} = {} is not a usable study parameter (finite, > 0)",
                                           to_string(param), r.param));
    for (int k = 0; k < kQuantities; ++k)
      if (r.present[k] && !(r.away[k] >= 0 && r.full[k] >= 0))  // NaN or negative: not judged
        throw InputError(origin, fmt::format("{} has no finite error (a run that was not judged)",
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
  StudyRow r{};
  const auto& fem = run.fem;
  r.param = param == StudyParameter::h      ? run.v.h
            : param == StudyParameter::rtol ? fem.at("rtol").get<double>()
                                            : fem.at("time").at("newmark_dt").get<double>();
  for (int k = 0; k < kQuantities; ++k) {
    r.present[k] = run.v.fe.present[k];
    r.away[k] = run.v.away.q[k].rel_max;
    r.full[k] = run.v.full.q[k].rel_max;
  }
  const auto& x1 = run.v.fe.x1;
  if (const auto it = std::find(x1.begin(), x1.end(), 0.0); it != x1.end()) {
    const auto idx = static_cast<std::size_t>(it - x1.begin());
    r.functional_fe = run.v.fe.q[0][idx].real();
    r.functional_exact = compare::reference_series(run.v).q[0][idx].real();
  }
  r.wall = fem.value("wall_seconds", 0.0);
  r.integrator = fem.value("integrator", std::string());
  r.rho_inf = fem.value("rho_inf", 1.0);
  return r;
}

StudyParameter study_parameter(const std::string& name, const std::string& field) {
  return choice_value(kStudyParameters, name, field);
}

Study analyse_study(std::vector<StudyRow> rows, StudyParameter param) {
  Study s;
  s.param = param;
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.param > b.param; });
  s.rows = std::move(rows);
  for (const auto& r : s.rows) {
    s.p.push_back(r.param);
    for (int k = 0; k < kQuantities; ++k) s.away[k].push_back(r.away[k]);
    s.full.push_back(r.full[0]);
  }
  for (int k = 0; k < kQuantities; ++k) s.orders[k] = compare::observed_orders(s.p, s.away[k]);
  s.full_orders = compare::observed_orders(s.p, s.full);
  s.notes = study_notes(s);
  std::vector<double> f;
  for (const auto& r : s.rows) f.push_back(r.functional_fe);
  s.richardson = compare::richardson(s.p, f);
  s.exact = s.rows.empty() ? 0 : s.rows.front().functional_exact;
  return s;
}

std::string study_table(const Study& s) {
  std::string out;
  auto say = [&out](auto&&... args) {
    fmt::format_to(std::back_inserter(out), std::forward<decltype(args)>(args)...);
  };
  const auto& rows = s.rows;
  say("Convergence study in {} ({} runs); errors are rel_max against the corrected closed form\n\n",
      to_string(s.param), rows.size());
  say("  {:>10}", to_string(s.param));
  for (int k = 0; k < kQuantities; ++k)
    say(" {:>11} {:>6}", std::string(kQuantityNames[k]) + " away", "order");
  say(" {:>11} {:>6} {:>9}\n", "Phi full", "order", "wall [s]");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    say("  {:>10.4g}", rows[i].param);
    for (int k = 0; k < kQuantities; ++k) {
      if (!rows[i].present[k]) {
        say(" {:>11} {:>6}", "-", "");
        continue;
      }
      say(" {:>11.3e} {:>6}", s.away[k][i],
          i == 0 ? "" : fmt::format("{:.2f}", s.orders[k][i - 1]));
    }
    say(" {:>11.3e} {:>6} {:>9.2f}\n", s.full[i],
        i == 0 ? "" : fmt::format("{:.2f}", s.full_orders[i - 1]), rows[i].wall);
  }
  say("  {:>10}", "LS slope");
  for (int k = 0; k < kQuantities; ++k)
    say(" {:>11} {:>6.2f}", "", compare::fitted_order(s.p, s.away[k]));
  say(" {:>11} {:>6.2f}\n", "", compare::fitted_order(s.p, s.full));
  for (const auto& d : s.notes) say("  note: {}\n", d);
  const auto& rich = s.richardson;
  if (rich && !(std::isfinite(rich->extrapolated) && std::isfinite(rich->gci_fine)))
    say("\n  Richardson on Re Phi(0): not computed (the three finest values give a non-finite "
        "extrapolation)\n");
  else if (rich)
    say("\n  Richardson on Re Phi(0) (three finest runs): apparent order {:.3f}, extrapolated "
        "{:.9e} m "
        "(closed form {:.9e}, rel. diff {:.2e}), GCI_fine = {:.3e}{}\n",
        rich->order, rich->extrapolated, s.exact,
        std::abs(rich->extrapolated - s.exact) / std::abs(s.exact), rich->gci_fine,
        rich->oscillatory ? " (oscillatory convergence)" : "");
  return out;
}

nlohmann::json study_json(const Study& s) {
  const auto& rows = s.rows;
  nlohmann::json j;
  j["parameter"] = to_string(s.param);
  j["runs"] = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    nlohmann::json r = {{to_string(s.param), rows[i].param},
                        {"wall_seconds", rows[i].wall},
                        {"functional_fe", rows[i].functional_fe}};
    for (int k = 0; k < kQuantities; ++k)
      if (rows[i].present[k]) r[std::string(kQuantityNames[k]) + "_away"] = s.away[k][i];
    r["Phi_full"] = s.full[i];
    j["runs"].push_back(r);
  }
  for (int k = 0; k < kQuantities; ++k)
    j["fitted_order"][kQuantityNames[k]] = compare::fitted_order(s.p, s.away[k]);
  j["functional"] = {{"name", "Re Phi(0)"}, {"exact", s.exact}};
  j["notes"] = s.notes;
  if (const auto& rich = s.richardson)
    j["functional"]["richardson"] = {{"order", rich->order},
                                     {"extrapolated", rich->extrapolated},
                                     {"gci_fine", rich->gci_fine},
                                     {"oscillatory", rich->oscillatory}};
  return j;
}

void write_study_csv(const Study& s, const std::string& path) {
  CsvTable t({to_string(s.param), "Phi_away", "Psi_away", "M_away", "V_away", "Phi_full",
              "functional_fe", "wall_seconds"});
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    t.add_row({s.rows[i].param, s.away[0][i], s.away[1][i], s.away[2][i], s.away[3][i], s.full[i],
               s.rows[i].functional_fe, s.rows[i].wall});
  t.write(path);
}

std::vector<std::string> study_dir_files() {
  return {"convergence.csv", "convergence.json", "convergence.png"};
}

std::vector<std::string> write_study_dir(const Study& s, const std::string& dir) {
  std::filesystem::create_directories(dir);
  CsvTable t({to_string(s.param), "Phi_away", "Psi_away", "M_away", "V_away", "Phi_full"});
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    t.add_row({s.rows[i].param, s.away[0][i], s.away[1][i], s.away[2][i], s.away[3][i], s.full[i]});
  t.write(dir + "/convergence.csv");
  write_json(dir + "/convergence.json", study_json(s));
  if (!run_plot_script(verify_plot_script(), {dir, "--convergence"})) {
    const std::string why = plots_missing_reason();
    return {why.empty() ? "convergence plot not rendered"
                        : "convergence plot not rendered (" + why + ")"};
  }
  return {};
}

}  // namespace tbeam::verify
