// verify/src/export_calculix.cpp — a case's planned FE run as a CalculiX deck
// and its run information (export_calculix.hpp).
#include "tbeam/verify/export_calculix.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <ostream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/interop/calculix_format.hpp"

namespace tbeam::verify {
namespace {

/// A J written as m I/A to 4 or more digits is that J (its effect on Φ is far
/// below the gate); a J further off is noted.
constexpr double kRotaryInertiaNote = 1e-4;

/// With the load's frequency given as load.omega_ratio, ω = ratio × ω_r moves
/// with the beam's k' and J: a --set of either must be given to export as well
/// as to verify, else the run information's ω is not the judged case's.
std::string same_set_clause(const ResolvedCase& rc, const char* key) {
  if (!rc.c.has_omega_ratio()) return "";
  return fmt::format(
      "; this case gives {}, so omega = {} x omega_r moves with {}: export the deck again with "
      "the same --set, or give export and verify both --set {}={} (this deck's omega); else "
      "verify refuses the results as another case's",
      keys::kLoadOmegaRatio, format_exact(rc.c.omega_ratio), key, keys::kLoadOmega,
      format_exact(rc.load.omega));
}

/// Where ccx's B31 is not the case's beam: k' and the rotary inertia.
std::vector<std::string> element_notes(const ResolvedCase& rc) {
  const Model& md = rc.c.model;
  std::vector<std::string> notes;
  if (md.kappa != interop::kCalculixB31Kappa)
    notes.push_back(fmt::format(
        "ccx's B31 is a Timoshenko beam with k' = {}, the case has k' = {}: add --set "
        "{}={} (to export and verify) to judge the element against its own model form{}",
        interop::kCalculixB31Kappa, md.kappa, keys::kBeamKappa, interop::kCalculixB31Kappa,
        same_set_clause(rc, keys::kBeamKappa)));
  const double rho_I = md.m * md.I / md.A;
  if (std::abs(md.J - rho_I) > kRotaryInertiaNote * rho_I)
    notes.push_back(fmt::format(
        "the deck's rotary inertia is rho I = m I/A = {:.6g} kg m, the case has J = {:.6g} "
        "({:+.2g} %): --set {}={} (to export and verify) judges the element against its own{}",
        rho_I, md.J, 100.0 * (md.J / rho_I - 1.0), keys::kBeamJ, format_exact(rho_I),
        same_set_clause(rc, keys::kBeamJ)));
  return notes;
}

}  // namespace

std::string normal_dir(const std::string& dir) {
  std::string out;
  for (const char c : dir)
    if (!(c == '/' && !out.empty() && out.back() == '/')) out += c;
  if (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::vector<std::string> calculix_export_files(const std::string& dir, const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
    throw InputError("--name", fmt::format("'{}': a file stem without '/' and not starting with "
                                           "'.'",
                                           name));
  const std::string d = normal_dir(dir), stem = (d == "/" ? "" : d) + "/" + name;
  return {stem + ".inp", stem + ".tbeam.json", stem + ".frd"};
}

fem::FemSetup plan_calculix(const ResolvedCase& rc, const fem::FemOptions& options) {
  const fem::FemOptions o = interop::calculix_options(rc.c.model, rc.load, options);
  const fem::FemSetup s = plan_fem(rc, o);
  interop::check_calculix_deck(rc.c.model, rc.load, s, o);
  return s;
}

CalculixExport export_calculix(const ResolvedCase& rc, const std::string& dir,
                               const std::string& name, bool section_forces) {
  return export_calculix(rc, dir, name, section_forces, fem_options(rc.c));
}

CalculixExport export_calculix(const ResolvedCase& rc, const std::string& dir,
                               const std::string& name, bool section_forces,
                               const fem::FemOptions& options) {
  const auto files = calculix_export_files(dir, name);
  const Model& md = rc.c.model;
  const fem::FemOptions o = interop::calculix_options(md, rc.load, options);
  const fem::FemSetup s = plan_calculix(rc, options);  // refusals before anything is created
  CalculixExport e{files[0], files[1], files[2],   normal_dir(dir),
                   {},       s.dt,     s.layout.h, element_notes(rc)};
  std::filesystem::create_directories(dir);
  write_output(e.deck_path, [&](std::ostream& out) {
    e.deck = interop::write_calculix_deck(out, md, rc.load, s, o,
                                          fmt::format("tbeam case {}", rc.c.name), section_forces);
  });
  const auto info = interop::calculix_run_info(s, md, rc.load, e.deck, section_forces, rc.train);
  write_output(e.run_info_path,
               [&](std::ostream& out) { interop::write_calculix_run_info(out, info); });
  return e;
}

std::vector<std::string> judging_sets(const ResolvedCase& rc,
                                      const std::vector<std::string>& sets) {
  std::vector<std::string> out;
  for (const auto& set : sets)
    if (set.rfind("fem.defect", 0) != 0) out.push_back(set);
  const fem::FemOptions o = fem_options(rc.c);
  if (o.defect != fem::Defect::none) out.push_back(std::string(keys::kFemDefect) + "=\"none\"");
  if (o.defect_input >= 0) out.push_back(std::string(keys::kFemDefectInput) + "=\"none\"");
  if (o.defect_input >= 0 && o.defect_factor != fem::kDefaultDefectFactor)
    out.push_back(fmt::format("{}={}", keys::kFemDefectFactor, fem::kDefaultDefectFactor));
  return out;
}

}  // namespace tbeam::verify
