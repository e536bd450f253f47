// The reports of a convergence study (study.hpp): the table, JSON, CSV,
// JUnit and the study directory.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/plots.hpp"
#include "tbeam/verify/study.hpp"
#include "xml_text.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;
using compare::kQuantityNames;

/// fmt::format_to onto the end of `out`: the reports' one way to write a line.
auto appender(std::string& out) {
  return [&out](auto&&... args) {
    fmt::format_to(std::back_inserter(out), std::forward<decltype(args)>(args)...);
  };
}

/// The per-quantity Richardson lines and the runs' own verdicts (files).
void say_runs_and_richardson(const Study& s, std::string& out) {
  const auto say = appender(out);
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (!s.rows[i].source.empty())
      say("  run {}: {} ({}){}\n", i + 1, s.rows[i].source, s.rows[i].verdict,
          s.rows[i].reason.empty() ? "" : ": " + s.rows[i].reason);
  bool header = false;
  for (int k = 0; k < kQuantities; ++k) {
    const auto& rich = s.rms_richardson[k];
    if (!rich || !(std::isfinite(rich->extrapolated) && std::isfinite(rich->gci_fine))) continue;
    if (!header)
      say("\n  Richardson on each quantity's RMS over the window (three finest runs):\n");
    header = true;
    const double exact = s.rows.back().rms_exact[k];
    say("    {:<3} apparent order {:.3f}, extrapolated {:.6e} (closed form {:.6e}, rel. diff "
        "{:.2e}), GCI_fine = {:.3e}{}\n",
        kQuantityNames[k], rich->order, rich->extrapolated, exact,
        std::abs(rich->extrapolated - exact) / std::abs(exact), rich->gci_fine,
        rich->oscillatory ? " (oscillatory)" : "");
  }
}

/// The order gate's lines: each judged quantity and the verdict.
void say_order(const Study& s, std::string& out) {
  if (!s.order) return;
  const auto say = appender(out);
  const auto& g = *s.order;
  say("\n  Order verification (band ±{:.2g} around the formal order; docs/verification.md):\n",
      s.order_options->band);
  for (int k = 0; k < kQuantities; ++k) {
    const auto& formal = s.order_options->formal[k];
    if (!formal) continue;
    const auto& q = g.q[k];
    if (!q.judged) {
      say("    {:<3} formal {:.3g}: not given by every run, not judged\n", kQuantityNames[k],
          *formal);
      continue;
    }
    say("    {:<3} formal {:.3g}, observed {}: {}{}\n", kQuantityNames[k], *formal,
        std::isfinite(q.observed)
            ? fmt::format("{:.2f} (runs {}-{})", q.observed, q.range_first + 1, s.rows.size())
            : std::string("-"),
        compare::to_string(q.verdict),
        q.verdict == compare::Verdict::cannot_judge ? " — " + q.reason : "");
  }
  say("\n  ORDER: {}{}\n",
      g.verdict == compare::Verdict::pass   ? "PASS"
      : g.verdict == compare::Verdict::fail ? "FAIL"
                                            : "CANNOT JUDGE",
      g.reason.empty() ? "" : " — " + g.reason);
}

nlohmann::json order_json(const Study& s) {
  const auto& g = *s.order;
  nlohmann::json j = {{"band", s.order_options->band},
                      {"verdict", compare::to_string(g.verdict)},
                      {"reason", g.reason}};
  for (int k = 0; k < kQuantities; ++k) {
    const auto& formal = s.order_options->formal[k];
    if (!formal) continue;
    const auto& q = g.q[k];
    j["quantities"][kQuantityNames[k]] = {
        {"formal", *formal},          {"judged", q.judged},
        {"successive", q.successive}, {"range_first_run", q.range_first + 1},
        {"observed", q.observed},     {"verdict", compare::to_string(q.verdict)},
        {"reason", q.reason}};
  }
  return j;
}

}  // namespace

