// cli/commands_export.cpp — `tbeam export calculix CASE DIR`: the FE run tbeam
// plans, as a CalculiX deck (fem/calculix.hpp) plus the run information that
// `verify --fe-results` needs to read ccx's results back (compare/calculix.hpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <ostream>

#include "commands.hpp"
#include "tbeam/compare/calculix.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/fem/calculix.hpp"
#include "tbeam/verify/process.hpp"

namespace tbeam::cli {

int cmd_export_calculix(const CaseArgs& a, const std::string& dir, const std::string& name,
                        bool section_forces) {
  const ResolvedCase rc = resolve(a.case_path, a.sets);
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
    throw InputError("--name", fmt::format("'{}': a file stem without '/' and not starting with "
                                           "'.'",
                                           name));
  check_output_dir(dir, "DIR");
  const auto outputs = files_in("DIR", dir, {name + ".inp", name + ".tbeam.json"});
  check_distinct_paths(outputs, {{"CASE", a.case_path}});
  const fem::FemOptions o = fem::calculix_options(rc.c.model, rc.load, fem_options(rc.c));
  const fem::FemSetup s = fem::plan(rc.c.model, rc.load, o);
  fem::check_calculix_deck(rc.c.model, rc.load, s, o);  // refusals before anything is created
  fem::CalculixDeckInfo deck;
  std::filesystem::create_directories(dir);
  write_output(outputs[0].second, [&](std::ostream& out) {
    deck = fem::write_calculix_deck(out, rc.c.model, rc.load, s, o,
                                    fmt::format("tbeam case {}", rc.c.name), section_forces);
  });
  compare::CalculixRunInfo info;
  info.x_start = s.layout.x_start;
  info.dt = s.dt;
  info.t_min = s.t_sample;
  info.t_end = deck.t_end;
  info.output_dt = static_cast<double>(deck.output_stride) * s.dt;
  info.v = rc.load.v;
  info.omega = rc.load.omega;
  if (section_forces) {
    info.M_component = fem::kCalculixMoment;
    info.V_component = fem::kCalculixShear;
  }
  write_output(outputs[1].second,
               [&](std::ostream& out) { compare::write_calculix_run_info(out, info); });
  fmt::print(
      "wrote {} ({} beam nodes, {} increments of {:.4g} s, output every {}, {} output "
      "nodes)\n  and {}\n",
      outputs[0].second, deck.beam_nodes, deck.increments, s.dt, deck.output_stride,
      deck.output_nodes, outputs[1].second);
  fmt::print(
      "ccx:    ~{:.0f} s predicted (measured {:g} s per beam node and increment, ccx "
      "2.20, one core)\n",
      deck.predicted_seconds, fem::kCalculixSecondsPerNodeIncrement);
  std::string sets;
  for (const auto& set : a.sets) sets += " --set " + verify::shell_word(set);
  fmt::print("run:    cd {} && ccx -i {}\nverify: tbeam verify {}{} --fe-results {}\n",
             verify::shell_word(dir), verify::shell_word(name), verify::shell_word(a.case_path),
             sets, verify::shell_word((std::filesystem::path(dir) / (name + ".frd")).string()));
  if (rc.c.model.kappa != fem::kCalculixB31Kappa)
    fmt::print(
        "note:   ccx's B31 is a Timoshenko beam with k' = {}, the case has k' = {}: add "
        "--set beam.kappa={} (to export and verify) to judge the element against its own "
        "model form\n",
        fem::kCalculixB31Kappa, rc.c.model.kappa, fem::kCalculixB31Kappa);
  // A J written as m I/A to 4 or more digits is that J (its effect on Φ is far
  // below the gate); the printed 0.241, 0.32 % off, is noted.
  constexpr double kRotaryInertiaNote = 1e-4;
  const double rho_I = rc.c.model.m * rc.c.model.I / rc.c.model.A;
  if (std::abs(rc.c.model.J - rho_I) > kRotaryInertiaNote * rho_I)
    fmt::print(
        "note:   the deck's rotary inertia is rho I = m I/A = {:.6g} kg m, the case has J = "
        "{:.6g} ({:+.2g} %): --set beam.J={} judges the element against its own\n",
        rho_I, rc.c.model.J, 100.0 * (rc.c.model.J / rho_I - 1.0), format_exact(rho_I));
  return 0;
}

}  // namespace tbeam::cli
