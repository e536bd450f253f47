// cli/figures.cpp — data for the paper's Figs 5–12, rendered by plots/paper_figures.py.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "builtin_case.hpp"
#include "commands.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/verify/plots.hpp"

namespace tbeam::cli {
namespace {

std::vector<double> logspace(double a, double b, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(a * std::pow(b / a, static_cast<double>(i) / (n - 1)));
  return out;
}

}  // namespace

namespace {

const std::vector<double> kRatios = {0.0, 0.5, 1.0, 1.5, 2.5, 4.0};  ///< ω/ω_r of Figs 9–12

/// Fig 5: critical velocity (several ω) and resonant frequency (several v) against k_s.
std::pair<CsvTable, CsvTable> fig5(const Model& undamped) {
  CsvTable vc({"ks", "omega", "vcr"}), wr({"ks", "v", "omega_r"});
  for (double ks : logspace(5e6, 1e9, 61)) {
    Model md = undamped;
    md.ks = ks;
    const analytic::DispersionCurves curves(md);
    for (double w : {0.0, 200.0, 400.0, 800.0, 1600.0})
      for (const auto& p : curves.critical_velocities(w)) vc.add_row({ks, w, p.v});
    for (double v : {0.0, 100.0, 200.0, 300.0, 400.0})
      for (const auto& p : curves.resonant_frequencies(v, 1e4)) wr.add_row({ks, v, p.omega});
  }
  return {std::move(vc), std::move(wr)};
}

/// Fig 6: critical velocity against resonant frequency for several k_s.
CsvTable fig6(const Model& undamped) {
  CsvTable t({"ks", "omega", "vcr"});
  for (double ks : {5e6, 1e7, 1.6e7, 2e7, 5e7, 1e8}) {
    Model md = undamped;
    md.ks = ks;
    const analytic::DispersionCurves curves(md);
    for (double w : parse_range("0:3000:5", "omega"))
      for (const auto& p : curves.critical_velocities(w)) t.add_row({ks, w, p.v});
  }
  return t;
}

/// Figs 7–8: K(v) at one ω for several damping ratios, one formulation.
CsvTable fig7_8(const Model& model, int fig, double omega, analytic::Formulation f) {
  CsvTable t({"xi", "v", "K11_re", "K11_im", "K12_re", "K12_im", "K21_re", "K21_im", "K22_re",
              "K22_im", "det_re", "det_im"});
  for (double xi : {0.0, 0.01, 0.1, 0.3, 0.8}) {
    Model md = model;
    md.cd = md.cd_for_xi(xi);
    for (double v : parse_range("0:1000:2", "v")) {
      if (!(v < md.limit_speed())) continue;
      try {
        const auto K = analytic::stiffness(md, v, omega, f);
        const auto& k = K.total;
        t.add_row({xi, v, k(0, 0).real(), k(0, 0).imag(), k(0, 1).real(), k(0, 1).imag(),
                   k(1, 0).real(), k(1, 0).imag(), k(1, 1).real(), k(1, 1).imag(), K.det.real(),
                   K.det.imag()});
      } catch (const NumericalError& e) {
        std::cerr << "tbeam: figure " << fig << ": point skipped: " << e.what() << '\n';
      }
    }
  }
  return t;
}

/// Fig 9: shape functions at the case's v and damping, ω/ω_r = 0 … 4.
CsvTable fig9(const ResolvedCase& rc, const std::vector<double>& x) {
  CsvTable t({"ratio", "x1", "phi1_re", "phi1_im", "phi2_re", "phi2_im", "psi1_re", "psi1_im",
              "psi2_re", "psi2_im"});
  for (double r : kRatios) {
    MovingLoad L = rc.load;
    L.omega = r * rc.omega_r;
    const analytic::MovingLoadSolution s(rc.c.model, L, analytic::Formulation::corrected);
    for (double xi : x) {
      const auto sf = s.shape_functions(xi);
      t.add_row({r, xi, sf.phi1.real(), sf.phi1.imag(), sf.phi2.real(), sf.phi2.imag(),
                 sf.psi1.real(), sf.psi1.imag(), sf.psi2.real(), sf.psi2.imag()});
    }
  }
  return t;
}

/// Figs 10–12: responses at the case's v and damping, ω/ω_r = 0 … 4, one formulation.
CsvTable fig10_12(const ResolvedCase& rc, const std::vector<double>& x, analytic::Formulation f) {
  CsvTable t(
      {"ratio", "x1", "Phi_re", "Phi_im", "Psi_re", "Psi_im", "M_re", "M_im", "V_re", "V_im"});
  for (double r : kRatios) {
    MovingLoad L = rc.load;
    L.omega = r * rc.omega_r;
    const analytic::MovingLoadSolution s(rc.c.model, L, f);
    for (const auto& p : s.sample(x))
      t.add_row({r, p.x1, p.Phi.real(), p.Phi.imag(), p.Psi.real(), p.Psi.imag(), p.M.real(),
                 p.M.imag(), p.V.real(), p.V.imag()});
  }
  return t;
}

/// The PNGs by plots/paper_figures.py; the files written, or a warning.
std::vector<std::string> render_figures(const ResolvedCase& rc, const std::string& out_dir) {
  std::string cmd;
  const bool ok = verify::run_plot_script(
      verify::paper_figures_script(),
      {out_dir, "--omega-r", format_exact(rc.omega_r), "--v", format_exact(rc.load.v), "--xi",
       format_exact(rc.c.model.xi()), "--ks", format_exact(rc.c.model.ks)},
      &cmd);
  if (!ok) {
    std::cerr << "tbeam: warning: PNG figures not rendered (python3 with matplotlib needed; ran: "
              << cmd << "); the CSV files are complete\n";
    return {};
  }
  std::vector<std::string> files;
  for (int fig = 5; fig <= 12; ++fig) files.push_back(fmt::format("{}/fig{}.png", out_dir, fig));
  return files;
}

}  // namespace

std::vector<std::string> write_paper_figures(const ResolvedCase& rc, const std::string& out_dir,
                                             bool plots) {
  // Checked before anything is written: Figs 9–12 are drawn at multiples of ω_r.
  if (!std::isfinite(rc.omega_r))
    throw InputError("load.v",
                     fmt::format("Figs 9-12 need a resonant frequency at v = {} m/s", rc.load.v));
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> files;
  auto write = [&](const CsvTable& t, const std::string& name) {
    files.push_back(out_dir + "/" + name);
    t.write(files.back());
  };
  Model undamped = rc.c.model;
  undamped.cd = 0.0;
  const auto [vc, wr] = fig5(undamped);
  write(vc, "fig5_critical_vs_ks.csv");
  write(wr, "fig5_resonance_vs_ks.csv");
  write(fig6(undamped), "fig6_vcr_vs_omega.csv");
  for (const auto& [fig, omega] : {std::pair{7, 0.0}, std::pair{8, 400.0}})
    for (auto f : {analytic::Formulation::corrected, analytic::Formulation::paper})
      write(fig7_8(rc.c.model, fig, omega, f),
            fmt::format("fig{}_stiffness_{}.csv", fig, analytic::to_string(f)));
  const std::vector<double> x = parse_range("-10:10:0.02", "x1");
  write(fig9(rc, x), "fig9_shape_functions.csv");
  for (auto f : {analytic::Formulation::corrected, analytic::Formulation::paper})
    write(fig10_12(rc, x, f), fmt::format("fig10_12_response_{}.csv", analytic::to_string(f)));
  if (plots)
    for (const auto& png : render_figures(rc, out_dir)) files.push_back(png);
  return files;
}

std::vector<std::string> paper_figure_files() {
  std::vector<std::string> names = {
      "fig5_critical_vs_ks.csv",      "fig5_resonance_vs_ks.csv", "fig6_vcr_vs_omega.csv",
      "fig7_stiffness_corrected.csv", "fig7_stiffness_paper.csv", "fig8_stiffness_corrected.csv",
      "fig8_stiffness_paper.csv",     "fig9_shape_functions.csv", "fig10_12_response_corrected.csv",
      "fig10_12_response_paper.csv"};
  for (int fig = 5; fig <= 12; ++fig) names.push_back(fmt::format("fig{}.png", fig));
  return names;
}

std::vector<std::pair<std::string, std::string>> files_in(const std::string& flag,
                                                          const std::string& dir,
                                                          const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  if (dir.empty()) return out;
  for (const auto& n : names) out.emplace_back(flag, dir + "/" + n);
  return out;
}

int cmd_figures(const CaseArgs& a, const std::string& out_dir, bool plots) {
  // Without CASE: the paper's rail as bundled (cases/uic60_paper.toml, built
  // into the binary), so the command does not depend on the working directory.
  const ResolvedCase rc = a.case_path.empty()
                              ? resolve_text(kBuiltinPaperCase, a.sets, "built-in uic60_paper")
                              : resolve(a.case_path, a.sets);
  check_output_dir(out_dir, "--out");
  check_distinct_paths(files_in("--out", out_dir, paper_figure_files()), {{"CASE", a.case_path}});
  const auto files = write_paper_figures(rc, out_dir, plots);
  for (const auto& f : files) std::cout << f << '\n';
  return 0;
}

}  // namespace tbeam::cli
