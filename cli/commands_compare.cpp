// cli/commands_compare.cpp — `tbeam verify`, `tbeam converge`, `tbeam collect`:
// the FE model (ours or another code's) against the closed form.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "plot_runner.hpp"
#include "tbeam/compare/convergence.hpp"
#include "tbeam/compare/external.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"

namespace tbeam::cli {

namespace {

using compare::kQuantities;
using compare::kQuantityNames;

compare::GateOptions gate_options(const Case& c) {
  compare::GateOptions g;
  for (int k = 0; k < kQuantities; ++k)
    if (auto it = c.compare_numbers.find(std::string("tol_") + kQuantityNames[k]);
        it != c.compare_numbers.end())
      g.tol[k] = it->second;
  if (auto it = c.compare_texts.find("norm"); it != c.compare_texts.end()) g.norm = it->second;
  if (auto it = c.compare_texts.find("window"); it != c.compare_texts.end()) g.window = it->second;
  if (auto it = c.compare_numbers.find("exclude_elements"); it != c.compare_numbers.end())
    g.exclude_elements = it->second;
  compare::check(g);
  return g;
}

nlohmann::json errors_json(const compare::QuantityError& e) {
  return {{"rel_l2", e.rel_l2}, {"rel_max", e.rel_max}, {"re_max", e.re_max},
          {"im_max", e.im_max}, {"amp_max", e.amp_max}, {"phase_max_deg", e.phase_max_deg}};
}

void write_series(const compare::Series& s, const std::string& path) {
  CsvTable t({"x1", "Phi_re", "Phi_im", "Psi_re", "Psi_im", "M_re", "M_im", "V_re", "V_im"});
  const double nan = std::nan("");
  for (std::size_t j = 0; j < s.x1.size(); ++j) {
    std::vector<double> row = {s.x1[j]};
    for (int k = 0; k < kQuantities; ++k) {
      row.push_back(s.present[k] ? s.q[k][j].real() : nan);
      row.push_back(s.present[k] ? s.q[k][j].imag() : nan);
    }
    t.add_row(row);
  }
  t.write(path);
}

struct VerifyRun {
  compare::Verification v;
  compare::GateOptions gate;
  nlohmann::json fem;  ///< run statistics (ours) or the external file's description
  std::string source;  ///< "tbeam fem (ida)" or the external file
};

const char* formulation_word(analytic::Formulation f) {
  return f == analytic::Formulation::paper ? "printed" : "corrected";
}

nlohmann::json verify_json(const ResolvedCase& rc, const VerifyRun& r) {
  nlohmann::json j;
  j["pass"] = r.v.gate.pass;
  j["verdict"] = compare::to_string(r.v.gate.verdict);
  if (!r.v.gate.reason.empty()) j["cannot_judge"] = r.v.gate.reason;
  j["reference"] = analytic::to_string(r.v.reference);
  j["case"] = {{"name", rc.c.name},
               {"file", rc.c.source},
               {"resolved", rc.c.resolved},
               {"omega", rc.load.omega},
               {"v", rc.load.v}};
  j["source"] = r.source;
  j["h"] = r.v.h;
  j["gate"] = {{"norm", r.gate.norm}, {"window", r.gate.window}, {"exclude", r.v.away.exclude}};
  nlohmann::json q;
  for (int k = 0; k < kQuantities; ++k) {
    if (!r.v.fe.present[k]) continue;
    const auto& a = r.v.away.q[k];
    const auto& w = r.gate.window == "away" ? r.v.away.q[k] : r.v.full.q[k];
    q[kQuantityNames[k]] = {{"rel_l2", w.rel_l2},
                            {"rel_max", w.rel_max},
                            {"tol", r.gate.tol[k]},
                            {"pass", r.v.gate.quantity_pass[k]},
                            {"away", errors_json(a)},
                            {"full", errors_json(r.v.full.q[k])},
                            {"vs_paper_away", errors_json(r.v.paper_away.q[k])},
                            {"vs_paper_full", errors_json(r.v.paper_full.q[k])},
                            {"vs_corrected_away", errors_json(r.v.corrected_away.q[k])},
                            {"vs_corrected_full", errors_json(r.v.corrected_full.q[k])}};
  }
  j["quantities"] = q;
  // the deflection under the load: a scalar for convergence studies
  const auto it = std::find(r.v.fe.x1.begin(), r.v.fe.x1.end(), 0.0);
  if (it != r.v.fe.x1.end()) {
    const auto idx = static_cast<std::size_t>(it - r.v.fe.x1.begin());
    j["functional"] = {{"name", "Re Phi(0)"},
                       {"fe", r.v.fe.q[0][idx].real()},
                       {"exact", compare::reference_series(r.v).q[0][idx].real()}};
  }
  j["fem"] = r.fem;
  return j;
}

/// The one-line verdict after RESULT:, with what the two formulations say.
std::string result_line(const VerifyRun& r) {
  const auto& v = r.v;
  if (v.gate.verdict == compare::Verdict::cannot_judge) return "CANNOT JUDGE — " + v.gate.reason;
  std::string failed;
  for (int k = 0; k < kQuantities; ++k)
    if (v.fe.present[k] && !v.gate.quantity_pass[k])
      failed += (failed.empty() ? "" : ", ") + std::string(kQuantityNames[k]);
  const double e_corr = v.corrected_away.q[0].rel_max, e_paper = v.paper_away.q[0].rel_max;
  std::string which;
  if (e_corr > r.gate.tol[0] && e_paper > r.gate.tol[0])
    which = fmt::format(
        "the FE result is far from both closed forms (Phi: {:.2e} corrected, "
        "{:.2e} printed K)",
        e_corr, e_paper);
  else if (e_paper > 2 * e_corr)
    which = fmt::format(
        "the FE model supports the corrected formulation (Phi: {:.2e} vs {:.2e} for the printed K)",
        e_corr, e_paper);
  else if (e_corr > 2 * e_paper)
    which = fmt::format("the FE model is closer to the printed K (Phi: {:.2e} vs {:.2e} corrected)",
                        e_paper, e_corr);
  else
    which = "here the two formulations are within the FE accuracy of each other";
  if (v.gate.pass) return "PASS — " + which;
  return fmt::format("FAIL — {} above tolerance against the {} closed form; {}", failed,
                     formulation_word(v.reference), which);
}

void print_table(const ResolvedCase& rc, const VerifyRun& r) {
  const auto& v = r.v;
  fmt::print("tbeam verify — case '{}' ({})\n", rc.c.name, rc.c.source);
  fmt::print("  FE: {}\n", r.source);
  fmt::print(
      "  closed form: {} (reference) and {}; v = {} m/s, omega = {:.6g} rad/s\n",
      v.reference == analytic::Formulation::paper ? "paper (eqs 21-22 as printed)" : "corrected",
      v.reference == analytic::Formulation::paper ? "corrected" : "paper (eqs 21-22 as printed)",
      rc.load.v, rc.load.omega);
  if (v.fe.x1.empty())
    fmt::print("  window: no point\n");
  else
    fmt::print(
        "  window x1 in [{}, {}] m, {} points; away = |x1| >= {:.4g} m ({} elements of h = {:.4g} "
        "m)\n",
        v.fe.x1.front(), v.fe.x1.back(), v.fe.x1.size(), v.away.exclude, r.gate.exclude_elements,
        v.h);
  fmt::print("  gate: {} on the {} window\n\n", r.gate.norm, r.gate.window);
  fmt::print("  {:<5} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}  {:<6} {:>14}\n", "", "rel_max",
             "rel_l2", "rel_max", "phase [deg]", "", "", "",
             v.reference == analytic::Formulation::paper ? "vs corrected K" : "vs printed K");
  fmt::print("  {:<5} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}  {:<6} {:>14}\n", "q", "(away)",
             "(away)", "(full)", "(away)", "gated", "tol", "result", "rel_max (away)");
  for (int k = 0; k < kQuantities; ++k) {
    if (!v.fe.present[k]) {
      fmt::print("  {:<5} {:>12}\n", kQuantityNames[k], "not given");
      continue;
    }
    fmt::print(
        "  {:<5} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3f} {:>10.3e} {:>10.3e}  {:<6} {:>14.3e}\n",
        kQuantityNames[k], v.away.q[k].rel_max, v.away.q[k].rel_l2, v.full.q[k].rel_max,
        v.away.q[k].phase_max_deg, v.gate.value[k], r.gate.tol[k],
        v.gate.verdict == compare::Verdict::cannot_judge ? "-"
        : v.gate.quantity_pass[k]                        ? "pass"
                                                         : "FAIL",
        v.other_away.q[k].rel_max);
  }
  fmt::print("\n  RESULT: {}\n", result_line(r));
}

void write_report(const ResolvedCase& rc, const VerifyRun& r, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  write_series(r.v.fe, dir + "/fe.csv");
  write_series(r.v.corrected, dir + "/corrected.csv");
  write_series(r.v.paper, dir + "/paper.csv");
  write_json(dir + "/verify.json", verify_json(rc, r));
  std::ostringstream md;
  md << "# tbeam verify: " << rc.c.name << "\n\n";
  md << "Result: **" << result_line(r) << "**. FE source: " << r.source << ".\n\n";
  md << "Reference: the " << formulation_word(r.v.reference) << " closed form; the last column is "
     << "the FE error against the other formulation.\n\n";
  md << fmt::format(
      "Gate: `{}` on the `{}` window (away: |x1| ≥ {:.4g} m = {} × h, h = {:.4g} m).\n\n",
      r.gate.norm, r.gate.window, r.v.away.exclude, r.gate.exclude_elements, r.v.h);
  md << "| quantity | rel_max (away) | rel_l2 (away) | rel_max (full) | phase (away) [deg] | tol | "
        "result | vs other formulation, rel_max (away) |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (int k = 0; k < kQuantities; ++k) {
    if (!r.v.fe.present[k]) continue;
    md << fmt::format("| {} | {:.3e} | {:.3e} | {:.3e} | {:.3f} | {:.3e} | {} | {:.3e} |\n",
                      kQuantityNames[k], r.v.away.q[k].rel_max, r.v.away.q[k].rel_l2,
                      r.v.full.q[k].rel_max, r.v.away.q[k].phase_max_deg, r.gate.tol[k],
                      r.v.gate.verdict == compare::Verdict::cannot_judge ? "-"
                      : r.v.gate.quantity_pass[k]                        ? "pass"
                                                                         : "**FAIL**",
                      r.v.other_away.q[k].rel_max);
  }
  md << "\n![Re/Im](response.png)\n\n![amplitude/"
        "phase](amplitude_phase.png)\n\n![error](error.png)\n\n";
  md << "## Case (as resolved)\n\n```toml\n";
  for (const auto& line : rc.c.resolved) md << line << "\n";
  md << "```\n\n## FE run\n\n```json\n" << dump_exact(r.fem) << "```\n";
  const std::string text = md.str();
  write_output(dir + "/report.md", [&](std::ostream& o) { o << text; });
  if (!run_plot_script(TBEAM_VERIFY_PLOT_SCRIPT, {dir}))
    std::cerr << "tbeam: warning: report plots not rendered (python3 + matplotlib needed); the "
                 "tables are complete\n";
}

VerifyRun run_verify(const ResolvedCase& rc, const std::string& fe_results,
                     const fem::FemOptions* override_options) {
  VerifyRun r;
  r.gate = gate_options(rc.c);
  fem::FemOptions o = override_options ? *override_options : fem_options(rc.c);
  const auto x1 = fem::window_points(o);
  // Nothing to judge (e.g. no load): say so before any FE run is spent on it.
  const auto reason = compare::reference_cannot_judge_reason(
      compare::closed_form(rc.c.model, rc.load, rc.formulation, x1));
  if (!reason.empty()) {
    r.v.reference = rc.formulation;
    r.v.fe.present = {false, false, false, false};
    r.v.gate.reason = reason;
    r.source = "not run: nothing to judge";
    return r;
  }
  if (fe_results.empty()) {
    o.progress = std::getenv("CI") == nullptr && !override_options;
    const auto res = fem::run_moving_load(rc.c.model, rc.load, o);
    for (const auto& w : res.setup.warnings) std::cerr << "tbeam: warning: " << w << '\n';
    r.fem = fem_json(res);
    r.fem["rtol"] = o.rtol;
    r.source = fmt::format("tbeam fem ({}, {} DOFs, {} steps, {:.2f} s)", res.stats.integrator,
                           res.stats.dofs, res.stats.steps, res.stats.wall_seconds);
    r.v = compare::verify(rc.c.model, rc.load, compare::from_fem(res), res.setup.layout.h, r.gate,
                          rc.formulation);
  } else {
    auto h = compare::read_external_history(fe_results);
    if (auto it = rc.c.compare_numbers.find("x_start"); it != rc.c.compare_numbers.end())
      h.x_start = it->second;
    int periods = o.periods;
    if (auto it = rc.c.compare_numbers.find("periods"); it != rc.c.compare_numbers.end())
      periods = static_cast<int>(it->second);
    const auto s = compare::extract_steady_state(h, rc.load, x1, periods);
    // excluded zone from the node spacing of the external mesh
    std::vector<double> dx;
    for (std::size_t i = 1; i < h.x.back().size(); ++i)
      dx.push_back(h.x.back()[i] - h.x.back()[i - 1]);
    std::nth_element(dx.begin(), dx.begin() + static_cast<long>(dx.size() / 2), dx.end());
    const double spacing = dx.empty() ? o.dx1 : dx[dx.size() / 2];
    r.fem = {{"file", fe_results},
             {"times", h.times.size()},
             {"nodes_last_time", h.x.back().size()},
             {"has_theta", h.has_theta},
             {"x_start", h.x_start},
             {"node_spacing", spacing}};
    r.source = fmt::format("external results {} ({} times, {} nodes)", fe_results, h.times.size(),
                           h.x.back().size());
    r.v = compare::verify(rc.c.model, rc.load, s, spacing, r.gate, rc.formulation);
  }
  return r;
}

}  // namespace

