// cli/commands_summary.cpp — `tbeam summary`: verify::summarize's findings as
// text (and with --out the response CSVs and the paper's figures).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/verify/figures.hpp"
#include "tbeam/verify/summary.hpp"

namespace tbeam::cli {
namespace {

using analytic::cplx;
using verify::IndependentCheck;
using verify::Summary;

/// Text accumulated for printing at the end (a numerical error part-way
/// leaves no partial summary on stdout).
struct Text {
  std::string out;
  template <class... A>
  void operator()(fmt::format_string<A...> f, A&&... args) {
    fmt::format_to(std::back_inserter(out), f, std::forward<A>(args)...);
  }
};

std::string c2s(cplx z) {
  return fmt::format("{:+.6e} {:+.6e}i", z.real(), z.imag());
}

/// Two decimals, as a table shows speeds, unless that would show a small
/// nonzero value as 0.00 (a track of 1e-300 kg/m has a critical speed of
/// 1e-3 m/s) or a huge one in 150 digits: those in 4 significant digits.
std::string two_decimals(double x) {
  const bool plain = x == 0 || (std::abs(x) >= 0.01 && std::abs(x) < 1e7);
  return plain ? fmt::format("{:.2f}", x) : fmt::format("{:.4g}", x);
}

void say_case(Text& say, const ResolvedCase& rc) {
  const Model& m = rc.c.model;
  const MovingLoad& L = rc.load;
  say("tbeam {} — case '{}' ({})\n", TBEAM_VERSION, rc.c.name, rc.c.source);
  if (!rc.c.description.empty()) say("  {}\n", rc.c.description);
  say("\nBeam        E = {:.6g} Pa, G = {:.6g} Pa, A = {:.6g} m², I = {:.6g} m⁴, k' = {:.4g}\n",
      m.E, m.G, m.A, m.I, m.kappa);
  say("            m = {:.6g} kg/m, J = {:.6g} kg m, N = {:.6g} N (compression > 0)\n", m.m, m.J,
      m.N);
  say("Foundation  k_s = {:.6g} N/m², c_d = {:.6g} N s/m² (xi = {:.4g})\n", m.ks, m.cd, m.xi());
  say("Load        F0 = {:.6g} N, M0 = {:.6g} N m, v = {:.6g} m/s, omega = {:.6g} rad/s", L.F0,
      L.M0, L.v, L.omega);
  if (std::isfinite(rc.omega_r)) say(" (= {:.4g} omega_r)", L.omega / rc.omega_r);
  say("\nFormulation {} (default corrected; 'paper' = eqs 21-22 as printed)\n\n",
      to_string(rc.formulation));
}

void say_characteristic(Text& say, const verify::Characteristic& u, const MovingLoad& L) {
  say("Undamped characteristic speeds and frequencies\n");
  say("  shear-wave speed sqrt((k'AG-N)/m) = {} m/s, bar speed sqrt(EI/J) = {} m/s\n",
      two_decimals(u.shear_wave_speed), two_decimals(u.bar_speed));
  say("  sqrt(k_s/m) = {} rad/s (v = 0 resonance)\n", two_decimals(u.omega0));
  auto list = [](const std::vector<analytic::CriticalPoint>& pts, bool v) {
    std::string s;
    for (const auto& p : pts) s += (s.empty() ? "" : ", ") + two_decimals(v ? p.v : p.omega);
    return s.empty() ? std::string("none") : s;
  };
  say("  critical velocity, constant load (omega = 0): {} m/s\n", list(u.critical_static, true));
  say("  critical velocities at omega = {:.2f} rad/s: {} m/s\n", L.omega,
      list(u.critical_at_omega, true));
  static_assert(verify::kSummaryOmegaMax == 1e4, "the line below names the bound");
  say("  resonant frequencies at v = {:.2f} m/s (< 1e4 rad/s): {} rad/s\n\n", L.v,
      list(u.resonant, false));
}

void say_roots_and_stiffness(Text& say, const Summary& s) {
  const auto& w = s.waves;
  say("Wave numbers (eq 13) [1/m]{}\n",
      w.limiting_absorption
          ? fmt::format(" ({} placed by limiting absorption)", w.limiting_absorption)
          : "");
  say("  rear  (x1 <= 0)  p1 = {}   p3 = {}\n", c2s(w.p1), c2s(w.p3));
  say("  front (x1 >= 0)  p2 = {}   p4 = {}\n\n", c2s(w.p2), c2s(w.p4));
  say("Dynamic stiffness K = K+ + K- (eq 23)\n");
  say("  {:<6} {:>32} {:>32}\n", "", "corrected", "paper (as printed)");
  const char* names[4] = {"K11", "K12", "K21", "K22"};
  for (int i = 0; i < 4; ++i)
    say("  {:<6} {:>32} {:>32}\n", names[i], c2s(s.K_corrected.total(i / 2, i % 2)),
        c2s(s.K_paper.total(i / 2, i % 2)));
  say("  {:<6} {:>32} {:>32}\n\n", "det", c2s(s.K_corrected.det), c2s(s.K_paper.det));
}

void say_peaks(Text& say, const Summary& s) {
  const auto &pc = s.peaks_corrected, &pp = s.peaks_paper;
  say("Response peaks on x1 in [{}, {}] m\n", s.x1.front(), s.x1.back());
  say("  {:<10} {:>14} {:>10} {:>14} {:>10} {:>16}\n", "", "corrected", "at x1 [m]", "paper",
      "at x1 [m]", "paper/corrected");
  const char* q[4] = {"|Phi| [m]", "|Psi| [-]", "|M| [N m]", "|V| [N]"};
  for (int i = 0; i < 4; ++i)
    say("  {:<10} {:>14.6e} {:>10.3f} {:>14.6e} {:>10.3f} {:>16}\n", q[i], pc[i].value, pc[i].x1,
        pp[i].value, pp[i].x1,
        pc[i].value > 0 ? fmt::format("{:.6f}", pp[i].value / pc[i].value) : "-");
  say("  (for a transverse load the printed K scales the response by 1 - m v^2/(k'AG - N) = "
      "{:.6f}; docs/theory.md, load jump conditions)\n\n",
      s.printed_k_factor);
}

/// A train's loads and its amplification: each quantity's peak under the
/// train over the single reference load's, on the same window.
void say_train(Text& say, const Summary& s) {
  if (s.train.single()) return;
  say("Train of {} loads (docs/theory.md, load trains): offset [m], scale, phase [rad]\n",
      s.train.loads.size());
  for (const auto& l : s.train.loads)
    say("  {:>10.4f} {:>8.4f} {:>9.4f}{}\n", l.offset, l.scale, l.phase,
        l.offset < s.x1.front() || l.offset > s.x1.back() ? "   (outside the window: see --x1)"
                                                          : "");
  say("  {:<10} {:>14} {:>10} {:>14} {:>10} {:>14}\n", "corrected", "train peak", "at x1 [m]",
      "single load", "at x1 [m]", "amplification");
  const char* q[4] = {"|Phi| [m]", "|Psi| [-]", "|M| [N m]", "|V| [N]"};
  const auto &pt = s.peaks_corrected, &p1 = s.peaks_single;
  for (int i = 0; i < 4; ++i)
    say("  {:<10} {:>14.6e} {:>10.3f} {:>14.6e} {:>10.3f} {:>14}\n", q[i], pt[i].value, pt[i].x1,
        p1[i].value, p1[i].x1,
        p1[i].value > 0 ? fmt::format("{:.6f}", pt[i].value / p1[i].value) : "-");
  say("\n");
}

const char* supports_text(verify::Supports s) {
  switch (s) {
    case verify::Supports::undecided:
      return "  => cannot tell the formulations apart: a relative error is undefined here (zero "
             "response, i.e. no load, or a non-finite value)\n";
    case verify::Supports::corrected:
      return "  => the independent method supports the corrected formulation\n";
    case verify::Supports::paper:
      return "  => the independent method supports the paper formulation\n";
    case verify::Supports::both:
      break;
  }
  return "  => the two formulations agree here\n";
}

void say_independent_check(Text& say, const IndependentCheck& c) {
  if (c.outcome == IndependentCheck::Outcome::undamped) {
    say("Independent check skipped: the wavenumber integral needs damping > 0.\n");
    return;
  }
  if (c.outcome == IndependentCheck::Outcome::not_checked) {
    say("Independent check: NOT CHECKED — {}\n", c.reason);
    return;
  }
  say("Independent check: wavenumber integral of eqs (5)-(6), no roots, no K ({} evaluations)\n",
      c.evaluations);
  say("  max |closed form - integral| / max |integral|   {:>12} {:>12} {:>12} {:>12}\n", "Phi",
      "Psi", "M", "V");
  auto cell = [](double e) { return std::isfinite(e) ? fmt::format("{:.2e}", e) : "-"; };
  const auto &ec = c.corrected, &ep = c.paper;
  say("  corrected                                       {:>12} {:>12} {:>12} {:>12}\n",
      cell(ec[0]), cell(ec[1]), cell(ec[2]), cell(ec[3]));
  say("  paper (as printed)                              {:>12} {:>12} {:>12} {:>12}\n",
      cell(ep[0]), cell(ep[1]), cell(ep[2]), cell(ep[3]));
  say("{}", supports_text(c.supports));
}

/// The response CSVs and the paper's figures in `out_dir`; the files written.
std::vector<std::string> write_summary_files(const ResolvedCase& rc, const Summary& s,
                                             const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> files;
  for (const auto& [pts, name] : {std::pair{&s.corrected, "response_corrected.csv"},
                                  std::pair{&s.paper, "response_paper.csv"}}) {
    files.push_back(out_dir + "/" + name);
    verify::response_table(*pts).write(files.back());
  }
  if (!rc.train.single()) return files;  // the paper's figures are of its single load
  const auto figs = write_figures(rc, out_dir, true);
  files.insert(files.end(), figs.begin(), figs.end());
  return files;
}

}  // namespace

ExitCode cmd_summary(const CaseArgs& a, const std::string& out_dir, const std::string& x1_range) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  auto outputs = files_in("--out", out_dir, verify::paper_figure_files());
  for (const auto& f : files_in("--out", out_dir, {"response_corrected.csv", "response_paper.csv"}))
    outputs.push_back(f);
  check_distinct_paths(outputs, {{"CASE", a.case_path}});
  const auto x = parse_range(x1_range, "--x1");
  const Summary s = verify::summarize(rc, x);
  Text say;
  say_case(say, rc);
  say_characteristic(say, s.undamped, rc.load);
  say_roots_and_stiffness(say, s);
  say_peaks(say, s);
  say_train(say, s);
  say_independent_check(say, s.check);
  if (!out_dir.empty()) {
    const auto files = write_summary_files(rc, s, out_dir);
    say("\nWrote {} files to {}/ ({})\n", files.size(), out_dir,
        rc.train.single() ? "response CSVs, the paper's Figs 5-12 as CSV and PNG"
                          : "the train's response CSVs; the paper's figures are of one load");
  }
  std::cout << say.out;
  return ExitCode::ok;
}

}  // namespace tbeam::cli
