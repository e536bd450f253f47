// cli/commands.cpp — analytic subcommands: response, stiffness, critical, resonance, summary.
#include "commands.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/verify/case_keys.hpp"

namespace tbeam::cli {

using analytic::cplx;

int cmd_keys(bool markdown) {
  std::cout << (markdown ? verify::case_keys_markdown() : verify::case_keys_text());
  return 0;
}

namespace {

const std::vector<std::string> kResponseColumns = {"x1",   "Phi_re", "Phi_im", "Psi_re", "Psi_im",
                                                   "M_re", "M_im",   "V_re",   "V_im"};

void add_response_row(CsvTable& t, const analytic::ResponsePoint& p) {
  t.add_row({p.x1, p.Phi.real(), p.Phi.imag(), p.Psi.real(), p.Psi.imag(), p.M.real(), p.M.imag(),
             p.V.real(), p.V.imag()});
}

// critical/resonance walk the dispersion branches at each point: ~135 µs a
// point measured (1e4 points in 1.35 s), so 5e4 points stay within ~7 s.
constexpr double kMaxDispersionPoints = 5e4;

void check_speeds(const Model& m, const std::vector<double>& v, const char* field) {
  for (double x : v)
    if (!(x >= 0.0 && x < m.limit_speed()))
      throw InputError(
          field, fmt::format("{} m/s is outside the allowed range [0, {}) (shear-wave/bar speed)",
                             x, m.limit_speed()));
}

}  // namespace

int cmd_response(const CaseArgs& a, const std::string& x1_range, const std::string& method) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_output_file(a.csv, "--csv");
  check_distinct_paths({{"--csv", a.csv}}, {{"CASE", a.case_path}});
  const auto x = parse_range(x1_range, "--x1");
  std::vector<analytic::ResponsePoint> pts;
  if (method == "wavenumber")
    pts = analytic::wavenumber_integral(rc.c.model, rc.load, x).points;
  else
    pts = analytic::MovingLoadSolution(rc.c.model, rc.load, rc.formulation).sample(x);
  CsvTable t(kResponseColumns);
  for (const auto& p : pts) add_response_row(t, p);
  t.write(a.csv);
  return 0;
}

int cmd_stiffness(const CaseArgs& a, const std::string& v_range, const std::string& part) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_output_file(a.csv, "--csv");
  check_distinct_paths({{"--csv", a.csv}}, {{"CASE", a.case_path}});
  const auto vs = parse_range(v_range, "--v");
  check_speeds(rc.c.model, vs, "--v");
  CsvTable t({"v", "K11_re", "K11_im", "K12_re", "K12_im", "K21_re", "K21_im", "K22_re", "K22_im",
              "det_re", "det_im"});
  int skipped = 0;
  for (double v : vs) {
    try {
      const auto K = analytic::stiffness(rc.c.model, v, rc.load.omega, rc.formulation);
      const analytic::Matrix2c& k = part == "plus" ? K.plus : part == "minus" ? K.minus : K.total;
      const cplx det = k.determinant();
      t.add_row({v, k(0, 0).real(), k(0, 0).imag(), k(0, 1).real(), k(0, 1).imag(), k(1, 0).real(),
                 k(1, 0).imag(), k(1, 1).real(), k(1, 1).imag(), det.real(), det.imag()});
    } catch (const NumericalError& e) {
      ++skipped;
      std::cerr << "tbeam: warning: row v = " << format_exact(v) << " skipped: " << e.what()
                << '\n';
    }
  }
  if (skipped == static_cast<int>(vs.size()))
    throw NumericalError(
        fmt::format("every one of the {} rows was skipped (K singular at each "
                    "v; see the warnings above): nothing written",
                    vs.size()));
  t.write(a.csv);
  if (skipped)
    std::cerr << "tbeam: warning: " << skipped << " of " << vs.size() << " rows skipped\n";
  return 0;
}

int cmd_critical(const CaseArgs& a, const std::string& omega_range) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_output_file(a.csv, "--csv");
  check_distinct_paths({{"--csv", a.csv}}, {{"CASE", a.case_path}});
  const auto ws = parse_range(omega_range, "--omega", kMaxDispersionPoints);
  for (double w : ws)
    if (!(w >= 0.0))
      throw InputError("--omega", fmt::format("{} rad/s is negative; allowed range [0, inf)", w));
  CsvTable t({"omega", "vcr"});
  const analytic::DispersionCurves curves(rc.c.model);
  for (double w : ws)
    for (const auto& p : curves.critical_velocities(w)) t.add_row({w, p.v});
  t.write(a.csv);
  return 0;
}

int cmd_resonance(const CaseArgs& a, const std::string& v_range, double omega_max) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  check_output_file(a.csv, "--csv");
  check_distinct_paths({{"--csv", a.csv}}, {{"CASE", a.case_path}});
  if (!(omega_max >= 0.0)) throw InputError("--omega-max", "allowed range [0, inf)");
  const auto vs = parse_range(v_range, "--v", kMaxDispersionPoints);
  check_speeds(rc.c.model, vs, "--v");
  CsvTable t({"v", "omega_r"});
  const analytic::DispersionCurves curves(rc.c.model);
  for (double v : vs)
    for (const auto& p : curves.resonant_frequencies(v, omega_max)) t.add_row({v, p.omega});
  t.write(a.csv);
  return 0;
}

