#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "report_text.hpp"
#include "tbeam/compare/external.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/text.hpp"
#include "tbeam/verify/plots.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;
using compare::kQuantityNames;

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

const char* formulation_word(analytic::Formulation f) {
  return f == analytic::Formulation::paper ? "printed" : "corrected";
}

}  // namespace

namespace detail {

std::string changed_settings_text(const VerifyRun& r) {
  std::string list;
  for (const auto& c : non_default_gate(r)) list += (list.empty() ? "" : "; ") + c;
  return list;
}

std::string settings_note(const VerifyRun& r) {
  const std::string list = changed_settings_text(r);
  return list.empty() ? "" : fmt::format(" under non-default gate settings ({})", list);
}

bool left_out(const VerifyRun& r, int k) {
  return !r.gate.judged[static_cast<std::size_t>(k)];
}

std::string left_out_text(const VerifyRun& r) {
  return fmt::format("left out by {} = \"{}\"", keys::kCompareQuantities,
                     compare::judged_quantities_text(r.gate));
}

bool has_own_verdict(const VerifyRun& r, int k) {
  return r.v.fe.present[k] && !r.v.gate.whole_run;
}

}  // namespace detail

using detail::has_own_verdict;
using detail::left_out;
using detail::settings_note;

namespace {

nlohmann::json sensitivity_json(const compare::CaseSensitivity& s) {
  nlohmann::json j = {{"factor", compare::kDetectFactor},
                      {"undetectable", s.undetectable},
                      {"inputs", nlohmann::json::object()}};
  for (const auto& i : s.inputs) {
    nlohmann::json e = {{"key", i.input.key},
                        {"value", i.value},
                        {"zero", i.zero},
                        {"detectable", i.detectable},
                        {"margin", i.margin}};
    for (int k = 0; k < kQuantities; ++k)
      if (s.gated[k]) {
        e["per_percent"][kQuantityNames[k]] = i.per_percent[k];
        e["at_factor"][kQuantityNames[k]] = i.at_detect[k];
      }
    j["inputs"][i.input.name] = e;
  }
  if (s.smallest_margin >= 0) {
    const auto& i = s.inputs[static_cast<std::size_t>(s.smallest_margin)];
    j["smallest_margin"] = {{"input", i.input.name}, {"margin", i.margin}};
  }
  return j;
}

}  // namespace

