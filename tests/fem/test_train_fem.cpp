// The FE model under a train of loads (core/train.hpp): each load through its
// element's shape functions, the buffers sized for the whole train, the
// checks clear of every load. Reference: the closed form's superposition
// (analytic/train_response.hpp), itself checked against the train's
// wavenumber integral (test_train_response.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>

#include "rail_runs.hpp"
#include "tbeam/analytic/train_response.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

/// max |Φ_FE − Φ| / max |Φ| over the window points at least three elements
/// from every load (the gate's away window, around each load).
double away_phi_error(const fem::FemResult& r, const analytic::TrainSolution& s,
                      const LoadTrain& t) {
  const double exclude = 3.0 * r.setup.layout.h;
  double num = 0, den = 0;
  for (const auto& p : r.points) {
    bool near = false;
    for (const auto& l : t.members()) near = near || std::abs(p.x1 - l.offset) < exclude;
    if (near) continue;
    const auto a = s.at(p.x1);
    num = std::max(num, std::abs(a.Phi - p.Phi));
    den = std::max(den, std::abs(a.Phi));
  }
  return num / den;
}

LoadTrain bogie(double phase) {
  LoadTrain t;
  t.loads = {{1.25, 1.0, 0.0}, {-1.25, 0.8, phase}};
  return t;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

// A bogie (two axles 2.5 m apart, unequal, one phased) at the paper's
// resonance: the FE train is within the single load's acceptance bar of the
// closed form's superposition, and far from the same train with its phase
// altered (so the check could fail: the FE models the phase).
TEST(TrainFem, ABogieAtResonanceIsTheSuperposition) {
  const Model m = rail(0.1);
  MovingLoad L = load(omega_r());
  const fem::FemOptions o = window5("newmark");
  const LoadTrain t = bogie(0.8);
  const auto setup = fem::plan(m, L, o, t);
  const auto r = fem::run_moving_load(m, L, o, setup, nullptr);
  const analytic::TrainSolution closed(m, L, t, analytic::Formulation::corrected);
  const double e = away_phi_error(r, closed, t);
  EXPECT_LT(e, kPhiTolerance);
  const analytic::TrainSolution altered(m, L, bogie(0.8 + 0.5), analytic::Formulation::corrected);
  const double off = away_phi_error(r, altered, t);
  EXPECT_GT(off, 4 * kPhiTolerance);
  ::testing::Test::RecordProperty("phi_error", sci(e));
  ::testing::Test::RecordProperty("phi_error_phase_altered", sci(off));
}

// The buffers hold the whole train: loads behind the window lie on the
// beam, clear of the coarse zone, with the rear buffer beyond the rearmost.
// The buffers at one level for both plans (the probe of fem.buffer_level =
// auto may take another for each).
TEST(TrainFem, TheBeamHoldsTheTrainBehindTheWindow) {
  const Model m = rail(0.1);
  const MovingLoad L = load(0.0);
  fem::FemOptions o = window5("newmark");
  o.buffer_level = fem::kBufferLevel;
  LoadTrain t;
  t.loads = {{0.0, 1.0, 0.0}, {-17.5, 1.0, 0.0}, {-20.0, 1.0, 0.0}};
  const auto single = fem::plan(m, L, o);
  const auto train = fem::plan(m, L, o, t);
  const auto& b = train.layout;
  EXPECT_GE(b.x_start - 20.0, b.coarse_length);  // the rearmost load on the fine mesh
  // behind the rearmost load at least the reference load's own buffer of the
  // single plan (its decay length here; equal up to the round-off of x_start − 20)
  EXPECT_GE(b.x_start - 20.0 - b.absorb_length,
            (single.layout.x_start - single.layout.absorb_length) * (1 - 1e-12));
  EXPECT_GT(b.x_start, single.layout.x_start + 19.0);
  const auto r = fem::run_moving_load(m, L, o, train, nullptr);
  EXPECT_LT(
      away_phi_error(r, analytic::TrainSolution(m, L, t, analytic::Formulation::corrected), t),
      kPhiTolerance);
}

// A train of one load at x1 = 0 (scale 1, phase 0) given as such runs the
// single load's run to the bit.
TEST(TrainFem, ATrainOfTheReferenceLoadIsTheSingleRun) {
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  const fem::FemOptions o = window5("newmark");
  LoadTrain one;
  one.loads = {TrainLoad{}};  // not normalised: the train's code path
  const auto a = fem::run_moving_load(m, L, o, fem::plan(m, L, o, one), nullptr);
  const auto b = fem::run_moving_load(m, L, o);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t j = 0; j < a.points.size(); ++j) {
    EXPECT_TRUE(same_bits(a.points[j].Phi.real(), b.points[j].Phi.real())) << j;
    EXPECT_TRUE(same_bits(a.points[j].V.imag(), b.points[j].V.imag())) << j;
  }
}
