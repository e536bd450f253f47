// tbeam/verify/figures.hpp — the data of the paper's Figs 5–12 for a case's
// rail, as CSV tables, and the PNGs rendered from them by
// plots/paper_figures.py (`tbeam figures`, `tbeam summary --out`).
//
// Nothing here prints: a point K is singular at is reported to the caller's
// `on_skipped`, a rendering that failed is returned.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tbeam/core/output.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

/// A point of Figs 7–8 left out: K is singular there (eq 28).
struct SkippedPoint {
  int figure = 0;
  std::string reason;
};
using OnSkippedPoint = std::function<void(const SkippedPoint&)>;

/// One CSV of the figures: its file name and how its table is computed.
struct PaperFigure {
  std::string file;
  std::function<CsvTable(const OnSkippedPoint&)> table;
};

/// The figures' CSVs in the order they are written: Fig 5 (critical velocity
/// and resonant frequency against k_s), Fig 6 (critical velocity against
/// frequency), Figs 7–8 (K(v) at ω = 0 and 400 rad/s for several damping
/// ratios, each formulation), Fig 9 (shape functions, eq 27) and Figs 10–12
/// (responses, each formulation) at ω/ω_r = 0 … 4. InputError("load.v") when
/// the case has no resonant frequency ω_r (Figs 9–12 are drawn at multiples of it).
std::vector<PaperFigure> paper_figures(const ResolvedCase& rc);

/// Every name write_paper_figures can create (the CSVs, and PNGs with plots).
std::vector<std::string> paper_figure_files();

struct WrittenFigures {
  std::vector<std::string> files;  ///< the paths written, in order
  /// The command that was to render the PNGs, when it failed (python3 with
  /// matplotlib missing); empty when they were rendered or not asked for.
  std::string not_rendered;
};
/// Each CSV into `dir` (created) as it is computed, then with `plots` the
/// PNGs; nothing is written when paper_figures refuses the case.
WrittenFigures write_paper_figures(const ResolvedCase& rc, const std::string& dir, bool plots,
                                   const OnSkippedPoint& on_skipped);

}  // namespace tbeam::verify