std::string study_table(const Study& s) {
  std::string out;
  const auto say = appender(out);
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
  say_runs_and_richardson(s, out);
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
  say_order(s, out);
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
    r["verdict"] = rows[i].verdict;
    if (!rows[i].reason.empty()) r["reason"] = rows[i].reason;
    if (!rows[i].source.empty()) r["source"] = rows[i].source;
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
  for (int k = 0; k < kQuantities; ++k)
    if (const auto& rk = s.rms_richardson[k])
      j["rms_richardson"][kQuantityNames[k]] = {{"order", rk->order},
                                                {"extrapolated", rk->extrapolated},
                                                {"exact", s.rows.back().rms_exact[k]},
                                                {"gci_fine", rk->gci_fine},
                                                {"oscillatory", rk->oscillatory}};
  j["verdict"] = compare::to_string(study_verdict(s));
  if (s.order) j["order_verification"] = order_json(s);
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

namespace {

/// The JUnit test cases of a study, counted.
struct JunitCases {
  int tests = 0, failures = 0, errors = 0;
  std::string xml;
  std::string case_name;
  void add(const std::string& name, const std::string& body) {
    ++tests;
    xml += fmt::format(
        "    <testcase classname=\"tbeam.converge.{}\" name=\"{}\">\n{}    </testcase>\n",
        xml_escaped(case_name), xml_escaped(name), body);
  }
  void error(const std::string& name, const std::string& message) {
    ++errors;
    add(name,
        fmt::format("      <error type=\"cannot_judge\" message=\"{}\"/>\n", xml_escaped(message)));
  }
};

/// One test case for quantity k of a study judged for its order.
void add_order_case(JunitCases& c, const Study& s, int k) {
  const auto& formal = s.order_options->formal[k];
  const auto& q = s.order->q[k];
  if (!formal || !q.judged) return;
  const std::string figures = fmt::format(
      "{}: observed order {:.3f} (least squares over runs {}-{}), formal {:.3g}, band {:.2g}",
      kQuantityNames[k], q.observed, q.range_first + 1, s.rows.size(), *formal,
      s.order_options->band);
  if (q.verdict == compare::Verdict::pass) {
    c.add(kQuantityNames[k],
          fmt::format("      <system-out>{}</system-out>\n", xml_escaped(figures)));
  } else if (q.verdict == compare::Verdict::fail) {
    ++c.failures;
    c.add(kQuantityNames[k], fmt::format("      <failure type=\"order\" message=\"{}\"/>\n",
                                         xml_escaped(figures + ": " + q.reason)));
  } else {
    c.error(kQuantityNames[k], kQuantityNames[k] + std::string(": ") + q.reason);
  }
}

}  // namespace

std::string study_junit(const Study& s, const std::string& case_name) {
  JunitCases c;
  c.case_name = case_name;
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (whole_run_cannot_judge(s.rows[i]))
      c.error(fmt::format("run {}", i + 1), s.rows[i].source + ": " + s.rows[i].reason);
  if (s.order)
    for (int k = 0; k < kQuantities; ++k) add_order_case(c, s, k);
  // a whole-series reason (too few runs, nothing judged): never an empty report
  if (s.order && s.order->verdict == compare::Verdict::cannot_judge && c.tests == 0)
    c.error("order study", s.order->reason);
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites tests=\"{0}\" failures=\"{1}\" errors=\"{2}\">\n"
      "  <testsuite name=\"tbeam converge {3}\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\">\n"
      "    <properties>\n"
      "      <property name=\"parameter\" value=\"{4}\"/>\n"
      "      <property name=\"runs\" value=\"{5}\"/>\n"
      "      <property name=\"result\" value=\"{6}\"/>\n"
      "    </properties>\n{7}  </testsuite>\n</testsuites>\n",
      c.tests, c.failures, c.errors, xml_escaped(case_name), to_string(s.param), s.rows.size(),
      compare::to_string(study_verdict(s)), c.xml);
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
