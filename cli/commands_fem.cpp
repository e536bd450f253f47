// cli/commands_fem.cpp — `tbeam fem`: the fixed-frame FE run and its moving-frame steady state.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "tbeam/interop/fe_history.hpp"

namespace tbeam::cli {

namespace {

/// Every output time records every history point: a few hundred is a lot.
void check_history_count(const fem::FemOptions& o) {
  constexpr std::size_t kMaxHistoryPoints = 1000;
  if (o.history_x.size() + o.history_x1.size() > kMaxHistoryPoints)
    throw InputError(o.history_x.size() >= o.history_x1.size() ? "--history-x" : "--history-x1",
                     fmt::format("{} history points; allowed at most {} (each is recorded at "
                                 "every output time of the run)",
                                 o.history_x.size() + o.history_x1.size(), kMaxHistoryPoints));
}

/// History points must lie on the planned beam `s` for the whole run.
void check_history_points(const ResolvedCase& rc, const fem::FemOptions& o,
                          const fem::FemSetup& s) {
  const double L = s.layout.length, x0 = s.layout.x_start, run = rc.load.v * s.t_end;
  for (double x : o.history_x)
    if (!(x >= 0.0 && x <= L))
      throw InputError("--history-x",
                       fmt::format("x = {} m is off the beam; allowed range [0, {}] m", x, L));
  for (double x1 : o.history_x1)
    if (!(x1 >= -x0 && x1 <= L - x0 - run))
      throw InputError("--history-x1",
                       fmt::format("x1 = {} m leaves the beam during the run; allowed range "
                                   "[{:.6g}, {:.6g}] m",
                                   x1, -x0, L - x0 - run));
}

}  // namespace

namespace {

void check_fem_outputs(const CaseArgs& a, const FemArgs& f) {
  check_output_file(a.csv, "--csv");
  if (!f.json.empty()) check_output_file(f.json, "--json");
  if (!f.history.empty()) check_output_file(f.history, "--history");
  if (!f.export_history.empty()) check_output_file(f.export_history, "--export-history");
  check_distinct_paths({{"--csv", a.csv},
                        {"--json", f.json},
                        {"--history", f.history},
                        {"--export-history", f.export_history}},
                       {{"CASE", a.case_path}});
}

/// Comma-separated values or FROM:TO:STEP ranges.
std::vector<double> point_list(const std::string& text, const char* field) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const auto comma = text.find(',', start);
    const auto part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto r = parse_range(part, field);
    out.insert(out.end(), r.begin(), r.end());
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

/// `step()`, with an error of the window (fem.x1_*, fem.dx1) blamed on --x1
/// when the window came from it.
template <class Step>
auto blaming_x1(const FemArgs& f, Step&& step) -> decltype(step()) {
  try {
    return step();
  } catch (const InputError& e) {
    const bool window =
        e.field() == keys::kFemX1Min || e.field() == keys::kFemX1Max || e.field() == keys::kFemDx1;
    if (!f.x1.empty() && window) throw InputError("--x1", fmt::format("'{}': {}", f.x1, e.what()));
    throw;
  }
}

/// The case's FE options with the flags applied and checked (not yet planned).
fem::FemOptions options_from_flags(const ResolvedCase& rc, const FemArgs& f) {
  fem::FemOptions o = fem_options(rc.c);
  if (!f.x1.empty()) {
    const auto x = parse_range(f.x1, "--x1");
    o.x1_min = x.front();
    o.x1_max = x.back();
    o.dx1 = x.size() > 1 ? x[1] - x[0] : 1.0;
  }
  blaming_x1(f, [&] { fem::check(o); });
  o.history_x = point_list(f.history_x, "--history-x");
  o.history_x1 = point_list(f.history_x1, "--history-x1");
  if (!f.history.empty() && o.history_x.empty() && o.history_x1.empty())
    throw InputError("--history", "give --history-x and/or --history-x1 points");
  if (f.history.empty() && !(o.history_x.empty() && o.history_x1.empty()))
    throw InputError(o.history_x.empty() ? "--history-x1" : "--history-x",
                     "history points need --history FILE to be written to");
  check_history_count(o);
  o.export_history = !f.export_history.empty();
  return o;
}

void write_histories(const fem::FemOptions& o, const fem::FemResult& r, const std::string& path) {
  std::vector<std::string> cols = {"t"};
  for (double x : o.history_x) cols.push_back("w_x_" + format_exact(x));
  for (double x : o.history_x1) cols.push_back("w_x1_" + format_exact(x));
  CsvTable h(cols);
  for (std::size_t k = 0; k < r.history.t.size(); ++k) {
    std::vector<double> row = {r.history.t[k]};
    for (const auto& fixed : r.history.fixed) row.push_back(fixed[k]);
    for (const auto& m : r.history.moving) row.push_back(m[k]);
    h.add_row(row);
  }
  h.write(path);
}

/// The FE-history format other codes' results are read in
/// (interop/fe_history.hpp; docs/verification.md, "Checking another FE code").
void write_exported_history(const ResolvedCase& rc, const fem::FemResult& r,
                            const std::string& path) {
  write_output(path, [&](std::ostream& out) {
    interop::FeHistoryResolution resolution;  // what an order study reads back
    resolution.h = r.setup.layout.h;
    if (r.setup.integrator == fem::Integrator::newmark) resolution.dt = r.setup.dt;
    interop::write_fe_history(out, rc.c.source, r.setup.layout.x_start, r.history.nodes,
                              resolution);
  });
}

/// `tbeam fem --dry-run`: the plan on stdout, readable, every note in order.
void print_plan(const fem::FemSetup& s) {
  const fem::BeamLayout& l = s.layout;
  std::cout << fmt::format(
      "beam: {:.6g} m, h = {:.6g} m, order {}, layers {:.6g} m (front {:.6g} m), coarse zone "
      "{:.6g} m (factor {})\n",
      l.length, l.h, l.element_order, l.absorb_length, fem::front_layer_length(l), l.coarse_length,
      l.coarse_factor);
  std::cout << fmt::format(
      "buffers: front {:.6g} m, rear {:.6g} m (the steady field at {:g} at their "
      "ends)\n",
      s.buffer_front, s.buffer_rear, s.buffer_level);
  std::cout << fmt::format(
      "time: dt = {:.6g} s, sampling from {:.6g} s to {:.6g} s every {:.6g} s; {:.0f} DOFs x "
      "{:.6g} steps, predicted {:.3g} s to the planned end{}\n",
      s.dt, s.t_sample, s.t_end, s.sample_dt, s.work.dofs, s.work.steps, s.work.predicted_seconds,
      s.work_capped ? " (brought within fem.work_limit)" : "");
  for (const auto& n : s.notes) std::cout << "  " << n << '\n';
}

}  // namespace

void announce_plan(const fem::FemSetup& s) {
  for (const auto& w : s.warnings) std::cerr << "tbeam: warning: " << w << '\n';
  // the note of fem.integrator = auto, if it chose
  const fem::PlanEntry* chose = s.log.find(fem::PlanEntryKind::note, keys::kFemIntegrator);
  std::cerr << fmt::format(
      "tbeam: FE plan: {}, {} beam{}, {:.0f} DOFs, ~{:.3g} steps to t = {:.4g} s, predicted "
      "~{:.1f} s of FE time{}\n",
      to_string(s.integrator),
      s.layout.shift_elements == 0 ? "fixed"
      : s.layout.coarse_length > 0 ? "graded moving"
                                   : "moving",
      s.layout.element_order > 1 ? fmt::format(" of order-{} elements", s.layout.element_order)
                                 : "",
      s.work.dofs, s.work.steps, s.t_end, s.work.predicted_seconds,
      chose ? " — " + chose->text : std::string());
}

bool progress_wanted() {
  const char* asked = std::getenv("TBEAM_PROGRESS");
  return asked ? std::string(asked) == "1" : std::getenv("CI") == nullptr;
}

int cmd_fem(const CaseArgs& a, const FemArgs& f) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_fem_outputs(a, f);
  const fem::FemOptions o = options_from_flags(rc, f);
  const fem::FemSetup s = blaming_x1(f, [&] { return verify::plan_fem(rc, o); });
  check_history_points(rc, o, s);
  announce_plan(s);  // before the run, not after it
  if (f.dry_run) {
    print_plan(s);
    return 0;
  }
  const fem::FemResult r = fem::run_moving_load(rc.c.model, rc.load, o, s,
                                                progress_wanted() ? &terminal_progress() : nullptr);
  CsvTable t({"x1", "Phi_re", "Phi_im", "Psi_re", "Psi_im", "M_re", "M_im", "V_re", "V_im"});
  for (const auto& p : r.points)
    t.add_row({p.x1, p.Phi.real(), p.Phi.imag(), p.Psi.real(), p.Psi.imag(), p.M.real(), p.M.imag(),
               p.V.real(), p.V.imag()});
  // Files first, the CSV (stdout by default) last: a failed write leaves no
  // result on stdout.
  if (!f.json.empty()) write_json(f.json, fem_json(r));
  if (!f.history.empty()) write_histories(o, r, f.history);
  if (!f.export_history.empty()) write_exported_history(rc, r, f.export_history);
  t.write(a.csv);
  const double v = r.setup.travel_speed;  // metres of travel; seconds for a load at rest
  const auto span = [v](double time) {
    return v > 0 ? fmt::format("{:.4g} m", v * time) : fmt::format("{:.4g} s", time);
  };
  const std::string stop = r.steady.on_evidence
                               ? fmt::format("stopped on evidence after {} of the planned {}",
                                             span(r.steady.window_start), span(r.setup.t_sample))
                               : fmt::format("the planned {} of travel", span(r.setup.t_sample));
  std::cerr << fmt::format("tbeam fem: {} DOFs, {} {} steps, {:.2f} s; {}\n", r.stats.dofs,
                           r.stats.steps, to_string(r.stats.integrator), r.stats.wall_seconds,
                           stop);
  return 0;
}

}  // namespace tbeam::cli
