// tbeam — command-line driver: the subcommands and their flags, the exit codes.
// The commands themselves are in commands*.cpp and figures.cpp (docs: README);
// commands.hpp lists each one's call into the library.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <functional>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/sweep.hpp"

namespace {

using namespace tbeam::cli;

constexpr const char* kExitCodes =
    "Exit codes: 0 ok (verify: every quantity passed), 1 verify: the gate failed, 2 bad input\n"
    "(the message names the key or flag and its allowed range; nothing is written), 3 numerical\n"
    "trouble or cannot judge (singular K, an FE run that failed or is not finite, a check over\n"
    "its budget), 4 I/O failure (the message names the path) or an internal error.";

/// Every flag of every subcommand (a subcommand reads its own).
struct Args {
  CaseArgs c;
  std::string x1 = "-20:20:0.1", v = "0:1000:5", omega = "0:1000:10", out, json, fe_results,
              collect_dir;
  std::string method = to_string(tbeam::verify::ResponseMethod::closed),
              part = to_string(tbeam::verify::StiffnessPart::total),
              param = to_string(tbeam::verify::StudyParameter::h);
  double omega_max = 1e4;
  bool no_plots = false, markdown = false, no_section_forces = false;
  FemArgs fem;
  StudyArgs study;
  SweepArgs sweep;
  std::string point;
  std::string export_dir, export_name = "beam", junit;
};

/// A subcommand and what runs it.
using Commands = std::vector<std::pair<CLI::App*, std::function<ExitCode()>>>;

/// The allowed values of a flag that names one of an enum's (its name table).
template <class E, std::size_t N>
CLI::IsMember names_of(const tbeam::Choice<E> (&choices)[N]) {
  return CLI::IsMember(tbeam::choice_names(choices));
}

/// The exit code of a command that returns the process status itself.
ExitCode status(int code) {
  return static_cast<ExitCode>(code);
}

void add_case_args(CLI::App* sub, CaseArgs& a, bool csv = true) {
  sub->add_option("CASE", a.case_path, "case file (TOML), e.g. cases/uic60_paper.toml")->required();
  sub->add_option("--set", a.sets, "override a case value, SECTION.KEY=VALUE (repeatable)")
      ->type_name("SECTION.KEY=VALUE");
  if (csv)
    sub->add_option("--csv", a.csv, "CSV output file, '-' for stdout")->capture_default_str();
}

void add_closed_form_commands(CLI::App& app, Args& g, Commands& cmds) {
  auto* summary = app.add_subcommand(
      "summary",
      "readable summary of a case: K, critical speeds, response peaks, independent check");
  add_case_args(summary, g.c, false);
  summary->add_option("--out", g.out,
                      "also write response CSVs and the paper's Figs 5-12 (CSV + PNG) here");
  summary->add_option("--x1", g.x1, "x1 window FROM:TO:STEP [m] for the response peaks")
      ->capture_default_str();
  cmds.emplace_back(summary, [&g] { return cmd_summary(g.c, g.out, g.x1); });

  auto* response = app.add_subcommand(
      "response", "moving-frame response: x1,Phi_re,Phi_im,Psi_re,Psi_im,M_re,M_im,V_re,V_im");
  add_case_args(response, g.c);
  response->add_option("--x1", g.x1, "FROM:TO:STEP [m]")->capture_default_str();
  response
      ->add_option(
          "--method", g.method,
          "closed (closed form, eq 26) or wavenumber (independent inverse-Fourier integral)")
      ->check(names_of(tbeam::verify::kResponseMethods))
      ->capture_default_str();
  cmds.emplace_back(response, [&g] {
    return cmd_response(g.c, g.x1,
                        tbeam::choice_value(tbeam::verify::kResponseMethods, g.method, "--method"));
  });

  auto* stiffness = app.add_subcommand(
      "stiffness", "K(v) at the case's omega: v,K11_re,...,K22_im,det_re,det_im (eq 23)");
  add_case_args(stiffness, g.c);
  stiffness->add_option("--v", g.v, "FROM:TO:STEP [m/s]")->capture_default_str();
  stiffness
      ->add_option("--part", g.part,
                   "total (K, eq 23), plus (front half-beam K+, eq 21) or minus (rear K-, eq 22)")
      ->check(names_of(tbeam::verify::kStiffnessParts))
      ->capture_default_str();
  cmds.emplace_back(stiffness, [&g] {
    return cmd_stiffness(g.c, g.v,
                         tbeam::choice_value(tbeam::verify::kStiffnessParts, g.part, "--part"));
  });

  auto* critical =
      app.add_subcommand("critical", "critical velocities of the undamped system: rows omega,vcr");
  add_case_args(critical, g.c);
  critical->add_option("--omega", g.omega, "FROM:TO:STEP [rad/s]")->capture_default_str();
  cmds.emplace_back(critical, [&g] { return cmd_critical(g.c, g.omega); });

  auto* resonance = app.add_subcommand(
      "resonance", "resonant frequencies of the undamped system: rows v,omega_r");
  add_case_args(resonance, g.c);
  resonance->add_option("--v", g.v, "FROM:TO:STEP [m/s]")->capture_default_str();
  resonance->add_option("--omega-max", g.omega_max, "largest frequency reported [rad/s]")
      ->capture_default_str();
  cmds.emplace_back(resonance, [&g] { return cmd_resonance(g.c, g.v, g.omega_max); });
}

void add_fem_commands(CLI::App& app, Args& g, Commands& cmds) {
  auto* femc = app.add_subcommand(
      "fem",
      "fixed-frame FE run (IDA+KLU or Newmark): moving-frame steady state, columns as `response`");
  add_case_args(femc, g.c);
  femc->add_option(
      "--x1", g.fem.x1,
      "FROM:TO:STEP window [m] (default: the case's fem.x1_min/x1_max/dx1, else -20:20:0.1)");
  femc->add_option("--json", g.fem.json, "run statistics and the resolved layout as JSON");
  femc->add_option("--history", g.fem.history,
                   "time histories of w at --history-x / --history-x1 points (CSV)");
  femc->add_option("--history-x", g.fem.history_x,
                   "fixed points x [m], comma-separated values or FROM:TO:STEP");
  femc->add_option("--history-x1", g.fem.history_x1,
                   "moving-frame points x1 [m], comma-separated values or FROM:TO:STEP");
  femc->add_option("--export-history", g.fem.export_history,
                   "write nodal (t, x, w, theta) over the sampling window in the format `verify "
                   "--fe-results` reads");
  femc->add_flag("--dry-run", g.fem.dry_run,
                 "print the plan (layout, every automatic choice and its reason, predicted FE "
                 "time) and run nothing");
  cmds.emplace_back(femc, [&g] { return status(cmd_fem(g.c, g.fem)); });

  auto* verify = app.add_subcommand(
      "verify",
      "FE model (ours, or another code's results) against the closed form: table, gate, report");
  add_case_args(verify, g.c, false);
  verify->add_option("--json", g.json,
                     "results as JSON ({\"pass\", \"verdict\", \"quantities\": {...}, ...})");
  verify->add_option("--out", g.out, "write a report (Markdown, CSV, PNG) into this directory");
  verify->add_option("--fe-results", g.fe_results,
                     "another FE code's results: a tbeam FE history (CSV t,x,w[,theta][,M][,V]; "
                     "docs/verification.md) or CalculiX's .frd / .dat with its .tbeam.json "
                     "(docs/external-codes.md)");
  verify->add_option("--junit", g.junit,
                     "the verdict as JUnit XML, one test case per quantity (for CI test reports)");
  cmds.emplace_back(verify, [&g] { return cmd_verify(g.c, g.json, g.out, g.fe_results, g.junit); });
}

void add_study_commands(CLI::App& app, Args& g, Commands& cmds) {
  g.study.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto* converge =
      app.add_subcommand("converge", "convergence study: errors, observed orders, Richardson, GCI");
  add_case_args(converge, g.c);
  converge->add_option("--h", g.study.h, "element sizes [m], comma-separated (or FROM:TO:STEP)");
  converge->add_option("--rtol", g.study.rtol, "IDA relative tolerances, comma-separated");
  converge->add_option("--dt", g.study.dt, "Newmark time steps [s], comma-separated");
  converge->add_option("--jobs", g.study.jobs, "runs in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  converge->add_option("--emit", g.study.emit,
                       "do not run: write one case file per run and jobs.txt here");
  converge->add_option("--fe-results", g.study.fe_results,
                       "another code's results, one file per run, comma-separated (--h/--dt: "
                       "one value per file; else each file's stated resolution)");
  converge->add_option("--study", g.study.study_dir,
                       "a deck family's directory (export calculix --h/--dt) after ccx ran");
  converge
      ->add_option("--param", g.study.param,
                   "with --fe-results and no --h/--dt: h or dt, read from each file")
      ->capture_default_str();
  converge->add_option("--formal-order", g.study.formal_order,
                       "judge the observed orders: P, or Phi=P1,Psi=P2,... (exit 0/1/3)");
  converge->add_option("--order-band", g.study.order_band,
                       "allowed |observed - formal| (default 0.5, docs/verification.md)");
  converge->add_option("--junit", g.study.junit, "JUnit XML: one test case per judged quantity");
  converge->add_option("--json", g.study.json, "study as JSON");
  converge->add_option("--out", g.study.out, "write convergence.csv/json and a log-log plot here");
  cmds.emplace_back(converge, [&g, converge] {
    g.study.jobs_given = converge->count("--jobs") > 0;
    g.study.param_given_converge = converge->count("--param") > 0;
    if (g.study.param_given_converge && g.study.fe_results.empty())
      throw tbeam::InputError("--param",
                              "is for --fe-results without --h/--dt (tbeam's own "
                              "runs take the parameter from --h, --rtol or --dt)");
    return cmd_converge(g.c, g.study);
  });

  auto* collect = app.add_subcommand(
      "collect", "the outputs of a sweep directory, or a convergence study from emitted jobs");
  collect->add_option("DIR", g.collect_dir, "directory given to sweep or converge --emit")
      ->required();
  collect->add_option("--map", g.sweep.map, "sweep: the two case keys of the maps, XKEY,YKEY");
  collect->add_option("--param", g.param, "h, rtol or dt")
      ->check(names_of(tbeam::verify::kStudyParameters))
      ->capture_default_str();
  collect->add_option(
      "--study", g.study.param_given,
      "sweep: an order study per point in fem.h or fem.dt (h or dt): the order map");
  collect->add_option("--formal-order", g.study.formal_order,
                      "judge the observed orders, as for converge (a sweep: with --study)");
  collect->add_option("--order-band", g.study.order_band,
                      "allowed |observed - formal| (default 0.5)");
  collect->add_option("--json", g.json, "study as JSON");
  collect->add_option("--out", g.out, "write convergence.csv/json and a log-log plot here");
  cmds.emplace_back(collect, [&g, collect] {
    g.study.collect_outputs_given = collect->count("--json") + collect->count("--out") +
                                        collect->count("--map") + collect->count("--param") >
                                    0;
    if (tbeam::verify::is_sweep_directory(g.collect_dir)) {
      if (g.study.param_given.empty() &&
          (!g.study.formal_order.empty() || collect->count("--order-band") > 0))
        throw tbeam::InputError(g.study.formal_order.empty() ? "--order-band" : "--formal-order",
                                "a sweep's order map needs --study h or dt");
      return g.study.param_given.empty() ? cmd_collect_sweep(g.collect_dir, g.sweep.map)
                                         : cmd_collect_sweep_orders(g.collect_dir, g.study);
    }
    if (!g.study.param_given.empty())
      throw tbeam::InputError("--study",
                              "is for a sweep directory; DIR holds an emitted study "
                              "(its parameter is --param)");
    return cmd_collect(g.collect_dir, tbeam::verify::study_parameter(g.param, "--param"), g.json,
                       g.out, g.study);
  });

  auto* figures = app.add_subcommand("figures", "the paper's Figs 5-12 as CSV + PNG");
  figures->add_option("CASE", g.c.case_path,
                      "case with the rail data (default: the bundled cases/uic60_paper.toml, "
                      "built in)");
  figures->add_option("--set", g.c.sets, "override a case value, SECTION.KEY=VALUE (repeatable)");
  figures->add_option("--out", g.out, "output directory")->required();
  figures->add_flag("--no-plots", g.no_plots, "write the CSV files only");
  cmds.emplace_back(figures, [&g] { return cmd_figures(g.c, g.out, !g.no_plots); });
}

void add_sweep_commands(CLI::App& app, Args& g, Commands& cmds) {
  auto* sweep = app.add_subcommand(
      "sweep", "a cross-validation campaign: verify over a grid of case values (docs/sweeps.md)");
  add_case_args(sweep, g.c, false);
  auto& s = g.sweep;
  sweep->add_option("--grid", s.grids, "KEY=V1,V2,... or KEY=FROM:TO:STEP (repeatable: product)")
      ->type_name("KEY=LIST");
  sweep->add_option("--points", s.points, "CSV: a header of case keys, one point a row");
  sweep->add_option("--what", s.what, "verify (default) or fem")->capture_default_str();
  sweep->add_option("--fe-results-pattern", s.fe_results_pattern,
                    "another code's file per point; {index}, {section.key} are replaced");
  sweep->add_option("--jobs", s.jobs, "points in flight at once")->capture_default_str();
  sweep->add_option("--point-timeout", s.point_timeout, "seconds a point may run (0: no limit)");
  sweep->add_option("--budget", s.budget, "points predicted to take longer [s] are not run");
  sweep->add_option("--out", s.out, "run here: the sweep directory (rerun to resume)");
  sweep->add_option("--emit", s.emit, "do not run: write the jobs (GNU parallel, Slurm) here");
  sweep->add_flag("--dry-run", s.dry_run, "print each point's planned size and predicted time");
  sweep->add_flag("--retry", s.retry,
                  "run again the points that timed out, crashed or hit I/O errors");
  sweep->add_option("--map", s.map,
                    "the two case keys of the maps, XKEY,YKEY (default: first two)");
  cmds.emplace_back(sweep, [&g] { return cmd_sweep(g.c, g.sweep); });

  auto* point = app.add_subcommand("sweep-point", "run one point of a sweep directory (jobs.txt)");
  point->add_option("DIR", g.collect_dir, "the sweep directory")->required();
  point->add_option("N", g.point, "the point's index")->required();
  point->add_flag("--retry", g.sweep.retry, "run it again if it timed out or crashed");
  cmds.emplace_back(point, [&g] { return cmd_sweep_point(g.collect_dir, g.point, g.sweep.retry); });
}

void add_export_commands(CLI::App& app, Args& g, Commands& cmds) {
  auto* exp = app.add_subcommand("export", "the planned FE run as another FE code's input");
  exp->require_subcommand(1);
  auto* ccx = exp->add_subcommand(
      "calculix",
      "a CalculiX (ccx) deck DIR/NAME.inp and its run information NAME.tbeam.json, "
      "read back by `verify --fe-results DIR/NAME.frd` (docs/external-codes.md)");
  add_case_args(ccx, g.c, false);
  ccx->add_option("DIR", g.export_dir, "directory to write into (created)")->required();
  ccx->add_option("--name", g.export_name, "file stem of the deck")->capture_default_str();
  ccx->add_flag("--no-section-forces", g.no_section_forces,
                "write displacements only: M and V are then not gated");
  ccx->add_option("--h", g.study.h,
                  "a deck family: one deck per element size [m] in DIR/run_NN/ and "
                  "DIR/study.json (`converge --study DIR`)");
  ccx->add_option("--dt", g.study.dt, "a deck family: one deck per time step [s]");
  cmds.emplace_back(ccx, [&g] {
    return status(cmd_export_calculix(g.c, g.export_dir, g.export_name, !g.no_section_forces,
                                      g.study.h, g.study.dt));
  });
}

void add_reference_commands(CLI::App& app, Args& g, Commands& cmds) {
  auto* keys =
      app.add_subcommand("keys", "every case key: meaning, unit, allowed range or values, default");
  keys->add_flag("--markdown", g.markdown, "as Markdown (this is docs/case-files.md)");
  cmds.emplace_back(keys, [&g] { return cmd_keys(g.markdown); });
}

/// An option given with an empty value (`--fe-results ''`, an unset `$FILE`
/// in a CI script) is refused, naming it: taken as "not given" it made
/// `verify --fe-results ''` judge tbeam's own FE model instead and pass.
void refuse_empty_values(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->count() == 0 || opt->get_type_size_max() == 0) continue;  // not given, or a flag
    for (const auto& value : opt->results())
      if (value.empty())
        throw tbeam::InputError(opt->get_name(),
                                "the value is empty: give one, or leave the option out");
  }
}