nlohmann::json verify_json(const ResolvedCase& rc, const VerifyRun& r) {
  nlohmann::json j;
  j["pass"] = r.v.gate.pass;
  j["verdict"] = compare::to_string(r.v.gate.verdict);
  if (!r.v.gate.reason.empty()) j["cannot_judge"] = r.v.gate.reason;
  // the run as a whole was not judged (every quantity for the run's reason)
  if (r.v.gate.verdict == compare::Verdict::cannot_judge) j["whole_run"] = r.v.gate.whole_run;
  if (!r.error_kind.empty()) j["error_kind"] = r.error_kind;
  j["reference"] = analytic::to_string(r.v.reference);
  j["case"] = {{"name", rc.c.name},
               {"file", rc.c.source},
               {"resolved", rc.c.resolved},
               {"omega", rc.load.omega},
               {"v", rc.load.v}};
  j["source"] = r.source;
  j["h"] = r.v.h;
  const auto changed = non_default_gate(r);
  j["gate"] = {{"norm", to_string(r.gate.norm)},
               {"window", to_string(r.gate.window)},
               {"exclude", r.v.away.exclude},
               {"loads", compare::reference_series(r.v).loads},
               {"default_settings", changed.empty()},
               {"non_default", changed},
               {"quantities", compare::judged_quantities_text(r.gate)}};
  nlohmann::json out = nlohmann::json::array();  // [] when every quantity is judged
  for (int k = 0; k < kQuantities; ++k)
    if (left_out(r, k)) out.push_back(kQuantityNames[k]);
  j["gate"]["left_out"] = out;
  nlohmann::json q = nlohmann::json::object();  // {} even when nothing was judged
  for (int k = 0; k < kQuantities; ++k) {
    if (!r.v.fe.present[k]) continue;
    const auto& a = r.v.away.q[k];
    const auto& w = r.gate.window == compare::Window::away ? r.v.away.q[k] : r.v.full.q[k];
    q[kQuantityNames[k]] = {{"rel_l2", w.rel_l2},
                            {"rel_max", w.rel_max},
                            {"tol", r.gate.tol[k]},
                            {"pass", r.v.gate.quantity_pass[k]},
                            {"away", errors_json(a)},
                            {"full", errors_json(r.v.full.q[k])},
                            {"vs_paper_away", errors_json(r.v.paper_away.q[k])},
                            {"vs_paper_full", errors_json(r.v.paper_full.q[k])},
                            {"vs_corrected_away", errors_json(r.v.corrected_away.q[k])},
                            {"vs_corrected_full", errors_json(r.v.corrected_full.q[k])},
                            {"verdict", compare::to_string(r.v.gate.quantity_verdict[k])}};
    if (r.v.gate.quantity_verdict[k] == compare::Verdict::cannot_judge)
      q[kQuantityNames[k]]["cannot_judge"] = r.v.gate.quantity_reason[k];
  }
  j["quantities"] = q;
  if (r.sensitivity) j["sensitivity"] = sensitivity_json(*r.sensitivity);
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

namespace {

/// "Phi, V": the quantities with their own verdict `verdict`.
std::string quantities_with(const VerifyRun& r, compare::Verdict verdict) {
  std::string list;
  for (int k = 0; k < kQuantities; ++k)
    if (has_own_verdict(r, k) && r.v.gate.quantity_verdict[k] == verdict)
      list += (list.empty() ? "" : ", ") + std::string(kQuantityNames[k]);
  return list;
}

}  // namespace

namespace {

/// The table's result for quantity k: "pass", `fail`, or "-" (cannot be judged).
std::string result_word(const VerifyRun& r, int k, const char* fail) {
  if (!has_own_verdict(r, k)) return "-";
  switch (r.v.gate.quantity_verdict[k]) {
    case compare::Verdict::pass:
      return "pass";
    case compare::Verdict::fail:
      return fail;
    case compare::Verdict::cannot_judge:
      break;
  }
  return "-";
}

}  // namespace

std::string result_line(const VerifyRun& r) {
  const auto& v = r.v;
  const std::string passed = quantities_with(r, compare::Verdict::pass),
                    cannot = quantities_with(r, compare::Verdict::cannot_judge);
  if (v.gate.verdict == compare::Verdict::cannot_judge)
    return "CANNOT JUDGE — " + v.gate.reason +
           (passed.empty() ? ""
                           : fmt::format(" ({} within tolerance: a run passes only when every "
                                         "quantity judged does)",
                                         passed));
  const std::string note = settings_note(r);
  const std::string failed = quantities_with(r, compare::Verdict::fail);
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
  if (v.gate.pass) return "PASS" + note + " — " + which;
  return fmt::format("FAIL{} — {} above tolerance against the {} closed form; {}{}", note, failed,
                     formulation_word(v.reference),
                     cannot.empty() ? "" : cannot + " cannot be judged (above); ", which);
}

namespace {

/// Another code's results: how steady its fitted window is, per quantity given.
std::string steady_lines(const VerifyRun& r) {
  if (!r.fem.is_object() || !r.fem.contains("steady")) return "";
  const auto& st = r.fem["steady"];
  std::string out = fmt::format(
      "\n  steady state of the file's window (relative to each quantity's amplitude):\n"
      "  {:<5} {:>12} {:>12} {:>12}\n",
      "q", "drift", "constant", "residual");
  for (int k = 0; k < kQuantities; ++k) {
    const char* q = kQuantityNames[k];
    if (!st.contains("drift") || !st["drift"].contains(q) || !r.v.fe.present[k]) continue;
    out += fmt::format("  {:<5} {:>12.3e} {:>12.3e} {:>12.3e}\n", q, st["drift"][q].get<double>(),
                       st["offset"][q].get<double>(), st["residual"][q].get<double>());
  }
  out += fmt::format(
      "  (drift: between the window's two halves, allowed <= {:g} x tol for Phi and Psi, "
      "tol for M and V; constant and residual: allowed <= tol)\n",
      compare::kMaxDriftShareOfTolerance);
  if (r.fem.contains("model_form")) {
    const auto& f = r.fem["model_form"];
    out += fmt::format(
        "  model form: k' = {:.4g} fits the file's Phi best (rel_l2 {:.3e} there, {:.3e} at the "
        "case's k' = {:.4g})\n",
        f["best_kappa"].get<double>(), f["Phi_rel_l2_at_best"].get<double>(),
        f["Phi_rel_l2_at_case"].get<double>(), f["case_kappa"].get<double>());
    // A range wider than a factor of 2 (say 0.5 … 1) spans the shear
    // coefficients beam elements are built with (5/6, 1): no verdict on k'.
    constexpr double kWideKappaRange = 2.0;
    if (f.contains("kappa_within_tol_min")) {
      const double lo = f["kappa_within_tol_min"].get<double>(),
                   hi = f["kappa_within_tol_max"].get<double>();
      out += fmt::format("    k' in [{:.3g}, {:.3g}] keeps Phi's rel_l2 within tol_Phi{}\n", lo, hi,
                         hi / lo > kWideKappaRange ? " (this case hardly tells k' apart)" : "");
    } else {
      out += fmt::format(
          "    no k' in [{:g}, {:g}] brings Phi within tol_Phi: not a matter of the shear "
          "coefficient\n",
          f["kappa_scan_min"].get<double>(), f["kappa_scan_max"].get<double>());
    }
  }
  return out;
}

/// "  stop: …": where tbeam's FE run ended and the evidence (docs/fem.md,
/// "Stop on evidence"); empty for another code's results.
std::string stop_line(const nlohmann::json& fem) {
  if (!fem.is_object() || !fem.contains("stop")) return {};
  const auto& st = fem["stop"];
  const auto number = [](const nlohmann::json& x) {
    return x.is_number() ? fmt::format("{:.2g}", x.get<double>()) : std::string("-");
  };
  const auto& b = st["bound"];
  const std::string bounds = fmt::format("Phi {}, Psi {}, M {}, V {}", number(b["Phi"]),
                                         number(b["Psi"]), number(b["M"]), number(b["V"]));
  // In metres of travel; in seconds for a load at rest.
  const bool still = !(st["planned_travel"].get<double>() > 0);
  const auto span = [&](const char* travel, double time) {
    return still ? fmt::format("{:.4g} s", time)
                 : fmt::format("{:.4g} m", st[travel].get<double>());
  };
  std::string planned = span("planned_travel", fem["time"]["t_sample"].get<double>());
  if (st.value("work_capped", false))
    planned += ", brought within fem.work_limit from the travel rule's " +
               span("rule_travel", st["rule_t_sample"].get<double>());
  if (st["on_evidence"].get<bool>())
    return fmt::format(
        "  stop: on evidence after {} of the planned {} (the transient left is "
        "below {}; fem.steady_tol {:g})\n",
        span("travel", st["window_start"].get<double>()), planned, bounds,
        st["steady_tol"].get<double>());
  if (st["rule"] == "planned")
    return fmt::format("  stop: at the planned end, {} of travel\n", planned);
  return fmt::format(
      "  stop: at the planned end, {} of travel: none of {} checks passed "
      "(the last bounds {}; fem.steady_tol {:g})\n",
      planned, st["checks"].get<int>(), bounds, st["steady_tol"].get<double>());
}

}  // namespace

std::string verify_table(const ResolvedCase& rc, const VerifyRun& r) {
  const auto& v = r.v;
  std::string out;
  auto say = [&out](auto&&... args) {
    fmt::format_to(std::back_inserter(out), std::forward<decltype(args)>(args)...);
  };
  say("tbeam verify — case '{}' ({})\n", rc.c.name, rc.c.source);
  say("  FE: {}\n", r.source);
  out += stop_line(r.fem);
  if (r.fem.is_object() && r.fem.contains("reading_notes"))
    for (const auto& note : r.fem["reading_notes"]) say("  NOTE: {}\n", note.get<std::string>());
  say("  closed form: {} (reference) and {}; v = {} m/s, omega = {:.6g} rad/s\n",
      v.reference == analytic::Formulation::paper ? "paper (eqs 21-22 as printed)" : "corrected",
      v.reference == analytic::Formulation::paper ? "corrected" : "paper (eqs 21-22 as printed)",
      rc.load.v, rc.load.omega);
  if (v.fe.x1.empty())
    say("  window: no point\n");
  else
    say("  window x1 in [{}, {}] m, {} points; away = {} {:.4g} m ({} elements of h = {:.4g} "
        "m)\n",
        v.fe.x1.front(), v.fe.x1.back(), v.fe.x1.size(),
        rc.train.single() ? std::string("|x1| >=")
                          : fmt::format("beyond each of the {} loads by >=", rc.train.loads.size()),
        v.away.exclude, r.gate.exclude_elements, v.h);
  say("  gate: {} on the {} window\n", to_string(r.gate.norm), to_string(r.gate.window));
  for (const auto& c : non_default_gate(r)) say("  NOTE: non-default gate setting {}\n", c);
  say("\n");
  say("  {:<5} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}  {:<6} {:>14}\n", "", "rel_max", "rel_l2",
      "rel_max", "phase [deg]", "", "", "",
      v.reference == analytic::Formulation::paper ? "vs corrected K" : "vs printed K");
  say("  {:<5} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}  {:<6} {:>14}\n", "q", "(away)", "(away)",
      "(full)", "(away)", "gated", "tol", "result", "rel_max (away)");
  for (int k = 0; k < kQuantities; ++k) {
    if (!v.fe.present[k]) {
      say("  {:<5} {:>12}\n", kQuantityNames[k],
          left_out(r, k) ? fmt::format("left out ({})", keys::kCompareQuantities) : "not given");
      continue;
    }
    say("  {:<5} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3f} {:>10.3e} {:>10.3e}  {:<6} {:>14.3e}\n",
        kQuantityNames[k], v.away.q[k].rel_max, v.away.q[k].rel_l2, v.full.q[k].rel_max,
        v.away.q[k].phase_max_deg, v.gate.value[k], r.gate.tol[k], result_word(r, k, "FAIL"),
        v.other_away.q[k].rel_max);
  }
  for (int k = 0; k < kQuantities; ++k)
    if (has_own_verdict(r, k) && v.gate.quantity_verdict[k] == compare::Verdict::cannot_judge)
      say("  {}: cannot judge — {}\n", kQuantityNames[k], v.gate.quantity_reason[k]);
  say("{}", steady_lines(r));
  if (const std::string d = detectability_line(r); !d.empty()) say("  {}\n", d);
  say("\n  RESULT: {}\n", result_line(r));
  return out;
}

namespace {

/// Below the Markdown table: each quantity that cannot be judged, and those left out.
std::string notes_markdown(const VerifyRun& r) {
  std::string out, left;
  for (int k = 0; k < kQuantities; ++k) {
    if (has_own_verdict(r, k) && r.v.gate.quantity_verdict[k] == compare::Verdict::cannot_judge)
      out +=
          fmt::format("\n{}: cannot judge — {}\n", kQuantityNames[k], r.v.gate.quantity_reason[k]);
    if (left_out(r, k)) left += (left.empty() ? "" : ", ") + std::string(kQuantityNames[k]);
  }
  if (!left.empty()) out += fmt::format("\nNot judged: {}, {}.\n", left, detail::left_out_text(r));
  return out;
}

}  // namespace

std::vector<std::string> report_files() {
  return {"fe.csv",    "corrected.csv", "paper.csv",           "verify.json",
          "report.md", "response.png",  "amplitude_phase.png", "error.png"};
}

std::vector<std::string> write_report(const ResolvedCase& rc, const VerifyRun& r,
                                      const std::string& dir) {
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
  md << fmt::format("Gate: `{}` on the `{}` window (away: {} {:.4g} m = {} × h, h = {:.4g} m).\n\n",
                    to_string(r.gate.norm), to_string(r.gate.window),
                    rc.train.single()
                        ? std::string("|x1| ≥")
                        : fmt::format("beyond each of the {} loads by ≥", rc.train.loads.size()),
                    r.v.away.exclude, r.gate.exclude_elements, r.v.h);
  md << "| quantity | rel_max (away) | rel_l2 (away) | rel_max (full) | phase (away) [deg] | tol | "
        "result | vs other formulation, rel_max (away) |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (int k = 0; k < kQuantities; ++k) {
    if (!r.v.fe.present[k]) continue;
    md << fmt::format("| {} | {:.3e} | {:.3e} | {:.3e} | {:.3f} | {:.3e} | {} | {:.3e} |\n",
                      kQuantityNames[k], r.v.away.q[k].rel_max, r.v.away.q[k].rel_l2,
                      r.v.full.q[k].rel_max, r.v.away.q[k].phase_max_deg, r.gate.tol[k],
                      result_word(r, k, "**FAIL**"), r.v.other_away.q[k].rel_max);
  }
  md << notes_markdown(r);
  if (const std::string d = detectability_line(r); !d.empty())
    md << "\nDetectability: " << d << ".\n";
  md << "\n![Re/Im](response.png)\n\n![amplitude/"
        "phase](amplitude_phase.png)\n\n![error](error.png)\n\n";
  md << "## Case (as resolved)\n\n```toml\n";
  for (const auto& line : rc.c.resolved) md << line << "\n";
  md << "```\n\n## FE run\n\n```json\n" << dump_exact(r.fem) << "```\n";
  const std::string text = md.str();
  // The plots first, report.md last: an interrupted run leaves no report that
  // links to missing images.
  std::vector<std::string> warnings;
  if (!run_plot_script(verify_plot_script(), {dir})) {
    const std::string why = plots_missing_reason();
    warnings.push_back(fmt::format("report plots not rendered ({}); the tables are complete",
                                   why.empty() ? "python3 + matplotlib needed" : why));
  }
  write_output(dir + "/report.md", [&](std::ostream& o) { o << text; });
  return warnings;
}

}  // namespace tbeam::verify
