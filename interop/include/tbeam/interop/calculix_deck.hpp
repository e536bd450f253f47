// tbeam/interop/calculix_deck.hpp — the FE run that tbeam plans, written as a
// CalculiX (ccx ≥ 2.17) input deck, so that another FE code solves the same
// problem.
//
// The deck models the fixed-frame beam of eqs 1–2 (N = 0, M0 = 0):
//   * the rail: B31 beam elements of size h along x, a rectangle with the case's
//     A and I (height √(12 I/A) along y), E from the case, ν = E/(2G) − 1,
//     ρ = m/A. ccx expands each B31 into C3D8I bricks, one through the depth:
//     their shear strain is constant over the section, so the element behaves as
//     a Timoshenko beam with k' ≈ 1 (not the case's k'), and its rotary inertia
//     is ρI = m I/A (not the case's J). Both are stated in the deck's header.
//   * the foundation: at every node one SPRINGA (k_s × tributary length) and one
//     DASHPOTA (c_d × tributary length) along y to a fixed ground node, the
//     Winkler terms lumped;
//   * the absorbing layers: extra DASHPOTA per node of a(x) m × tributary length,
//     a(x) the same layer as tbeam's own FE model (beam.hpp), on w only;
//   * the load F0 cos(ωt) r(t) at x_L(t) = x_start + v t: one *CLOAD per node the
//     load passes, its *AMPLITUDE the node's hat function at x_L(t) × cos(ωt) ×
//     r(t), tabulated at every increment (the load a linear element sees);
//   * one *DYNAMIC, DIRECT step (fixed increment dt, HHT α from fem.rho_inf;
//     α = 0 is the trapezoidal rule of tbeam's Newmark) over the planned travel
//     and sampling window: a second *STEP would restart ccx's integrator and
//     kick the solution (docs/external-codes.md, "The traps the deck avoids");
//   * output every planned sample spacing (ccx refuses *TIME POINTS with
//     DIRECT) for the nodes the window passes: displacements (.frd and .dat)
//     and beam section forces (.frd); the reader drops times before sampling
//     (the run information's t_min).
#pragma once

#include <iosfwd>
#include <string>

#include "tbeam/core/model.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "tbeam/interop/calculix_run_info.hpp"

namespace tbeam::interop {

/// The deck's size, and how its output is read back (calculix_results.hpp
/// keeps the readers).
struct CalculixDeckInfo {
  int beam_nodes = 0;              ///< ids 1 … beam_nodes at x = (id − 1) h
  int output_nodes = 0;            ///< nodes in the output set
  long increments = 0;             ///< the run's end / dt (t_end rounded up to whole strides)
  long output_stride = 1;          ///< output every this many increments (the sample spacing)
  double t_end = 0.0;              ///< increments × dt [s]
  double hht_alpha = 0.0;          ///< *DYNAMIC ALPHA
  double predicted_seconds = 0.0;  ///< beam nodes × increments × kCalculixSecondsPerNodeIncrement
};

/// At most this many amplitude rows (≈ 50 bytes each): 4e7 is ~2 GB of deck.
inline constexpr double kMaxCalculixAmplitudeRows = 4e7;

/// The options the export plans with: `o` with fem.samples_per_period, when not
/// given, set so that the samples fall on Newmark's automatic step (≥ 64 per
/// period, 4 per element crossing; at ω = 0 16 over the 4 h/v window). tbeam's
/// own default of 16 samples per crossing, there to keep its fit free of
/// crossing ripple, would force a 4× finer ccx increment, and ccx's cost is per
/// increment (kCalculixSecondsPerNodeIncrement).
fem::FemOptions calculix_options(const Model& model, const MovingLoad& load, fem::FemOptions o);

/// ccx's wall time per beam node and increment, the export's prediction
/// (docs/external-codes.md, "Measured", gives the run it comes from).
inline constexpr double kCalculixSecondsPerNodeIncrement = 2.7e-4;

/// Writes the deck for the planned run `s` (fem::plan) of `model` under `load`.
/// InputError naming the key for what the deck cannot model (beam.N ≠ 0,
/// load.M0 ≠ 0, no speed) or a deck past kMaxCalculixAmplitudeRows.
/// Throws what write_calculix_deck would refuse, before anything is written.
void check_calculix_deck(const Model& model, const MovingLoad& load, const fem::FemSetup& s,
                         const fem::FemOptions& o);

/// fem.defect = foundation_damping_sign writes −c_d, foundation_stiffness
/// k_s × kDefectStiffnessFactor (the gate's own tests); fem.defect_input
/// writes the deck of the case with that input wrong (k'AG through G; "J" is
/// refused: a B31 deck's rotary inertia is ρI). Without
/// `section_forces` the deck writes displacements only (M and V not gated).
CalculixDeckInfo write_calculix_deck(std::ostream& out, const Model& model, const MovingLoad& load,
                                     const fem::FemSetup& s, const fem::FemOptions& o,
                                     const std::string& title, bool section_forces = true);

/// The run information for the deck written (calculix_run_info.hpp): the
/// load's start, the increment, the sampling window and output interval, the
/// case's v and ω, its fingerprint (case_fingerprint of `model` and `load`),
/// and with `section_forces` which components are M and V.
CalculixRunInfo calculix_run_info(const fem::FemSetup& s, const Model& model,
                                  const MovingLoad& load, const CalculixDeckInfo& deck,
                                  bool section_forces, const LoadTrain& train = {});

}  // namespace tbeam::interop
