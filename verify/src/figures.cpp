// The data of the paper's Figs 5–12 (figures.hpp).
#include "tbeam/verify/figures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/verify/plots.hpp"

namespace tbeam::verify {
namespace {

const std::vector<double> kRatios = {0.0, 0.5, 1.0, 1.5, 2.5, 4.0};  ///< ω/ω_r of Figs 9–12

std::vector<double> logspace(double a, double b, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(a * std::pow(b / a, static_cast<double>(i) / (n - 1)));
  return out;
}

Model with_ks(Model m, double ks) {
  m.ks = ks;
  return m;
}

/// Fig 5: critical velocity at several ω against k_s.
CsvTable fig5_critical(const Model& undamped) {
  CsvTable t({"ks", "omega", "vcr"});
  for (double ks : logspace(5e6, 1e9, 61)) {
    const analytic::DispersionCurves curves(with_ks(undamped, ks));
    for (double w : {0.0, 200.0, 400.0, 800.0, 1600.0})
      for (const auto& p : curves.critical_velocities(w)) t.add_row({ks, w, p.v});
  }
  return t;
}

/// Fig 5: resonant frequency at several v against k_s.
CsvTable fig5_resonance(const Model& undamped) {
  CsvTable t({"ks", "v", "omega_r"});
  for (double ks : logspace(5e6, 1e9, 61)) {
    const analytic::DispersionCurves curves(with_ks(undamped, ks));
    for (double v : {0.0, 100.0, 200.0, 300.0, 400.0})
      for (const auto& p : curves.resonant_frequencies(v, 1e4)) t.add_row({ks, v, p.omega});
  }
  return t;
}

/// Fig 6: critical velocity against resonant frequency for several k_s.
CsvTable fig6(const Model& undamped) {
  CsvTable t({"ks", "omega", "vcr"});
  for (double ks : {5e6, 1e7, 1.6e7, 2e7, 5e7, 1e8}) {
    const analytic::DispersionCurves curves(with_ks(undamped, ks));
    for (double w : parse_range("0:3000:5", "omega"))
      for (const auto& p : curves.critical_velocities(w)) t.add_row({ks, w, p.v});
  }
  return t;
}

/// Figs 7–8: K(v) at one ω for several damping ratios, one formulation.
CsvTable fig7_8(const Model& model, int fig, double omega, Formulation f,
                const OnSkippedPoint& on_skipped) {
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
        if (on_skipped) on_skipped({fig, e.what()});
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
    const analytic::MovingLoadSolution s(rc.c.model, L, Formulation::corrected);
    for (double xi : x) {
      const auto sf = s.shape_functions(xi);
      t.add_row({r, xi, sf.phi1.real(), sf.phi1.imag(), sf.phi2.real(), sf.phi2.imag(),
                 sf.psi1.real(), sf.psi1.imag(), sf.psi2.real(), sf.psi2.imag()});
    }
  }
  return t;
}

/// Figs 10–12: responses at the case's v and damping, ω/ω_r = 0 … 4, one formulation.
CsvTable fig10_12(const ResolvedCase& rc, const std::vector<double>& x, Formulation f) {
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

/// The PNGs by plots/paper_figures.py; "" when rendered, else the command run.
std::string render_figures(const ResolvedCase& rc, const std::string& dir) {
  std::string cmd;
  const bool ok =
      run_plot_script(paper_figures_script(),
                      {dir, "--omega-r", format_exact(rc.omega_r), "--v", format_exact(rc.load.v),
                       "--xi", format_exact(rc.c.model.xi()), "--ks", format_exact(rc.c.model.ks)},
                      &cmd);
  return ok ? "" : cmd;
}

}  // namespace

std::vector<PaperFigure> paper_figures(const ResolvedCase& rc) {
  require_single_load(rc, "the paper's figures");
  if (!std::isfinite(rc.omega_r))
    throw InputError(keys::kLoadV,
                     fmt::format("Figs 9-12 need a resonant frequency at v = {} m/s", rc.load.v));
  Model undamped = rc.c.model;
  undamped.cd = 0.0;
  std::vector<PaperFigure> figs = {
      {"fig5_critical_vs_ks.csv", [undamped](const auto&) { return fig5_critical(undamped); }},
      {"fig5_resonance_vs_ks.csv", [undamped](const auto&) { return fig5_resonance(undamped); }},
      {"fig6_vcr_vs_omega.csv", [undamped](const auto&) { return fig6(undamped); }}};
  for (const auto& [fig, omega] : {std::pair{7, 0.0}, std::pair{8, 400.0}})
    for (auto f : {Formulation::corrected, Formulation::paper})
      figs.push_back({fmt::format("fig{}_stiffness_{}.csv", fig, to_string(f)),
                      [m = rc.c.model, fig = fig, omega = omega, f](const OnSkippedPoint& skip) {
                        return fig7_8(m, fig, omega, f, skip);
                      }});
  const std::vector<double> x = parse_range("-10:10:0.02", "x1");
  figs.push_back({"fig9_shape_functions.csv", [rc, x](const auto&) { return fig9(rc, x); }});
  for (auto f : {Formulation::corrected, Formulation::paper})
    figs.push_back({fmt::format("fig10_12_response_{}.csv", to_string(f)),
                    [rc, x, f](const auto&) { return fig10_12(rc, x, f); }});
  return figs;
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

WrittenFigures write_paper_figures(const ResolvedCase& rc, const std::string& dir, bool plots,
                                   const OnSkippedPoint& on_skipped) {
  const auto figs = paper_figures(rc);  // refusals before anything is written
  std::filesystem::create_directories(dir);
  WrittenFigures out;
  for (const auto& f : figs) {
    const CsvTable t = f.table(on_skipped);
    out.files.push_back(dir + "/" + f.file);
    t.write(out.files.back());
  }
  if (plots) {
    out.not_rendered = render_figures(rc, dir);
    if (out.not_rendered.empty())
      for (int fig = 5; fig <= 12; ++fig)
        out.files.push_back(fmt::format("{}/fig{}.png", dir, fig));
  }
  return out;
}

}  // namespace tbeam::verify
