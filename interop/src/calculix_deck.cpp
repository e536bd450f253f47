// interop/src/calculix_deck.cpp — the planned FE run as a CalculiX deck, and
// the run information that reads its results back (calculix_deck.hpp).
#include "tbeam/interop/calculix_deck.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <vector>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/interop/calculix_format.hpp"

namespace tbeam::interop {

using fem::BeamLayout;
using fem::Domain;
using fem::FemOptions;
using fem::FemSetup;
using fem::Start;
using fem::StopRule;

namespace {

/// A number as ccx reads it: ccx takes the first 20 characters of a field and
/// reads a number without a decimal point as an integer (a spring constant
/// "1600000" is taken for a degree of freedom). 14 significant digits (≤ 20
/// characters with sign and exponent), always with a point.
std::string num(double x) {
  std::string s = fmt::format("{:.14g}", x);
  if (s.find_first_of(".en") == std::string::npos) {
    s += '.';
  } else if (s.find('.') == std::string::npos) {
    const auto e = s.find('e');
    if (e != std::string::npos) s.insert(e, ".");
  }
  return s;
}

/// What the deck cannot model, named by its key.
void check_modelable(const Model& md, const MovingLoad& L, const FemSetup& s) {
  if (md.N != 0.0)
    throw InputError(keys::kBeamN,
                     fmt::format("{} N: the CalculiX export models N = 0 only (an axial force "
                                 "needs a prestressed, geometrically nonlinear step)",
                                 md.N));
  if (L.M0 != 0.0)
    throw InputError(keys::kLoadM0, fmt::format("{} N m: the CalculiX export models a force only "
                                                "(B31 nodes carry no rotation of their own)",
                                                L.M0));
  if (!(L.v > 0.0))
    throw InputError(keys::kLoadV, "the CalculiX export needs a moving load (v > 0)");
  if (!(s.dt > 0.0 && s.t_end > 0.0)) throw NumericalError("the plan has no time step");
}

/// The rail as ccx's rectangle of the case's A and I, of an isotropic material.
struct Section {
  double nu, height, width, density;
};

Section section(const Model& md) {
  const double nu = md.E / (2.0 * md.G) - 1.0;
  if (!(nu > -1.0 && nu < 0.5))
    throw InputError(keys::kBeamG,
                     fmt::format("E/(2G) - 1 = {} is not a Poisson ratio in (-1, 0.5): "
                                 "an isotropic material cannot have this E and G",
                                 nu));
  const double height = std::sqrt(12.0 * md.I / md.A);
  return {nu, height, md.A / height, md.m / md.A};
}

/// Nodes 1 … n on the beam, n+1 … 2n the ground below them.
void write_nodes(std::ostream& out, int n, double h) {
  out << "*NODE, NSET=NBEAM\n";
  for (int i = 0; i < n; ++i) fmt::print(out, "{}, {}, 0., 0.\n", i + 1, num(i * h));
  out << "*NODE, NSET=NGROUND\n";
  for (int i = 0; i < n; ++i) fmt::print(out, "{}, {}, -1., 0.\n", n + i + 1, num(i * h));
}

/// The rail: B31 along x, the rectangle's height along y (local 1 axis).
void write_rail(std::ostream& out, const Model& md, const Section& r, int n) {
  out << "*ELEMENT, TYPE=B31, ELSET=EBEAM\n";
  for (int e = 1; e < n; ++e) fmt::print(out, "{}, {}, {}\n", e, e, e + 1);
  fmt::print(out,
             "*MATERIAL, NAME=RAIL\n*ELASTIC\n{}, {}\n*DENSITY\n{}\n"
             "*BEAM SECTION, ELSET=EBEAM, MATERIAL=RAIL, SECTION=RECT\n{}, {}\n0., 1., 0.\n",
             num(md.E), num(r.nu), num(r.density), num(r.height), num(r.width));
}

/// One element set per distinct value; `value(i)` for node i (0-based).
template <class Value>
void write_connectors(std::ostream& out, const char* type, const char* keyword, const char* prefix,
                      int n, int first_id, const Value& value) {
  std::vector<std::pair<double, int>> sets;  // (value, set number), in order of first use
  std::vector<int> set_of(n);
  for (int i = 0; i < n; ++i) {
    const double c = value(i);
    auto it = std::find_if(sets.begin(), sets.end(), [c](const auto& p) { return p.first == c; });
    if (it == sets.end()) it = sets.insert(sets.end(), {c, static_cast<int>(sets.size())});
    set_of[i] = it->second;
  }
  for (const auto& [c, k] : sets) {
    if (c == 0.0) continue;
    fmt::print(out, "*ELEMENT, TYPE={}, ELSET={}{}\n", type, prefix, k);
    for (int i = 0; i < n; ++i)
      if (set_of[i] == k) fmt::print(out, "{}, {}, {}\n", first_id + i, i + 1, n + i + 1);
    fmt::print(out, "*{}, ELSET={}{}\n\n{}\n", keyword, prefix, k, num(c));
  }
}

/// Springs and dashpots to the ground, by tributary length; the layers' extra
/// dashpots in a second set of elements.
void write_foundation(std::ostream& out, const Model& md, const BeamLayout& b, int n,
                      const FemOptions& o) {
  const auto trib = [&](int i) { return (i == 0 || i == n - 1) ? 0.5 * b.h : b.h; };
  const Model fe = fem::with_defect(md, o.defect);
  const double ks = fe.ks, cd = fe.cd;
  out << "** foundation: k_s and c_d times each node's tributary length\n";
  write_connectors(out, "SPRINGA", "SPRING", "ESPRING", n, n, [&](int i) { return ks * trib(i); });
  write_connectors(out, "DASHPOTA", "DASHPOT", "EDASH", n, 2 * n,
                   [&](int i) { return cd * trib(i); });
  out << "** absorbing layers: a(x) m times the tributary length, a = a_max s^3\n";
  write_connectors(out, "DASHPOTA", "DASHPOT", "EABSORB", n, 3 * n,
                   [&](int i) { return fem::absorbing_rate(b, i * b.h) * md.m * trib(i); });
}

/// The share of the load a node carries when the load is `d` past it: its hat
/// function, or under a snapping defect 1 or 0 (the node behind the load:
/// 0 ≤ d < h; the nearest: −h/2 ≤ d < h/2), as FeBeam applies it.
double snapped_share(const BeamLayout& b, double d) {
  switch (b.load_snap) {
    case fem::LoadSnap::rear_node:
      return d >= 0.0 && d < b.h ? 1.0 : 0.0;
    case fem::LoadSnap::nearest_node:
      return d >= -0.5 * b.h && d < 0.5 * b.h ? 1.0 : 0.0;
    case fem::LoadSnap::none:
      break;
  }
  return std::max(0.0, 1.0 - std::abs(d) / b.h);
}

/// Per loaded node: its hat function at x_L(t) × cos ωt × r(t) at every
/// increment, zero just outside (ccx interpolates linearly and holds the ends);
/// under a snapping fem.defect 1 while the load is at the node (snapped_share).
/// A train (core/train.hpp): the sum over its loads of each one's hat function
/// at x_L(t) + o_i × s_i cos(ωt + φ_i) r(t), written where any load is on
/// the node's two elements, zero between. Returns the loaded nodes (0-based).
std::vector<int> write_amplitudes(std::ostream& out, const MovingLoad& L, const FemSetup& s, int n,
                                  long steps, fem::Defect defect) {
  const BeamLayout& b = s.layout;
  const std::vector<TrainLoad> loads =
      b.train.empty() ? std::vector<TrainLoad>{TrainLoad{}} : b.train;
  // fem.defect = "load_one_step_late": each increment the load of the one before.
  const long lag = defect == fem::Defect::load_one_step_late ? 1 : 0;
  std::vector<int> loaded;
  for (int i = 0; i < n; ++i) {
    const double xi = i * b.h;
    // the increments at which each load is on the node's elements, merged
    std::vector<std::pair<long, long>> spans;
    for (const TrainLoad& l : loads) {
      const double x0 = b.x_start + l.offset;
      const double k_first =
          std::ceil((xi - b.h - x0) / (L.v * s.dt) + 1e-9) + static_cast<double>(lag);
      const double k_last =
          std::floor((xi + b.h - x0) / (L.v * s.dt) - 1e-9) + static_cast<double>(lag);
      const long k0 = std::max(0L, static_cast<long>(k_first));
      const long k1 = std::min(steps, static_cast<long>(k_last));
      if (k1 >= k0) spans.emplace_back(k0, k1);
    }
    if (spans.empty()) continue;
    std::sort(spans.begin(), spans.end());
    std::vector<std::pair<long, long>> merged;
    for (const auto& sp : spans)  // within two increments: one span (no repeated time)
      if (!merged.empty() && sp.first <= merged.back().second + 2)
        merged.back().second = std::max(merged.back().second, sp.second);
      else
        merged.push_back(sp);
    loaded.push_back(i);
    fmt::print(out, "*AMPLITUDE, NAME=A{}, TIME=TOTAL TIME\n", i + 1);
    for (const auto& [k0, k1] : merged) {
      if (k0 > 0) fmt::print(out, "{}, 0.\n", num(static_cast<double>(k0 - 1) * s.dt));
      for (long k = k0; k <= k1; ++k) {
        const double t = static_cast<double>(k) * s.dt;
        const double tl = static_cast<double>(k - lag) * s.dt;  // the load's time
        double a = 0.0;
        bool first = true;  // the single load's value exactly as it always was (no 0 + x)
        for (const TrainLoad& l : loads) {
          const double d =
              b.x_start + l.offset + L.v * tl - xi;  // the load's distance past the node
          const double hat = snapped_share(b, d);
          if (hat == 0.0 && !(first && loads.size() == 1)) continue;
          // the single load's factor as before; a train's s_i cos(ωt + φ_i)
          const double q =
              l.scale == 1.0 && l.phase == 0.0
                  ? hat * std::cos(L.omega * tl) * ramp_factor(b, tl)
                  : hat * l.scale * std::cos(L.omega * tl + l.phase) * ramp_factor(b, tl);
          a = first ? q : a + q;
          first = false;
        }
        fmt::print(out, "{}, {}\n", num(t), num(a));
      }
      fmt::print(out, "{}, 0.\n", num(static_cast<double>(k1 + 1) * s.dt));
    }
  }
  return loaded;
}

/// The nodes the moving-frame window passes while sampling (with two nodes
/// either side for the reader's 4-point interpolation).
int write_output_set(std::ostream& out, const MovingLoad& L, const FemSetup& s, const FemOptions& o,
                     int n, double t_end) {
  const BeamLayout& b = s.layout;
  const double lo = b.x_start + L.v * s.t_sample + o.x1_min - 3.0 * b.h;
  const double hi = b.x_start + L.v * t_end + o.x1_max + 3.0 * b.h;
  const int first = std::max(0, static_cast<int>(std::floor(lo / b.h)));
  const int last = std::min(n - 1, static_cast<int>(std::ceil(hi / b.h)));
  fmt::print(out, "*NSET, NSET=NOUT, GENERATE\n{}, {}, 1\n", first + 1, last + 1);
  return last - first + 1;
}

/// HHT's α from fem.rho_inf: ρ∞ = (1 + α)/(1 − α); ccx takes α ∈ [−1/3, 0].
double hht_alpha(const FemOptions& o) {
  if (!(o.rho_inf >= 0.5))
    throw InputError(keys::kFemRhoInf, fmt::format("{}: CalculiX's HHT-alpha takes alpha in "
                                                   "[-1/3, 0], i.e. rho_inf in [0.5, 1]",
                                                   o.rho_inf));
  return (o.rho_inf - 1.0) / (o.rho_inf + 1.0);
}

void write_step(std::ostream& out, const MovingLoad& L, const FemSetup& s,
                const std::vector<int>& loaded, const CalculixDeckInfo& info, bool forces) {
  fmt::print(out,
             "** one step for the whole run: a second *STEP restarts the integrator\n"
             "*STEP, INC={}\n*DYNAMIC, DIRECT, ALPHA={}\n{}, {}\n",
             info.increments + 100, num(info.hht_alpha), num(s.dt), num(info.t_end));
  out << "*BOUNDARY\nNGROUND, 1, 3\n";
  for (int i : loaded)
    fmt::print(out, "*CLOAD, AMPLITUDE=A{}\n{}, 2, {}\n", i + 1, i + 1, num(L.F0));
  // ccx refuses TIME POINTS with DIRECT: every `stride`-th increment instead
  fmt::print(out,
             "** output every {0} increments (the planned sample spacing)\n"
             "*NODE FILE, OUTPUT=2D, NSET=NOUT, FREQUENCY={0}\nU\n"
             "{1}"
             "*NODE PRINT, NSET=NOUT, FREQUENCY={0}\nU\n"
             "*END STEP\n",
             info.output_stride,
             forces ? fmt::format("*EL FILE, SECTION FORCES, NSET=NOUT, FREQUENCY={}\nS\n",
                                  info.output_stride)
                    : "");
}

void write_header(std::ostream& out, const Model& md, const MovingLoad& L, const FemSetup& s,
                  const std::string& title, const CalculixDeckInfo& info, const Section& r) {
  const BeamLayout& b = s.layout;
  fmt::print(out,
             "** {}\n"
             "** Written by `tbeam export calculix`: a Timoshenko beam on a viscoelastic "
             "foundation\n"
             "** under the load F0 cos(omega t) r(t) moving at v from x_start (SI units).\n"
             "** v = {} m/s, omega = {} rad/s, F0 = {} N, k_s = {} N/m^2, c_d = {} N s/m^2\n"
             "** Sizes from tbeam's planner: h = {} m, length = {} m ({} beam nodes),\n"
             "**   absorbing layers {} m each (a_max = {} 1/s), x_start = {} m,\n"
             "**   dt = {} s, t_end = {} s ({} increments), ramp {} s, sampling from {} s.\n"
             "** Element: B31 (ccx expands it into C3D8I bricks, one through the depth): a\n"
             "**   Timoshenko beam with shear coefficient k' = {} (the case has {}) and rotary\n"
             "**   inertia rho I = {} kg m (the case has J = {}). Judge it against a case\n"
             "**   with beam.kappa = {}; `tbeam verify` reports the k' that fits best.\n"
             "** Section: rectangle {} m (along y) x {} m, E = {} Pa, nu = E/2G - 1 = {},\n"
             "**   rho = m/A = {} kg/m^3.\n"
             "** Read back with: tbeam verify CASE --fe-results <this deck's stem>.frd\n"
             "**   (it needs the .tbeam.json written next to this deck).\n"
             "*HEADING\n{}\n",
             title, num(L.v), num(L.omega), num(L.F0), num(md.ks), num(md.cd), num(b.h),
             num(b.length), info.beam_nodes, num(b.absorb_length), num(b.absorb_strength),
             num(b.x_start), num(s.dt), num(info.t_end), info.increments, num(b.ramp),
             num(s.t_sample), kCalculixB31Kappa, num(md.kappa), num(md.m * md.I / md.A), num(md.J),
             kCalculixB31Kappa, num(r.height), num(r.width), num(md.E), num(r.nu), num(r.density),
             title);
}

}  // namespace

FemOptions calculix_options(const Model& md, const MovingLoad& L, FemOptions o) {
  o.domain = Domain::fixed;  // the deck is one mesh the load crosses
  // ccx runs the deck from rest under the ramp to its planned end: it cannot
  // start from tbeam's moving-frame state nor stop on tbeam's evidence.
  if (o.start == Start::moving_frame)
    throw InputError(keys::kFemStart,
                     "\"moving_frame\": a CalculiX deck starts from rest under the ramp; "
                     "allowed for an export: \"rest\" or \"auto\"");
  if (o.stop == StopRule::evidence)
    throw InputError(keys::kFemStop,
                     "\"evidence\": a CalculiX deck runs its planned travel; allowed for an "
                     "export: \"planned\" or \"auto\"");
  o.start = Start::rest;
  o.stop = StopRule::planned;
  // The deck's beam is two-node B31 elements on tbeam's node line.
  if (o.element_order > 1)
    throw InputError(keys::kFemElementOrder,
                     fmt::format("{}: the CalculiX deck is two-node B31 elements; allowed 1 or 0 "
                                 "(automatic) for an export",
                                 o.element_order));
  o.element_order = 1;
  if (o.samples_per_period != 0) return o;
  // The element size (not the train's, which the single-load probe cannot hold).
  FemOptions probe = o;
  if (probe.defect == fem::Defect::train_phase_sign ||
      probe.defect == fem::Defect::train_load_dropped)
    probe.defect = fem::Defect::none;
  const FemSetup first = fem::plan(md, L, probe);
  const double h = first.layout.h;
  if (L.omega > 0) {
    const double T = 2 * M_PI / L.omega;
    o.samples_per_period = static_cast<int>(std::max(64.0, std::ceil(4.0 * T * L.v / h - 1e-9)));
  } else {
    o.samples_per_period = 8;
  }
  o.samples_per_period = std::min(o.samples_per_period, 4096);
  return o;
}

namespace {

/// The case the deck is written from (fem::FeCase: fem.defect_input's error in
/// it). k'AG's error goes through G, the deck's shear coefficient being ccx's
/// own; J cannot be wrong alone, a B31 deck's rotary inertia being ρI.
fem::FeCase deck_case(const Model& md, const MovingLoad& L, const FemOptions& o) {
  if (o.defect_input >= 0 &&
      static_cast<std::size_t>(o.defect_input) == physical_input_index("J").value())
    throw InputError(keys::kFemDefectInput,
                     "\"J\": a B31 deck's rotary inertia is rho I = m I/A, set by beam.m and "
                     "the section; it cannot be wrong alone in a deck (allowed: any other "
                     "input, or \"none\")");
  fem::FeCase fe = fem::with_input_error(md, L, o);
  fe.model.G *= fe.model.kappa / md.kappa;
  fe.model.kappa = md.kappa;
  return fe;
}

/// The deck's counts, and every refusal, before anything is written.
CalculixDeckInfo deck_info(const Model& case_model, const MovingLoad& case_load, const FemSetup& s,
                           const FemOptions& o) {
  const fem::FeCase fe = deck_case(case_model, case_load, o);
  const Model& md = fe.model;
  const MovingLoad& L = fe.load;
  check_modelable(md, L, s);
  const BeamLayout& b = s.layout;
  CalculixDeckInfo info;
  info.beam_nodes = static_cast<int>(std::lround(b.length / b.h)) + 1;
  // whole strides of sample spacing, the last output at or just after t_end
  info.output_stride = s.sample_dt > 0 ? std::max(1L, std::lround(s.sample_dt / s.dt)) : 1L;
  const double strides = std::ceil(s.t_end / s.dt / static_cast<double>(info.output_stride) - 1e-9);
  info.increments = info.output_stride * static_cast<long>(strides);
  info.t_end = static_cast<double>(info.increments) * s.dt;
  info.hht_alpha = hht_alpha(o);
  (void)section(md);  // its refusal (beam.G) before anything is written
  info.predicted_seconds =
      kCalculixSecondsPerNodeIncrement * info.beam_nodes * static_cast<double>(info.increments);
  // an estimate before writing: two nodes loaded per increment, plus the ends
  const double rows = 2.0 * static_cast<double>(info.increments) + 3.0 * info.beam_nodes;
  if (!(rows <= kMaxCalculixAmplitudeRows))
    throw InputError(keys::kFemDt,
                     fmt::format("the deck's load tables would have ~{:.3g} rows, more "
                                 "than {:g}: coarsen fem.dt or fem.h, or shorten the "
                                 "travel",
                                 rows, kMaxCalculixAmplitudeRows));
  if (s.start != Start::rest || !(b.ramp > 0))  // the deck's load is ramped from rest
    throw InputError(keys::kFemStart,
                     "the plan starts from tbeam's moving-frame state under the full load; a "
                     "CalculiX deck starts from rest under the ramp (plan it with "
                     "calculix_options: fem.start = \"rest\")");
  return info;
}

}  // namespace

void check_calculix_deck(const Model& md, const MovingLoad& L, const FemSetup& s,
                         const FemOptions& o) {
  (void)deck_info(md, L, s, o);
}

CalculixDeckInfo write_calculix_deck(std::ostream& out, const Model& case_model,
                                     const MovingLoad& case_load, const FemSetup& s,
                                     const FemOptions& o, const std::string& title,
                                     bool section_forces) {
  CalculixDeckInfo info = deck_info(case_model, case_load, s, o);
  const fem::FeCase fe = deck_case(case_model, case_load, o);
  const Model& md = fe.model;
  const MovingLoad& L = fe.load;
  const BeamLayout& b = s.layout;
  const int n = info.beam_nodes;
  const Section rail = section(md);
  write_header(out, md, L, s, title, info, rail);
  write_nodes(out, n, b.h);
  write_rail(out, md, rail, n);
  write_foundation(out, md, b, n, o);
  const auto loaded = write_amplitudes(out, L, s, n, info.increments, o.defect);
  info.output_nodes = write_output_set(out, L, s, o, n, info.t_end);
  write_step(out, L, s, loaded, info, section_forces);
  return info;
}

CalculixRunInfo calculix_run_info(const FemSetup& s, const Model& md, const MovingLoad& L,
                                  const CalculixDeckInfo& deck, bool section_forces,
                                  const LoadTrain& train) {
  CalculixRunInfo info;
  info.case_values = case_fingerprint(md, L, train);  // the case's train, not a defect's
  info.x_start = s.layout.x_start;
  info.dt = s.dt;
  info.h = s.layout.h;
  info.t_min = s.t_sample;
  info.t_end = deck.t_end;
  info.output_dt = static_cast<double>(deck.output_stride) * s.dt;
  info.v = L.v;
  info.omega = L.omega;
  if (section_forces) {
    info.M_component = calculix_force_name(kCalculixMoment);
    info.V_component = calculix_force_name(kCalculixShear);
  }
  return info;
}

}  // namespace tbeam::interop