int cmd_verify(const CaseArgs& a, const std::string& json_path, const std::string& out_dir,
               const std::string& fe_results) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  const VerifyRun r = run_verify(rc, fe_results, nullptr);
  print_table(rc, r);
  if (!json_path.empty()) write_json(json_path, verify_json(rc, r));
  if (!out_dir.empty()) {
    write_report(rc, r, out_dir);
    fmt::print("  report: {}/report.md\n", out_dir);
  }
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

namespace {

/// Orders need two different parameter values: equal ones give ln(1) = 0 in a denominator.
void require_distinct(std::vector<double> values, const std::string& field) {
  std::sort(values.begin(), values.end());
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] == values[i - 1])
      throw InputError(field, fmt::format("the value {} appears twice: a study needs distinct "
                                          "values (observed orders divide by ln of their ratio)",
                                          format_exact(values[i])));
}

struct StudyRow {
  double param;
  std::array<double, kQuantities> away, full;
  std::array<bool, kQuantities> present;
  double functional_fe = 0, functional_exact = 0;
  double wall = 0;
  std::string integrator;  ///< "" for results not from tbeam fem
  double rho_inf = 1.0;    ///< Newmark only
};

StudyRow row_from_json_unchecked(const nlohmann::json& j, const std::string& param) {
  StudyRow r{};
  if (param == "h")
    r.param = j.at("h").get<double>();
  else if (param == "rtol")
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

/// One study row from a verify JSON; `origin` names the file in errors.
StudyRow row_from_json(const nlohmann::json& j, const std::string& param,
                       const std::string& origin) {
  try {
    return row_from_json_unchecked(j, param);
  } catch (const nlohmann::json::exception& e) {
    const char* where = param == "h"      ? "\"h\""
                        : param == "rtol" ? "\"fem\".\"rtol\""
                                          : "\"fem\".\"time\".\"newmark_dt\"";
    throw InputError(origin, fmt::format("not a usable tbeam verify JSON for a study in {} (needs "
                                         "{} and \"quantities\"): {}",
                                         param, where, e.what()));
  }
}

int report_study(std::vector<StudyRow> rows, const std::string& param, const std::string& csv_path,
                 const std::string& json_path, const std::string& out_dir) {
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.param > b.param; });
  std::vector<double> p;
  for (const auto& r : rows) p.push_back(r.param);
  fmt::print(
      "Convergence study in {} ({} runs); errors are rel_max against the corrected closed form\n\n",
      param, rows.size());
  fmt::print("  {:>10}", param);
  for (int k = 0; k < kQuantities; ++k)
    fmt::print(" {:>11} {:>6}", std::string(kQuantityNames[k]) + " away", "order");
  fmt::print(" {:>11} {:>6} {:>9}\n", "Phi full", "order", "wall [s]");
  std::array<std::vector<double>, kQuantities> ea, orders;
  std::vector<double> ef;
  for (const auto& r : rows) {
    for (int k = 0; k < kQuantities; ++k) ea[k].push_back(r.away[k]);
    ef.push_back(r.full[0]);
  }
  for (int k = 0; k < kQuantities; ++k) orders[k] = compare::observed_orders(p, ea[k]);
  const auto of = compare::observed_orders(p, ef);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    fmt::print("  {:>10.4g}", rows[i].param);
    for (int k = 0; k < kQuantities; ++k) {
      if (!rows[i].present[k]) {
        fmt::print(" {:>11} {:>6}", "-", "");
        continue;
      }
      fmt::print(" {:>11.3e} {:>6}", ea[k][i],
                 i == 0 ? "" : fmt::format("{:.2f}", orders[k][i - 1]));
    }
    fmt::print(" {:>11.3e} {:>6} {:>9.2f}\n", ef[i], i == 0 ? "" : fmt::format("{:.2f}", of[i - 1]),
               rows[i].wall);
  }
  fmt::print("  {:>10}", "LS slope");
  for (int k = 0; k < kQuantities; ++k)
    fmt::print(" {:>11} {:>6.2f}", "", compare::fitted_order(p, ea[k]));
  fmt::print(" {:>11} {:>6.2f}\n", "", compare::fitted_order(p, ef));

  // A study where an error grows, or stalls, under refinement is dominated by
  // another error source: IDA's time error at fixed rtol in an --h study, or,
  // for M and V with undamped Newmark, the mesh's own radiation (docs/verification.md,
  // "Convergence studies").
  std::vector<std::string> diagnostics;
  const bool ida = !rows.empty() && rows.front().integrator == "ida";
  const bool undamped_newmark =
      !rows.empty() && rows.front().integrator == "newmark" && rows.front().rho_inf == 1.0;
  for (int k = 0; k < kQuantities; ++k)
    for (std::size_t i = 0; i + 1 < rows.size(); ++i)
      if (rows[i].present[k] && orders[k][i] < 0) {
        std::string why;
        if (param == "h" && ida)
          why =
              " (with IDA at fixed rtol the time error does not shrink with h: use "
              "fem.integrator = \"newmark\", whose default dt follows h, or tighten fem.rtol "
              "with h)";
        diagnostics.push_back(fmt::format(
            "{} (away) grows from {} = {:.4g} to {:.4g}: another error dominates there{}",
            kQuantityNames[k], param, rows[i].param, rows[i + 1].param, why));
        break;
      }
  if (param == "h" && undamped_newmark && rows.size() >= 3) {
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
  for (const auto& d : diagnostics) fmt::print("  note: {}\n", d);
  std::vector<double> f;
  for (const auto& r : rows) f.push_back(r.functional_fe);
  const auto rich = compare::richardson(p, f);
  const double exact = rows.empty() ? 0 : rows.front().functional_exact;
  nlohmann::json j;
  j["parameter"] = param;
  j["runs"] = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    nlohmann::json r = {{param, rows[i].param},
                        {"wall_seconds", rows[i].wall},
                        {"functional_fe", rows[i].functional_fe}};
    for (int k = 0; k < kQuantities; ++k)
      if (rows[i].present[k]) r[std::string(kQuantityNames[k]) + "_away"] = ea[k][i];
    r["Phi_full"] = ef[i];
    j["runs"].push_back(r);
  }
  for (int k = 0; k < kQuantities; ++k)
    j["fitted_order"][kQuantityNames[k]] = compare::fitted_order(p, ea[k]);
  j["functional"] = {{"name", "Re Phi(0)"}, {"exact", exact}};
  j["notes"] = diagnostics;
  if (rich) {
    fmt::print(
        "\n  Richardson on Re Phi(0) (three finest runs): apparent order {:.3f}, extrapolated "
        "{:.9e} m "
        "(closed form {:.9e}, rel. diff {:.2e}), GCI_fine = {:.3e}{}\n",
        rich->order, rich->extrapolated, exact,
        std::abs(rich->extrapolated - exact) / std::abs(exact), rich->gci_fine,
        rich->oscillatory ? " (oscillatory convergence)" : "");
    j["functional"]["richardson"] = {{"order", rich->order},
                                     {"extrapolated", rich->extrapolated},
                                     {"gci_fine", rich->gci_fine},
                                     {"oscillatory", rich->oscillatory}};
  }
  if (!csv_path.empty()) {
    CsvTable t({param, "Phi_away", "Psi_away", "M_away", "V_away", "Phi_full", "functional_fe",
                "wall_seconds"});
    for (std::size_t i = 0; i < rows.size(); ++i)
      t.add_row({rows[i].param, ea[0][i], ea[1][i], ea[2][i], ea[3][i], ef[i],
                 rows[i].functional_fe, rows[i].wall});
    t.write(csv_path);
  }
  if (!json_path.empty()) write_json(json_path, j);
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    CsvTable t({param, "Phi_away", "Psi_away", "M_away", "V_away", "Phi_full"});
    for (std::size_t i = 0; i < rows.size(); ++i)
      t.add_row({rows[i].param, ea[0][i], ea[1][i], ea[2][i], ea[3][i], ef[i]});
    t.write(out_dir + "/convergence.csv");
    write_json(out_dir + "/convergence.json", j);
    if (!run_plot_script(TBEAM_VERIFY_PLOT_SCRIPT, {out_dir, "--convergence"}))
      std::cerr << "tbeam: warning: convergence plot not rendered\n";
    else
      fmt::print("  plot: {}/convergence.png\n", out_dir);
  }
  return 0;
}

