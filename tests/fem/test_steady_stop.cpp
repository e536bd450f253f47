// The stop on evidence (fem.stop, docs/fem.md "Stop on evidence"): the run
// ends one window after a check bounds the transient left below
// fem.steady_tol, and that bound must hold. Reference: the same run carried
// to its planned end, whose own transient is smaller by e^{−σ Δt} over the
// travel between the two stops (≤ 1e-2 of the bound on these cases), so the
// difference of the two runs is what the early stop left.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "input_errors.hpp"
#include "rail_runs.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/moving_frame_start.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

/// The planned run's own transient, as a share of the early stop's bound: at
/// most e^{−σ Δt} with Δt the travel between the two stops (≥ 3/σ on these
/// cases, so ≤ 5e-2), plus the difference of two fits of the same steady state
/// at other crossing phases (below 1e-6 of the scale, measured).
constexpr double kPlannedRunsShare = 0.1;

/// max |Q_a − Q_b| / max |Q_b| of quantity k over the points at least
/// kSteadyCheckExclude elements from the load, where the checks look.
double away_difference(const fem::FemResult& a, const fem::FemResult& b, int k) {
  const double exclude = fem::kSteadyCheckExclude * b.setup.layout.h;
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < a.points.size(); ++j) {
    if (std::abs(a.points[j].x1) < exclude) continue;
    const std::complex<double> qa[4] = {a.points[j].Phi, a.points[j].Psi, a.points[j].M,
                                        a.points[j].V};
    const std::complex<double> qb[4] = {b.points[j].Phi, b.points[j].Psi, b.points[j].M,
                                        b.points[j].V};
    num = std::max(num, std::abs(qa[k] - qb[k]));
    den = std::max(den, std::abs(qb[k]));
  }
  return num / den;
}

/// Two IDA runs with other output times take other steps: they differ by
/// IDA's own time error as well (measured 1.8e-4 between two such runs at
/// rtol 1e-5, MovingDomain.IdaRestartsAtEachShiftAndStaysRight), on Φ and
/// Ψ; on M and V more (V 6.7e-4 here), so for IDA only Φ and Ψ are compared.
/// Newmark's two runs take the same steps: what differs is the transient.
constexpr double kIdaRunToRun = 2e-4;

/// The early stop against the planned end: it stopped on evidence, sooner,
/// and what it left is within its bound (plus `slack` for a run-to-run
/// difference that is not the transient's), on the first `quantities` of Φ,
/// Ψ, M, V.
void expect_the_bound_holds(const Model& m, const MovingLoad& L, fem::FemOptions o,
                            double max_share, double slack = 0.0, int quantities = 4) {
  o.stop = fem::StopRule::evidence;
  const auto early = fem::run_moving_load(m, L, o);
  o.stop = fem::StopRule::planned;
  o.start = early.setup.start;  // the same start, decayed over the whole travel
  const auto planned = fem::run_moving_load(m, L, o);
  ASSERT_TRUE(early.steady.on_evidence);
  EXPECT_FALSE(planned.steady.on_evidence);
  EXPECT_EQ(planned.steady.checks, 0);
  EXPECT_EQ(planned.steady.window_start, planned.setup.t_sample);
  const double share = early.steady.window_start / planned.setup.t_sample;
  EXPECT_LT(share, max_share);
  EXPECT_LT(early.stats.steps, planned.stats.steps);
  ::testing::Test::RecordProperty("travel_share", sci(share));
  for (int k = 0; k < quantities; ++k) {
    const double bound = early.steady.bound[static_cast<std::size_t>(k)];
    const double tol = early.setup.checks.tol * (k < 2 ? 1.0 : fem::kForceSteadyFactor);
    EXPECT_LE(bound, tol) << k;
    const double d = away_difference(early, planned, k);
    ::testing::Test::RecordProperty("left_" + std::to_string(k), sci(d));
    ::testing::Test::RecordProperty("bound_" + std::to_string(k), sci(bound));
    EXPECT_LE(d, bound * (1 + kPlannedRunsShare) + slack) << k;
  }
}

}  // namespace

// The subcritical point the travel rule over-serves: ξ = 0.02, v = 300 m/s,
// ω = 0, from the automatic (moving-frame) start (measured: IDA stops at 0.04
// of the planned travel, its Φ left 6.0e-6 against the bound 1.2e-5).
TEST(SteadyStop, SubcriticalRunStopsEarlyAndTheBoundHolds) {
  MovingLoad L = load(0.0);
  L.v = 300;
  {
    SCOPED_TRACE("newmark");
    expect_the_bound_holds(rail(0.02), L, window5("newmark"), 0.6);
  }
  SCOPED_TRACE("ida");
  expect_the_bound_holds(rail(0.02), L, window5("ida"), 0.6, kIdaRunToRun, 2);
}

