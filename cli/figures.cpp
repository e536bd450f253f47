// cli/figures.cpp — `tbeam figures`: the paper's Figs 5–12 (verify/figures.hpp)
// written, what could not be drawn said on stderr.
#include "tbeam/verify/figures.hpp"

#include <fmt/format.h>

#include <iostream>

#include "builtin_case.hpp"
#include "commands.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/plots.hpp"

namespace tbeam::cli {

std::vector<std::string> write_figures(const ResolvedCase& rc, const std::string& dir, bool plots) {
  const auto written =
      verify::write_paper_figures(rc, dir, plots, [](const verify::SkippedPoint& p) {
        std::cerr << "tbeam: figure " << p.figure << ": point skipped: " << p.reason << '\n';
      });
  const std::string missing = verify::plots_missing_reason();
  if (!written.not_rendered.empty())
    std::cerr << "tbeam: warning: PNG figures not rendered ("
              << (missing.empty() ? "python3 with matplotlib needed; ran: " + written.not_rendered
                                  : missing)
              << "); the CSV files are complete\n";
  return written.files;
}

std::vector<std::pair<std::string, std::string>> files_in(const std::string& flag,
                                                          const std::string& dir,
                                                          const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  if (dir.empty()) return out;
  for (const auto& n : names) out.emplace_back(flag, dir + "/" + n);
  return out;
}

ExitCode cmd_figures(const CaseArgs& a, const std::string& out_dir, bool plots) {
  // Without CASE: the paper's rail as bundled (cases/uic60_paper.toml, built
  // into the binary), so the command does not depend on the working directory.
  const ResolvedCase rc = a.case_path.empty()
                              ? resolve_text(kBuiltinPaperCase, a.sets, "built-in uic60_paper")
                              : resolve(a.case_path, a.sets);
  check_output_dir(out_dir, "--out");
  check_distinct_paths(files_in("--out", out_dir, verify::paper_figure_files()),
                       {{"CASE", a.case_path}});
  for (const auto& f : write_figures(rc, out_dir, plots)) std::cout << f << '\n';
  return ExitCode::ok;
}

}  // namespace tbeam::cli