std::string emit_case(const ResolvedCase& rc, const std::string& key, double value) {
  std::map<std::string, std::vector<std::string>> sections;
  for (const auto& line : rc.c.resolved) {
    if (line.empty() || line[0] == '#') continue;
    const auto dot = line.find('.');
    const std::string section = line.substr(0, dot), rest = line.substr(dot + 1);
    if (section + "." + rest.substr(0, rest.find(' ')) == key) continue;
    sections[section].push_back(rest);
  }
  const auto dot = key.find('.');
  sections[key.substr(0, dot)].push_back(key.substr(dot + 1) + " = " + format_exact(value));
  std::string out = fmt::format("# generated by tbeam converge from {}; {} = {}\n", rc.c.source,
                                key, format_exact(value));
  for (const auto& [s, lines] : sections) {
    out += "\n[" + s + "]\n";
    for (const auto& l : lines) out += l + "\n";
  }
  return out;
}

}  // namespace

int cmd_converge(const CaseArgs& a, const std::string& h_list, const std::string& rtol_list,
                 const std::string& dt_list, int jobs, const std::string& emit_dir,
                 const std::string& json_path, const std::string& out_dir) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (a.csv != "-") check_output_file(a.csv, "--csv");
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  if (!emit_dir.empty()) check_output_dir(emit_dir, "--emit");
  const int given = !h_list.empty() + !rtol_list.empty() + !dt_list.empty();
  if (given != 1)
    throw InputError("--h", "give exactly one of --h, --rtol, --dt (comma-separated values)");
  const std::string param = !h_list.empty() ? "h" : !rtol_list.empty() ? "rtol" : "dt";
  const std::string list = !h_list.empty() ? h_list : !rtol_list.empty() ? rtol_list : dt_list;
  std::vector<double> values;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto r = parse_range(item, "--" + param, 1e3);
    values.insert(values.end(), r.begin(), r.end());
  }
  if (values.size() < 2) throw InputError("--" + param, "a study needs at least two values");
  // each value is a full FE run (seconds to minutes)
  constexpr std::size_t kMaxStudyRuns = 64;
  if (values.size() > kMaxStudyRuns)
    throw InputError("--" + param, fmt::format("{} values; a study allows at most {} runs (each "
                                               "is a full FE run)",
                                               values.size(), kMaxStudyRuns));
  for (double v : values)
    if (!(v > 0)) throw InputError("--" + param, fmt::format("values must be > 0; got {}", v));
  require_distinct(values, "--" + param);
  const std::string key = "fem." + param;
  if (!emit_dir.empty()) {
    std::filesystem::create_directories(emit_dir);
    std::string jobs_txt;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string stem = fmt::format("{}/run_{:02d}", emit_dir, i);
      const std::string text = emit_case(rc, key, values[i]);
      write_output(stem + ".toml", [&](std::ostream& o) { o << text; });
      jobs_txt += fmt::format("tbeam verify {0}.toml --json {0}.json > {0}.log 2>&1\n", stem);
    }
    write_output(emit_dir + "/jobs.txt", [&](std::ostream& o) { o << jobs_txt; });
    fmt::print(
        "wrote {} case files and {}/jobs.txt (one command per line, e.g. `parallel < "
        "{}/jobs.txt`); then "
        "`tbeam collect {} --param {}`\n",
        values.size(), emit_dir, emit_dir, emit_dir, param);
    return 0;
  }
  const fem::FemOptions base = fem_options(rc.c);
  std::vector<fem::FemOptions> opts;
  for (double v : values) {
    fem::FemOptions o = base;
    if (param == "h") o.h = v;
    if (param == "rtol") o.rtol = v, o.integrator = "ida";
    if (param == "dt") o.dt = v, o.integrator = "newmark";
    opts.push_back(o);
  }
  // Independent runs in parallel, `jobs` at a time.
  std::vector<StudyRow> rows(values.size());
  std::size_t next = 0;
  while (next < values.size()) {
    std::vector<std::future<nlohmann::json>> batch;
    const std::size_t start = next;
    for (int b = 0; b < jobs && next < values.size(); ++b, ++next)
      batch.push_back(std::async(std::launch::async, [&, i = next] {
        auto r = run_verify(rc, "", &opts[i]);
        return verify_json(rc, r);
      }));
    for (std::size_t b = 0; b < batch.size(); ++b)
      rows[start + b] = row_from_json(batch[b].get(), param, "converge");
  }
  return report_study(rows, param, a.csv == "-" ? "" : a.csv, json_path, out_dir);
}

int cmd_collect(const std::string& dir, const std::string& param, const std::string& json_path,
                const std::string& out_dir) {
  if (!json_path.empty()) check_output_file(json_path, "--json");
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("DIR", fmt::format("'{}' is not a directory", dir));
  std::vector<StudyRow> rows;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json" || e.path().filename().string().rfind("run_", 0) != 0)
      continue;
    std::ifstream in(e.path());
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const std::exception& ex) {
      throw InputError(
          "DIR", fmt::format("{}: not a tbeam verify JSON ({})", e.path().string(), ex.what()));
    }
    rows.push_back(row_from_json(j, param, e.path().string()));
  }
  std::vector<double> params;
  for (const auto& r : rows) params.push_back(r.param);
  if (rows.size() >= 2) require_distinct(params, "--param " + param);
  if (rows.size() < 2)
    throw InputError("DIR", fmt::format("{} has fewer than two run_*.json results", dir));
  return report_study(rows, param, "", json_path, out_dir);
}

}  // namespace tbeam::cli
