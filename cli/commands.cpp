// cli/commands.cpp — the closed form's tables (response, stiffness, critical,
// resonance) and the key reference: flags in, one verify/ call, the table out.
#include "commands.hpp"

#include <fmt/format.h>

#include <iostream>

#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/verify/case_keys.hpp"

namespace tbeam::cli {
namespace {

/// The CASE read with its --set overrides, and the --csv path checked.
ResolvedCase resolve_for_csv(const CaseArgs& a) {
  ResolvedCase rc = resolve(a.case_path, a.sets);
  check_output_file(a.csv, "--csv");
  check_distinct_paths({{"--csv", a.csv}}, {{"CASE", a.case_path}});
  return rc;
}

}  // namespace

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "tbeam: warning: " << w << '\n';
}

ExitCode cmd_keys(bool markdown) {
  std::cout << (markdown ? verify::case_keys_markdown() : verify::case_keys_text());
  return ExitCode::ok;
}

ExitCode cmd_response(const CaseArgs& a, const std::string& x1_range,
                      verify::ResponseMethod method) {
  const ResolvedCase rc = resolve_for_csv(a);
  const auto x = parse_range(x1_range, "--x1");
  verify::response_table(verify::response(rc, x, method)).write(a.csv);
  return ExitCode::ok;
}

ExitCode cmd_stiffness(const CaseArgs& a, const std::string& v_range, verify::StiffnessPart part) {
  const ResolvedCase rc = resolve_for_csv(a);
  const auto vs = parse_range(v_range, "--v");
  const auto k = verify::stiffness_table(rc, vs, part, [](const std::string& skipped) {
    std::cerr << "tbeam: warning: " << skipped << '\n';
  });
  k.table.write(a.csv);
  if (k.skipped)
    std::cerr << "tbeam: warning: " << k.skipped << " of " << vs.size() << " rows skipped\n";
  return ExitCode::ok;
}

ExitCode cmd_critical(const CaseArgs& a, const std::string& omega_range) {
  const ResolvedCase rc = resolve_for_csv(a);
  verify::critical_table(rc, omega_range).write(a.csv);
  return ExitCode::ok;
}

ExitCode cmd_resonance(const CaseArgs& a, const std::string& v_range, double omega_max) {
  const ResolvedCase rc = resolve_for_csv(a);
  verify::resonance_table(rc, v_range, omega_max).write(a.csv);
  return ExitCode::ok;
}

}  // namespace tbeam::cli