// From rest, above the critical speed, the start-up transient is of the order
// of the response itself and decays only at σ: the bound is tight there
// (measured: what is left 0.72–0.75 of the bound at fem.steady_tol = 1e-3,
// stopping at 0.76 of the planned travel).
TEST(SteadyStop, SupercriticalTransientIsBoundedWhereItIsLarge) {
  Model m = rail(0.1);
  m.kappa = 1.0;
  MovingLoad L = load(0.0);
  L.v = 600;
  fem::FemOptions o = window5("newmark");
  o.steady_tol = 1e-3;
  o.start = fem::Start::rest;
  expect_the_bound_holds(m, L, o, 0.9);
}

TEST(SteadyStop, AutoRunsThePlannedTravelWhereItCannotApply) {
  const MovingLoad L = load(0.0);
  fem::FemOptions o = window5("newmark");
  o.travel = 30.0;  // a given travel is run
  EXPECT_EQ(fem::plan(rail(0.1), L, o).stop, fem::StopRule::planned);
  o = window5("newmark");
  o.history_x1 = {0.0};  // histories run to the planned end
  EXPECT_EQ(fem::plan(rail(0.1), L, o).stop, fem::StopRule::planned);
  o.stop = fem::StopRule::evidence;
  test::expect_input_error([&] { fem::plan(rail(0.1), L, o); }, "fem.stop");
  o = window5("newmark");
  o.stop = fem::StopRule::evidence;
  const auto undamped = fem::plan(rail(0.0), L, o);  // no decay to judge by
  EXPECT_EQ(undamped.stop, fem::StopRule::planned);
  EXPECT_TRUE(undamped.checks.starts.empty());
  o = window5("newmark");
  const auto damped = fem::plan(rail(0.1), L, o);
  EXPECT_EQ(damped.stop, fem::StopRule::evidence);
  EXPECT_FALSE(damped.checks.starts.empty());
  EXPECT_LT(damped.checks.starts.back() + 2 * damped.checks.window, damped.t_sample * (1 + 1e-12));
}

namespace {

/// The planned work of a plan, DOFs × steps (the quantity fem.work_limit bounds).
double planned_work(const fem::FemSetup& s) {
  return s.work.dofs * s.work.steps;
}

}  // namespace

// A stop on evidence whose travel rule plans past fem.work_limit has its
// planned end brought within the limit (docs/fem.md, "Stop on evidence"); a
// planned-end run is refused as before, and so is a limit that leaves the
// stop no check to judge.
TEST(SteadyStop, APlanPastTheWorkLimitIsBroughtWithinIt) {
  MovingLoad L = load(0.0);
  L.v = 300;
  fem::FemOptions o = window5("newmark");
  const auto full = fem::plan(rail(0.02), L, o);
  ASSERT_EQ(full.stop, fem::StopRule::evidence);
  EXPECT_FALSE(full.work_capped);
  o.work_limit = 0.5 * planned_work(full);
  const auto capped = fem::plan(rail(0.02), L, o);
  EXPECT_TRUE(capped.work_capped);
  EXPECT_EQ(capped.stop, fem::StopRule::evidence);
  EXPECT_LE(planned_work(capped), o.work_limit);
  EXPECT_GT(planned_work(capped), 0.8 * o.work_limit);  // kWorkCapMargin: near the limit, not far
  EXPECT_EQ(capped.rule_t_sample, full.t_sample);
  EXPECT_LT(capped.t_sample, full.t_sample);
  EXPECT_FALSE(capped.checks.starts.empty());
  fem::FemOptions planned = o;
  planned.stop = fem::StopRule::planned;  // the travel rule is the run: refused
  test::expect_input_error([&] { fem::plan(rail(0.02), L, planned); }, "fem.work_limit");
  o.work_limit = 0.02 * planned_work(full);  // too short for two lags of checks
  try {
    fem::plan(rail(0.02), L, o);
    ADD_FAILURE() << "a limit with no check to judge was planned";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "fem.work_limit");
    EXPECT_NE(std::string(e.what()).find("too few checks"), std::string::npos) << e.what();
  }
}