namespace {

struct Peak {
  double value = 0.0, x1 = 0.0;
};
std::array<Peak, 4> peaks(const std::vector<analytic::ResponsePoint>& pts) {
  std::array<Peak, 4> pk;
  for (const auto& p : pts) {
    const double v[4] = {std::abs(p.Phi), std::abs(p.Psi), std::abs(p.M), std::abs(p.V)};
    for (int q = 0; q < 4; ++q)
      if (v[q] > pk[q].value) pk[q] = {v[q], p.x1};
  }
  return pk;
}

std::string c2s(cplx z) {
  return fmt::format("{:+.6e} {:+.6e}i", z.real(), z.imag());
}

}  // namespace

namespace {

/// The summary's independent check: closed form against the wavenumber
/// integral, within the integral's work budget ("not checked" past it).
std::string independent_check(const Model& m, const MovingLoad& L, const std::vector<double>& x,
                              const std::vector<analytic::ResponsePoint>& rcorr,
                              const std::vector<analytic::ResponsePoint>& rpap) {
  if (!(m.cd > 0.0))
    return "Independent check skipped: the wavenumber integral needs damping > 0.\n";
  analytic::WavenumberIntegralResult wi;
  try {
    wi = analytic::wavenumber_integral(m, L, x);
  } catch (const NumericalError& e) {  // NotChecked (budget) or a quadrature that failed
    return fmt::format("Independent check: NOT CHECKED — {}\n", e.what());
  }
  // max |closed form − integral| / max |integral|, per quantity
  const auto wref = compare::from_points(wi.points);
  const auto errs_c = compare::errors(compare::from_points(rcorr), wref, 0.0);
  const auto errs_p = compare::errors(compare::from_points(rpap), wref, 0.0);
  std::array<double, 4> ec{}, ep{};
  for (int k = 0; k < 4; ++k) ec[k] = errs_c.q[k].rel_max, ep[k] = errs_p.q[k].rel_max;
  std::string out = fmt::format(
      "Independent check: wavenumber integral of eqs (5)-(6), no roots, no K ({} evaluations)\n",
      wi.evaluations);
  out +=
      fmt::format("  max |closed form - integral| / max |integral|   {:>12} {:>12} {:>12} {:>12}\n",
                  "Phi", "Psi", "M", "V");
  auto cell = [](double e) { return std::isfinite(e) ? fmt::format("{:.2e}", e) : "-"; };
  out +=
      fmt::format("  corrected                                       {:>12} {:>12} {:>12} {:>12}\n",
                  cell(ec[0]), cell(ec[1]), cell(ec[2]), cell(ec[3]));
  out +=
      fmt::format("  paper (as printed)                              {:>12} {:>12} {:>12} {:>12}\n",
                  cell(ep[0]), cell(ep[1]), cell(ep[2]), cell(ep[3]));
  // NaN-aware: a zero response (no load) or a non-finite value decides nothing.
  double wc = 0, wp = 0;
  bool judged = true;
  for (int k = 0; k < 4; ++k) {
    judged = judged && std::isfinite(ec[k]) && std::isfinite(ep[k]);
    wc = std::max(wc, ec[k]);
    wp = std::max(wp, ep[k]);
  }
  if (!judged)
    out +=
        "  => cannot tell the formulations apart: a relative error is undefined here (zero "
        "response, i.e. no load, or a non-finite value)\n";
  else if (wc < wp)
    out += "  => the independent method supports the corrected formulation\n";
  else if (wp < wc)
    out += "  => the independent method supports the paper formulation\n";
  else
    out += "  => the two formulations agree here\n";
  return out;
}

}  // namespace

namespace {

/// Text accumulated for printing at the end (a numerical error part-way
/// leaves no partial summary on stdout).
struct Text {
  std::string out;
  template <class... A>
  void operator()(fmt::format_string<A...> f, A&&... args) {
    fmt::format_to(std::back_inserter(out), f, std::forward<A>(args)...);
  }
};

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
      analytic::to_string(rc.formulation));
}

/// Two decimals, as a table shows speeds, unless that would show a small
/// nonzero value as 0.00 (a track of 1e-300 kg/m has a critical speed of
/// 1e-3 m/s) or a huge one in 150 digits: those in 4 significant digits.
std::string two_decimals(double x) {
  const bool plain = x == 0 || (std::abs(x) >= 0.01 && std::abs(x) < 1e7);
  return plain ? fmt::format("{:.2f}", x) : fmt::format("{:.4g}", x);
}

