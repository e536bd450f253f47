// fem/src/plan/layers.hpp — the decay buffers beyond the window and the
// absorbing layers at the beam's ends (docs/fem.md, "Buffers and layers").
#pragma once

#include "decided.hpp"
#include "scales.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem::planning {

/// The buffer from the load to one absorbing layer [m]: the steady field,
/// decaying at `decay` [1/m], falls to `level` over it (noted), and it reaches
/// at least 2 m past the window edge; a field that does not decay is warned of
/// and gets the edge + 10 m. `side` is "front" or "rear".
Decided<double> buffer_length(double decay, double window_edge, const char* side,
                              double level = kBufferLevel);

/// fem.absorb_length, or 3 × the longest wavelength within [10, 200] m (noted).
Decided<double> absorb_length(const FemOptions& o, const Scales& c);

/// A moving beam's front layer: 3 × the longest wave that reaches its front
/// end (the front's steady waves, free waves faster than the load) within
/// [10 m, La] (noted when shorter); La for a fixed beam or a given
/// fem.absorb_length.
Decided<double> front_absorb_length(const FemOptions& o, const Model& md, const MovingLoad& L,
                                    const Scales& c, double La, bool moving);

/// fem.absorb_strength, or the a_max that attenuates waves up to the
/// shear-wave speed by e^{−a_max La/(8c)} = 1e-6 over a layer (noted); a given
/// value is refused above kMaxAbsorbFactor × that.
Decided<double> absorb_strength(const FemOptions& o, const Model& md, double La);

/// A given fem.absorb_strength may be at most this multiple of the automatic
/// one: far stronger, a layer reflects (its impedance jumps) and the damping
/// matrix swamps the stiffness in round-off.
inline constexpr double kMaxAbsorbFactor = 1e3;

}  // namespace tbeam::fem::planning