// Brought within the limit, a run that is steady in time stops on evidence as
// uncapped (from the moving-frame start, 0.15-0.21 of the travel: inside half
// of it), within its bound of the uncapped run; one that is not (from rest,
// its transient ~e^{-3} of its size at a third of the travel) cannot be
// judged, and says why, never a result handed on.
TEST(SteadyStop, ACappedRunStopsOnEvidenceOrCannotBeJudged) {
  MovingLoad L = load(0.0);
  L.v = 300;
  fem::FemOptions o = window5("newmark");
  const auto uncapped = fem::run_moving_load(rail(0.02), L, o);
  ASSERT_TRUE(uncapped.steady.on_evidence);
  o.work_limit = 0.5 * planned_work(uncapped.setup);
  const auto capped = fem::run_moving_load(rail(0.02), L, o);
  ASSERT_TRUE(capped.setup.work_capped);
  EXPECT_TRUE(capped.steady.on_evidence);
  for (int k = 0; k < 2; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LE(away_difference(capped, uncapped, k),
              (capped.steady.bound[i] + uncapped.steady.bound[i]) * (1 + kPlannedRunsShare))
        << k;
  }
  o = window5("newmark");
  o.start = fem::Start::rest;
  const auto from_rest = fem::plan(rail(0.02), L, o);
  o.work_limit = 0.35 * planned_work(from_rest);
  try {
    fem::run_moving_load(rail(0.02), L, o);
    ADD_FAILURE() << "a run not steady by its capped end gave a result";
  } catch (const fem::NotSteadyRun& e) {  // a CannotJudge that carries the run, for the report
    EXPECT_NE(std::string(e.what()).find("fem.work_limit"), std::string::npos) << e.what();
    EXPECT_TRUE(e.result().setup.work_capped);
    EXPECT_FALSE(e.result().steady.on_evidence);
    EXPECT_GT(e.result().steady.checks, 0);
  }
}

// Fornberg's weights differentiate polynomials up to the stencil's degree
// exactly (to round-off, 1e-9 on these spacings), on any spacing: the
// moving-frame start's D and D² on a graded beam's junction.
TEST(MovingFrameStart, FiniteDifferenceWeightsAreExactForQuartics) {
  const std::vector<double> x = {0.0, 0.1, 0.2, 0.4, 0.6};  // a junction's spacings
  const auto p = [](double t) { return 3 - 2 * t + t * t - 4 * t * t * t + 5 * t * t * t * t; };
  const auto dp = [](double t) { return -2 + 2 * t - 12 * t * t + 20 * t * t * t; };
  const auto d2p = [](double t) { return 2 - 24 * t + 60 * t * t; };
  for (double z : {0.0, 0.2, 0.6}) {
    const auto w = fem::fornberg_weights(z, x, 2);
    double f0 = 0, f1 = 0, f2 = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      f0 += w[0][j] * p(x[j]);
      f1 += w[1][j] * p(x[j]);
      f2 += w[2][j] * p(x[j]);
    }
    EXPECT_NEAR(f0, p(z), 1e-9) << z;
    EXPECT_NEAR(f1, dp(z), 1e-9) << z;
    EXPECT_NEAR(f2, d2p(z), 1e-8) << z;
  }
}

// From the FE model's own moving-frame steady state the run starts close to
// where it ends: the first check's change is small and the run stops far
// sooner than from rest, with the same answer. Measured at ξ = 0.02,
// v = 300 m/s, ω = 0 (two-node element): first bound 3.3e-5 of Φ, stop at
// 0.15 of the planned travel. The first check is judged against the one
// before it, a decay not yet seen: its bound is D ρ/(1 − ρ), ρ = e^{−σ Δt}
// over their spacing Δt. The bar on its change D, kGoodStart, is the stop's
// own default tolerance: a start this good needs no decay at all.
TEST(MovingFrameStart, StartsNearTheSteadyStateAndStopsSooner) {
  constexpr double kGoodStart = fem::kDefaultSteadyTol;
  MovingLoad L = load(0.0);
  L.v = 300;
  fem::FemOptions o = window5("newmark");
  o.stop = fem::StopRule::evidence;
  o.start = fem::Start::moving_frame;
  const auto fast = fem::run_moving_load(rail(0.02), L, o);
  o.start = fem::Start::rest;
  const auto rest = fem::run_moving_load(rail(0.02), L, o);
  ASSERT_TRUE(fast.steady.on_evidence);
  ASSERT_TRUE(rest.steady.on_evidence);
  ASSERT_FALSE(fast.steady.judged.empty());
  const auto& starts = fast.setup.checks.starts;
  ASSERT_GE(starts.size(), 2u);
  const double rho = std::exp(-fast.setup.checks.decay_rate * (starts[1] - starts[0]));
  const double first_change = fast.steady.judged.front()[1] * (1 - rho) / rho;
  EXPECT_LT(first_change, kGoodStart);
  EXPECT_EQ(fast.setup.layout.ramp, 0.0);
  EXPECT_LT(fast.steady.window_start, 0.5 * rest.steady.window_start);
  ::testing::Test::RecordProperty("first_change", sci(first_change));
  ::testing::Test::RecordProperty("travel_share",
                                  sci(fast.steady.window_start / fast.setup.t_sample));
  // Both within their bounds of the same steady state.
  for (int k = 0; k < 2; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LE(away_difference(fast, rest, k),
              (fast.steady.bound[i] + rest.steady.bound[i]) * (1 + kPlannedRunsShare))
        << k;
  }
}