/// Control characters of a message (a path may hold ESC sequences) shown as
/// \xNN: stderr is a terminal as often as a log.
std::string printable(const std::string& message) {
  std::string out;
  for (const unsigned char c : message)
    out += (c < 0x20 && c != '\t') || c == 0x7F ? fmt::format("\\x{:02X}", c)
                                                : std::string(1, static_cast<char>(c));
  return out;
}

/// Runs the chosen command; every exception becomes its documented exit code.
ExitCode run_mapped(const std::function<ExitCode()>& command) {
  try {
    const ExitCode code = command();
    tbeam::finish_stdout();
    return code;
  } catch (const tbeam::InputError& e) {
    std::cerr << "tbeam: error: " << printable(e.what()) << '\n';
    return ExitCode::bad_input;
  } catch (const tbeam::NumericalError& e) {
    std::cerr << "tbeam: numerical error: " << printable(e.what()) << '\n';
    return ExitCode::cannot_judge;
  } catch (const tbeam::IoError& e) {
    std::cerr << "tbeam: I/O error: " << printable(e.what()) << '\n';
    return ExitCode::io_error;
  } catch (const std::bad_alloc&) {
    std::cerr << "tbeam: internal error: out of memory\n";
    return ExitCode::io_error;
  } catch (const std::exception& e) {
    std::cerr << "tbeam: internal error: " << printable(e.what()) << '\n';
    return ExitCode::io_error;
  }
}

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
  Args g;
  Commands commands;
  add_closed_form_commands(app, g, commands);
  add_fem_commands(app, g, commands);
  add_study_commands(app, g, commands);
  add_sweep_commands(app, g, commands);
  add_export_commands(app, g, commands);
  add_reference_commands(app, g, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // --help, --version: 0
    return tbeam::verify::code(code == 0 ? ExitCode::ok : ExitCode::bad_input);
  }
  for (const auto& [sub, command] : commands)
    if (*sub)
      return tbeam::verify::code(run_mapped([sub = sub, &command = command] {
        refuse_empty_values(*sub);
        return command();
      }));
  return tbeam::verify::code(ExitCode::bad_input);
}