void say_characteristic(Text& say, const Model& m, const MovingLoad& L) {
  Model undamped = m;
  undamped.cd = 0.0;
  say("Undamped characteristic speeds and frequencies\n");
  say("  shear-wave speed sqrt((k'AG-N)/m) = {} m/s, bar speed sqrt(EI/J) = {} m/s\n",
      two_decimals(m.shear_wave_speed()), two_decimals(m.bar_speed()));
  say("  sqrt(k_s/m) = {} rad/s (v = 0 resonance)\n", two_decimals(m.omega0()));
  auto list = [](const std::vector<analytic::CriticalPoint>& pts, bool v) {
    std::string s;
    for (const auto& p : pts) s += (s.empty() ? "" : ", ") + two_decimals(v ? p.v : p.omega);
    return s.empty() ? std::string("none") : s;
  };
  say("  critical velocity, constant load (omega = 0): {} m/s\n",
      list(analytic::critical_velocities(undamped, 0.0), true));
  say("  critical velocities at omega = {:.2f} rad/s: {} m/s\n", L.omega,
      list(analytic::critical_velocities(undamped, L.omega), true));
  say("  resonant frequencies at v = {:.2f} m/s (< 1e4 rad/s): {} rad/s\n\n", L.v,
      list(analytic::resonant_frequencies(undamped, L.v, 1e4), false));
}

void say_roots_and_stiffness(Text& say, const analytic::MovingLoadSolution& corr,
                             const analytic::MovingLoadSolution& pap) {
  const auto& w = corr.wave_numbers();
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
    say("  {:<6} {:>32} {:>32}\n", names[i], c2s(corr.stiffness().total(i / 2, i % 2)),
        c2s(pap.stiffness().total(i / 2, i % 2)));
  say("  {:<6} {:>32} {:>32}\n\n", "det", c2s(corr.stiffness().det), c2s(pap.stiffness().det));
}

void say_peaks(Text& say, const Model& m, const MovingLoad& L, const std::vector<double>& x,
               const std::vector<analytic::ResponsePoint>& rcorr,
               const std::vector<analytic::ResponsePoint>& rpap) {
  const auto pc = peaks(rcorr), pp = peaks(rpap);
  say("Response peaks on x1 in [{}, {}] m\n", x.front(), x.back());
  say("  {:<10} {:>14} {:>10} {:>14} {:>10} {:>16}\n", "", "corrected", "at x1 [m]", "paper",
      "at x1 [m]", "paper/corrected");
  const char* q[4] = {"|Phi| [m]", "|Psi| [-]", "|M| [N m]", "|V| [N]"};
  for (int i = 0; i < 4; ++i)
    say("  {:<10} {:>14.6e} {:>10.3f} {:>14.6e} {:>10.3f} {:>16}\n", q[i], pc[i].value, pc[i].x1,
        pp[i].value, pp[i].x1,
        pc[i].value > 0 ? fmt::format("{:.6f}", pp[i].value / pc[i].value) : "-");
  const double factor = 1.0 - m.m * L.v * L.v / (m.kAG() - m.N);
  say("  (for a transverse load the printed K scales the response by 1 - m v^2/(k'AG - N) = "
      "{:.6f}; docs/theory.md, load jump conditions)\n\n",
      factor);
}

/// The response CSVs and the paper's figures in `out_dir`; the files written.
std::vector<std::string> write_summary_files(const ResolvedCase& rc, const std::string& out_dir,
                                             const std::vector<analytic::ResponsePoint>& rcorr,
                                             const std::vector<analytic::ResponsePoint>& rpap) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> files;
  for (const auto& [pts, name] :
       {std::pair{&rcorr, "response_corrected.csv"}, std::pair{&rpap, "response_paper.csv"}}) {
    CsvTable t(kResponseColumns);
    for (const auto& p : *pts) add_response_row(t, p);
    const std::string path = out_dir + "/" + name;
    t.write(path);
    files.push_back(path);
  }
  const auto figs = write_paper_figures(rc, out_dir, true);
  files.insert(files.end(), figs.begin(), figs.end());
  return files;
}

}  // namespace

int cmd_summary(const CaseArgs& a, const std::string& out_dir, const std::string& x1_range) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (!out_dir.empty()) check_output_dir(out_dir, "--out");
  auto outputs = files_in("--out", out_dir, paper_figure_files());
  for (const auto& f : files_in("--out", out_dir, {"response_corrected.csv", "response_paper.csv"}))
    outputs.push_back(f);
  check_distinct_paths(outputs, {{"CASE", a.case_path}});
  const Model& m = rc.c.model;
  const MovingLoad& L = rc.load;
  const auto x = parse_range(x1_range, "--x1");
  Text say;
  say_case(say, rc);
  say_characteristic(say, m, L);
  const analytic::MovingLoadSolution corr(m, L, analytic::Formulation::corrected);
  const analytic::MovingLoadSolution pap(m, L, analytic::Formulation::paper);
  say_roots_and_stiffness(say, corr, pap);
  const auto rcorr = corr.sample(x), rpap = pap.sample(x);
  say_peaks(say, m, L, x, rcorr, rpap);
  say("{}", independent_check(m, L, x, rcorr, rpap));
  if (!out_dir.empty()) {
    const auto files = write_summary_files(rc, out_dir, rcorr, rpap);
    say("\nWrote {} files to {}/ (response CSVs, the paper's Figs 5-12 as CSV and PNG)\n",
        files.size(), out_dir);
  }
  std::cout << say.out;
  return 0;
}

}  // namespace tbeam::cli