// A load at rest (v = 0) starts in the FE's own harmonic steady state, (∗)
// without D: what the run changes is Newmark's period error over the first
// lag alone (measured 2e-5 of Φ on the paper's case at its ω).
TEST(MovingFrameStart, ALoadAtRestStartsInItsHarmonicSteadyState) {
  MovingLoad L = load(300.0);
  L.v = 0.0;
  fem::FemOptions o = window5("newmark");
  o.stop = fem::StopRule::evidence;
  const auto r = fem::run_moving_load(rail(0.02), L, o);
  EXPECT_EQ(r.setup.start, fem::Start::moving_frame);
  ::testing::Test::RecordProperty("first_bound", sci(r.steady.judged.front()[1]));
  ASSERT_FALSE(r.steady.judged.empty());
  EXPECT_LT(r.steady.judged.front()[1], fem::kDefaultSteadyTol);
}

TEST(MovingFrameStart, ARampIsRefusedWithIt) {
  fem::FemOptions o = window5("newmark");
  o.start = fem::Start::moving_frame;
  o.ramp = 0.01;
  test::expect_input_error([&] { fem::plan(rail(0.1), load(0.0), o); }, "fem.ramp");
  o.start = fem::Start::automatic;  // auto with a ramp given: from rest
  EXPECT_EQ(fem::plan(rail(0.1), load(0.0), o).start, fem::Start::rest);
}

// A graded beam's stop cannot pass before a start-up wave reflected at its
// junction is back (docs/fem.md, "Stop on evidence"). The automatic grading
// gives way to a uniform beam, which has no junction, where that one's
// earliest stop takes less work (noted); a given fem.coarse_factor is kept
// with its floor, and refused where the floor leaves the capped plan too
// few checks. ξ = 0.01, 900 m/s, ω = 0: graded by 4, no check passes before
// 0.33 s; the uniform beam's earliest stop takes 0.16 of that work. The
// buffers at the rule's level: the probe's (fem.buffer_level = auto) leave no
// room for a coarse zone here.
TEST(SteadyStop, AGradedBeamWaitsForItsJunctionOrGivesWayToAUniformOne) {
  MovingLoad L = load(0.0);
  L.v = 900;
  fem::FemOptions o = window5("newmark");
  o.buffer_level = fem::kBufferLevel;
  o.x1_min = -20;
  o.x1_max = 20;
  const auto uniform = fem::plan(rail(0.01), L, o);
  EXPECT_EQ(uniform.layout.coarse_length, 0.0);
  EXPECT_EQ(uniform.checks.earliest_pass, 0.0);
  EXPECT_EQ(uniform.stop, fem::StopRule::evidence);
  const auto* note = uniform.log.find(fem::PlanEntryKind::note, keys::kFemCoarseFactor);
  ASSERT_NE(note, nullptr);
  EXPECT_NE(note->text.find("a uniform beam has no junction"), std::string::npos) << note->text;
  o.coarse_factor = 4;  // given: kept, with its floor
  const auto graded = fem::plan(rail(0.01), L, o);
  ASSERT_GT(graded.layout.coarse_length, 0.0);
  EXPECT_GT(graded.checks.earliest_pass, 0.0);
  ASSERT_FALSE(graded.checks.starts.empty());
  EXPECT_GE(graded.checks.starts.back(), graded.checks.earliest_pass);
  o.work_limit = 6e9;  // the floor no longer fits: refused
  test::expect_input_error([&] { fem::plan(rail(0.01), L, o); }, "fem.work_limit");
}
