// verify/src/report_junit.cpp — `verify --junit`: one test suite for the case,
// one test case per quantity, each with its own verdict (verification.hpp).
#include <fmt/format.h>

#include <string>
#include <utility>

#include "report_text.hpp"
#include "tbeam/core/text.hpp"
#include "tbeam/verify/verification.hpp"
#include "xml_text.hpp"

namespace tbeam::verify {

using compare::kQuantities;
using compare::kQuantityNames;

namespace {

enum class Outcome { passed, failure, error, skipped };

/// Quantity k's test case: its body and outcome. A quantity without a verdict
/// of its own (not given, left out, or the run refused as a whole) is skipped
/// in a run that was judged, and an error with the run's reason in one that
/// cannot be judged: a CI report never shows a run that was not judged as
/// partly fine.
std::pair<std::string, Outcome> test_case(const VerifyRun& r, int k, const std::string& note) {
  const auto& v = r.v;
  const std::string q = kQuantityNames[k];
  if (!detail::has_own_verdict(r, k)) {
    const std::string absent =
        detail::left_out(r, k) ? detail::left_out_text(r) : "not given by the FE results";
    if (v.gate.verdict != compare::Verdict::cannot_judge)
      return {fmt::format("      <skipped message=\"{}\"/>\n", xml_escaped(absent)),
              Outcome::skipped};
    const std::string message =
        "cannot judge: " + v.gate.reason + (v.gate.whole_run ? "" : " (" + q + ": " + absent + ")");
    return {fmt::format("      <error type=\"{}\" message=\"{}\"/>\n",
                        r.error_kind.empty() ? "cannot_judge" : r.error_kind, xml_escaped(message)),
            Outcome::error};
  }
  const std::string figures = fmt::format(
      "{} = {:.4e} (tolerance {:g}){}; rel_max away {:.4e}, rel_l2 away {:.4e}, rel_max full "
      "{:.4e}, phase {:.3f} deg",
      to_string(r.gate.norm), v.gate.value[k], r.gate.tol[k], note, v.away.q[k].rel_max,
      v.away.q[k].rel_l2, v.full.q[k].rel_max, v.away.q[k].phase_max_deg);
  switch (v.gate.quantity_verdict[k]) {
    case compare::Verdict::pass:
      return {fmt::format("      <system-out>{}</system-out>\n", xml_escaped(figures)),
              Outcome::passed};
    case compare::Verdict::fail:
      return {fmt::format("      <failure type=\"gate\" message=\"{}\"/>\n",
                          xml_escaped(q + " failed the gate: " + figures)),
              Outcome::failure};
    case compare::Verdict::cannot_judge:
      break;
  }
  return {fmt::format(
              "      <error type=\"cannot_judge\" message=\"{}\"/>\n",
              xml_escaped("cannot judge " + q + ": " + v.gate.quantity_reason[k] + "; " + figures)),
          Outcome::error};
}

}  // namespace

std::string verify_junit(const ResolvedCase& rc, const VerifyRun& r) {
  int failures = 0, errors = 0, skipped = 0;
  std::string cases, gate_settings = detail::changed_settings_text(r);
  if (gate_settings.empty()) gate_settings = "defaults";
  const std::string note = detail::settings_note(r);
  for (int k = 0; k < kQuantities; ++k) {
    cases += fmt::format("    <testcase classname=\"tbeam.verify.{}\" name=\"{}\">\n",
                         xml_escaped(rc.c.name), kQuantityNames[k]);
    const auto [body, outcome] = test_case(r, k, note);
    failures += outcome == Outcome::failure;
    errors += outcome == Outcome::error;
    skipped += outcome == Outcome::skipped;
    cases += body + "    </testcase>\n";
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" skipped=\"{3}\">\n"
      "  <testsuite name=\"tbeam verify {4}\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" "
      "skipped=\"{3}\">\n"
      "    <properties>\n"
      "      <property name=\"source\" value=\"{5}\"/>\n"
      "      <property name=\"result\" value=\"{6}\"/>\n"
      "      <property name=\"gate_settings\" value=\"{8}\"/>\n"
      "    </properties>\n{7}  </testsuite>\n</testsuites>\n",
      kQuantities, failures, errors, skipped, xml_escaped(rc.c.name), xml_escaped(r.source),
      xml_escaped(result_line(r)), cases, xml_escaped(gate_settings));
}

}  // namespace tbeam::verify
