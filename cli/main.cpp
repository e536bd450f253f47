// tbeam — command-line driver. See README.md for the subcommands.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"

namespace {

void add_case_args(CLI::App* sub, tbeam::cli::CaseArgs& a, bool csv = true) {
  sub->add_option("CASE", a.case_path, "case file (TOML), e.g. cases/uic60_paper.toml")->required();
  sub->add_option("--set", a.sets, "override a case value, SECTION.KEY=VALUE (repeatable)")
      ->type_name("SECTION.KEY=VALUE");
  if (csv)
    sub->add_option("--csv", a.csv, "CSV output file, '-' for stdout")->capture_default_str();
}

constexpr const char* kExitCodes =
    "Exit codes: 0 ok (verify: every quantity passed), 1 verify: the gate failed, 2 bad input\n"
    "(the message names the key or flag and its allowed range; nothing is written), 3 numerical\n"
    "trouble or cannot judge (singular K, an FE run that failed or is not finite, a check over\n"
    "its budget), 4 I/O failure (the message names the path) or an internal error.";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "tbeam — infinite Timoshenko beam on a viscoelastic foundation under a harmonic moving "
      "load:\n"
      "closed-form dynamic stiffness (corrected and as printed), critical speeds, and checks."};
  app.set_version_flag("--version", std::string("tbeam ") + TBEAM_VERSION);
  app.require_subcommand(1);
  app.footer(kExitCodes);
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported with
  // the path, instead of killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);

  tbeam::cli::CaseArgs a;
  std::string x1 = "-20:20:0.1", vrange = "0:1000:5", wrange = "0:1000:10", out_dir,
              method = "closed", part = "total";
  double omega_max = 1e4;
  bool no_plots = false;

  auto* summary = app.add_subcommand(
      "summary",
      "readable summary of a case: K, critical speeds, response peaks, independent check");
  add_case_args(summary, a, false);
  summary->add_option("--out", out_dir,
                      "also write response CSVs and the paper's Figs 5-12 (CSV + PNG) here");
  summary->add_option("--x1", x1, "x1 window FROM:TO:STEP [m] for the response peaks")
      ->capture_default_str();

  auto* response = app.add_subcommand(
      "response", "moving-frame response: x1,Phi_re,Phi_im,Psi_re,Psi_im,M_re,M_im,V_re,V_im");
  add_case_args(response, a);
  response->add_option("--x1", x1, "FROM:TO:STEP [m]")->capture_default_str();
  response
      ->add_option(
          "--method", method,
          "closed (closed form, eq 26) or wavenumber (independent inverse-Fourier integral)")
      ->check(CLI::IsMember({"closed", "wavenumber"}))
      ->capture_default_str();

  auto* stiffness = app.add_subcommand(
      "stiffness", "K(v) at the case's omega: v,K11_re,...,K22_im,det_re,det_im (eq 23)");
  add_case_args(stiffness, a);
  stiffness->add_option("--v", vrange, "FROM:TO:STEP [m/s]")->capture_default_str();
  stiffness
      ->add_option("--part", part,
                   "total (K, eq 23), plus (front half-beam K+, eq 21) or minus (rear K-, eq 22)")
      ->check(CLI::IsMember({"total", "plus", "minus"}))
      ->capture_default_str();

  auto* critical =
      app.add_subcommand("critical", "critical velocities of the undamped system: rows omega,vcr");
  add_case_args(critical, a);
  critical->add_option("--omega", wrange, "FROM:TO:STEP [rad/s]")->capture_default_str();

  auto* resonance = app.add_subcommand(
      "resonance", "resonant frequencies of the undamped system: rows v,omega_r");
  add_case_args(resonance, a);
  resonance->add_option("--v", vrange, "FROM:TO:STEP [m/s]")->capture_default_str();
  resonance->add_option("--omega-max", omega_max, "largest frequency reported [rad/s]")
      ->capture_default_str();

  std::string fem_x1, json_path, history_path, history_x, history_x1;
  auto* femc = app.add_subcommand(
      "fem",
      "fixed-frame FE run (IDA+KLU or Newmark): moving-frame steady state, columns as `response`");
  add_case_args(femc, a);
  femc->add_option(
      "--x1", fem_x1,
      "FROM:TO:STEP window [m] (default: the case's fem.x1_min/x1_max/dx1, else -20:20:0.1)");
  femc->add_option("--json", json_path, "run statistics and the resolved layout as JSON");
  femc->add_option("--history", history_path,
                   "time histories of w at --history-x / --history-x1 points (CSV)");
  femc->add_option("--history-x", history_x,
                   "fixed points x [m], comma-separated values or FROM:TO:STEP");
  femc->add_option("--history-x1", history_x1,
                   "moving-frame points x1 [m], comma-separated values or FROM:TO:STEP");

  std::string export_path;
  femc->add_option("--export-history", export_path,
                   "write nodal (t, x, w, theta) over the sampling window in the format `verify "
                   "--fe-results` reads");

  std::string fe_results;
  auto* verify = app.add_subcommand(
      "verify",
      "FE model (ours, or another code's results) against the closed form: table, gate, report");
  add_case_args(verify, a, false);
  verify->add_option("--json", json_path,
                     "results as JSON ({\"pass\", \"quantities\": {...}, \"fem\": {...}})");
  verify->add_option("--out", out_dir, "write a report (Markdown, CSV, PNG) into this directory");
  verify->add_option("--fe-results", fe_results,
                     "another FE code's time history (CSV t,x,w[,theta]; docs/verification.md)");

  std::string h_list, rtol_list, dt_list, emit_dir, param = "h";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto* converge =
      app.add_subcommand("converge", "convergence study: errors, observed orders, Richardson, GCI");
  add_case_args(converge, a);
  converge->add_option("--h", h_list, "element sizes [m], comma-separated (or FROM:TO:STEP)");
  converge->add_option("--rtol", rtol_list, "IDA relative tolerances, comma-separated");
  converge->add_option("--dt", dt_list, "Newmark time steps [s], comma-separated");
  converge->add_option("--jobs", jobs, "runs in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  converge->add_option("--emit", emit_dir,
                       "do not run: write one case file per run and jobs.txt here");
  converge->add_option("--json", json_path, "study as JSON");
  converge->add_option("--out", out_dir, "write convergence.csv/json and a log-log plot here");

  std::string collect_dir;
  auto* collect =
      app.add_subcommand("collect", "convergence study from the run_*.json files of emitted jobs");
  collect->add_option("DIR", collect_dir, "directory given to converge --emit")->required();
  collect->add_option("--param", param, "h, rtol or dt")
      ->check(CLI::IsMember({"h", "rtol", "dt"}))
      ->capture_default_str();
  collect->add_option("--json", json_path, "study as JSON");
  collect->add_option("--out", out_dir, "write convergence.csv/json and a log-log plot here");

  auto* figures = app.add_subcommand("figures", "the paper's Figs 5-12 as CSV + PNG");
  figures->add_option("CASE", a.case_path,
                      "case with the rail data (default: the bundled cases/uic60_paper.toml, "
                      "built in)");
  figures->add_option("--set", a.sets, "override a case value, SECTION.KEY=VALUE (repeatable)");
  figures->add_option("--out", out_dir, "output directory")->required();
  figures->add_flag("--no-plots", no_plots, "write the CSV files only");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  auto dispatch = [&]() -> int {
    if (*summary) return tbeam::cli::cmd_summary(a, out_dir, x1);
    if (*response) return tbeam::cli::cmd_response(a, x1, method);
    if (*stiffness) return tbeam::cli::cmd_stiffness(a, vrange, part);
    if (*critical) return tbeam::cli::cmd_critical(a, wrange);
    if (*resonance) return tbeam::cli::cmd_resonance(a, vrange, omega_max);
    if (*femc)
      return tbeam::cli::cmd_fem(a, fem_x1, json_path, history_path, history_x, history_x1,
                                 export_path);
    if (*verify) return tbeam::cli::cmd_verify(a, json_path, out_dir, fe_results);
    if (*converge)
      return tbeam::cli::cmd_converge(a, h_list, rtol_list, dt_list, jobs, emit_dir, json_path,
                                      out_dir);
    if (*collect) return tbeam::cli::cmd_collect(collect_dir, param, json_path, out_dir);
    if (*figures) return tbeam::cli::cmd_figures(a, out_dir, !no_plots);
    return 2;
  };
  try {
    const int code = dispatch();
    tbeam::finish_stdout();
    return code;
  } catch (const tbeam::InputError& e) {
    std::cerr << "tbeam: error: " << e.what() << '\n';
    return 2;
  } catch (const tbeam::NumericalError& e) {
    std::cerr << "tbeam: numerical error: " << e.what() << '\n';
    return 3;
  } catch (const tbeam::IoError& e) {
    std::cerr << "tbeam: I/O error: " << e.what() << '\n';
    return 4;
  } catch (const std::bad_alloc&) {
    std::cerr << "tbeam: internal error: out of memory\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "tbeam: internal error: " << e.what() << '\n';
    return 4;
  }
}
