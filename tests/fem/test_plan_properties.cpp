// The planner's stated properties, measured on its plans for random valid
// cases (plan_cases.hpp): what the mesh resolves, the phase error per step,
// the decay over the buffers and layers, the time grid's whole samples. The
// wave numbers are the PDE's (pde_wave_numbers), computed here, not the
// planner's own scales; the rules are docs/fem.md, "The planner's rules".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "plan/buffer_probe.hpp"
#include "plan/time_rules.hpp"
#include "plan_cases.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/plan.hpp"

using namespace tbeam;
using test::PlanCase;

namespace {

constexpr int kCases = 96;
constexpr double kRound = 1e-9;  // relative round-off allowed on a bound

/// The cases that plan; every refusal is reported, and few are allowed.
std::vector<std::pair<PlanCase, fem::FemSetup>> planned_cases() {
  std::vector<std::pair<PlanCase, fem::FemSetup>> out;
  for (const auto& c : test::random_plan_cases(kCases)) {
    try {
      out.emplace_back(c, fem::plan(c.model, c.load, c.options));
    } catch (const InputError& e) {
      ADD_FAILURE() << "a valid case was refused: " << e.field() << ": " << e.what();
    }
  }
  return out;
}

const std::vector<std::pair<PlanCase, fem::FemSetup>>& plans() {
  static const auto all = planned_cases();
  return all;
}

/// The documented elements-per-wave count: fem.elements_per_wave (60 order 1,
/// 36 node spacings otherwise) times (1 − 0.55²)/(1 − β²) above β = 0.55
/// (order 1) or its fourth root (orders ≥ 2), at most 16 before the root.
double documented_count(const PlanCase& c, int order) {
  const double given = c.options.elements_per_wave;
  const double base = !std::isnan(given) ? given : order == 1 ? 60.0 : 36.0;
  const double beta = c.load.v / c.model.shear_wave_speed();
  const double factor = std::clamp((1 - 0.55 * 0.55) / (1 - beta * beta), 1.0, 16.0);
  return base * (order == 1 ? factor : std::pow(factor, 0.25));
}

std::string fmt_counts(std::initializer_list<int> counts) {
  std::string out;
  for (int n : counts) out += (out.empty() ? "" : " ") + std::to_string(n);
  return out;
}

}  // namespace

namespace {

/// Element crossings per fitted window of plan `s` (fem.periods × v T / h).
double crossings_per_window(const PlanCase& c, const fem::FemSetup& s) {
  if (!(c.load.omega > 0)) return 0.0;
  return c.options.periods * 2 * M_PI / c.load.omega * c.load.v / s.layout.h;
}

/// Node spacings per shortest wave of plan `s`: at least fem.elements_per_wave,
/// at least the count the speed calls for, and not more unless at the 0.1 m cap
/// or made finer (by at most kMaxCrossingRefinement) to whole element crossings
/// per fitted window.
void expect_the_documented_count(const PlanCase& c, const fem::FemSetup& s) {
  const int order = s.layout.element_order;
  const double shortest = 2 * M_PI / test::largest_wave_number(c.model, c.load);
  const double per_wave = shortest / (s.layout.h / order);  // node spacings per shortest wave
  const double epw = !std::isnan(c.options.elements_per_wave) ? c.options.elements_per_wave
                     : order == 1                             ? 60.0
                                                              : 36.0;
  EXPECT_GE(per_wave, epw * (1 - kRound)) << "v = " << c.load.v;
  // ... and the count the speed calls for, not more unless capped or made finer
  const double wanted = documented_count(c, order);
  EXPECT_GE(per_wave, wanted * (1 - kRound)) << "v = " << c.load.v;
  const double most = std::max(wanted, shortest / 0.1);  // the 0.1 m cap's count
  if (per_wave > most * (1 + kRound)) {
    const double n = crossings_per_window(c, s);
    EXPECT_NEAR(n, std::round(n), 1e-9 * n) << "made finer, but not to whole crossings";
    EXPECT_LE(per_wave, most * fem::kMaxCrossingRefinement * (1 + kRound)) << "v = " << c.load.v;
  }
}

}  // namespace

TEST(PlanProperties, TheMeshKeepsTheElementsPerShortestWave) {
  ASSERT_GE(plans().size(), static_cast<std::size_t>(kCases));
  for (const auto& [c, s] : plans()) {
    const double beta = c.load.v / c.model.shear_wave_speed();
    EXPECT_EQ(s.layout.element_order, beta > fem::kOrderAnchor ? 2 : 1)
        << "v/c_shear = " << beta;  // automatic
    expect_the_documented_count(c, s);
    PlanCase two_node = c;  // the two-node element's rule at every speed
    two_node.options.element_order = 1;
    expect_the_documented_count(two_node, fem::plan(c.model, c.load, two_node.options));
  }
}

TEST(PlanProperties, FittedWindowsHoldWholeElementCrossingsUnlessThatCostsTooMuch) {
  int whole = 0, harmonic = 0;
  for (const auto& [c, s] : plans()) {
    const double n = crossings_per_window(c, s);
    if (!(n > 0) || !std::isnan(c.options.h)) continue;
    ++harmonic;
    if (std::abs(n - std::round(n)) <= 1e-9 * n) {
      ++whole;
      continue;
    }
    // not whole: one more crossing would make h finer than the rule allows
    EXPECT_TRUE(n < 1 || std::ceil(n) / n > fem::kMaxCrossingRefinement) << "crossings " << n;
  }
  EXPECT_GT(harmonic, kCases / 2);
  EXPECT_GT(whole, harmonic / 2) << "few windows hold whole crossings: " << whole;
}

TEST(PlanProperties, ChecksStartOnTheSamplesGrid) {
  // every check window's samples at the same phases of the sample grid, so
  // of a node crossing the sampling is synchronous with
  int checked = 0, finer = 0;
  for (const auto& [c, s] : plans()) {
    if (s.checks.starts.empty() || !(s.sample_dt >= s.dt)) continue;
    const double unit = std::round(s.sample_dt / s.dt);
    finer += unit > 1;
    for (const double t0 : s.checks.starts) {
      const double steps = t0 / s.dt;
      // t0 is (whole steps) × dt: its quotient is whole to the round-off of one product
      EXPECT_NEAR(std::remainder(steps, unit), 0.0, 1e-12 * steps) << "v = " << c.load.v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(finer, 0) << "no plan with several steps per sample: the grid is not tested";
  RecordProperty("plans_with_steps_finer_than_samples", std::to_string(finer));
}

TEST(PlanProperties, OutputsAscendAndHoldEveryChecksWindowAndFinalWindow) {
  // Checks are a window and a sample apart at least, so a check's final
  // window is the next check's window a sample earlier: the outputs hold
  // both, each time once, strictly ascending (the integrators observe in order).
  int overlapping = 0;
  for (const auto& [c, s] : plans()) {
    if (s.checks.starts.empty() || !(s.sample_dt > 0)) continue;
    fem::FemOptions o = c.options;
    const auto outputs = fem::planning::output_times(o, s);
    for (std::size_t i = 1; i < outputs.size(); ++i) {
      ASSERT_LT(outputs[i - 1], outputs[i]) << "v = " << c.load.v << ", output " << i;
    }
    const double window = s.checks.window, eps = 1e-6 * std::min(s.dt, s.sample_dt);
    const long samples = std::lround(window / s.sample_dt);
    for (std::size_t k = 0; k < s.checks.starts.size(); ++k) {
      const double t0 = s.checks.starts[k];
      if (k > 0) {
        EXPECT_GE(t0 - s.checks.starts[k - 1], window + s.sample_dt - eps);
        overlapping += t0 - s.checks.starts[k - 1] < 2 * window;
      }
      for (long j = 0; j < 2 * samples; ++j) {
        const double t = t0 + static_cast<double>(j) * s.sample_dt;
        const auto it = std::lower_bound(outputs.begin(), outputs.end(), t - eps);
        ASSERT_TRUE(it != outputs.end() && std::abs(*it - t) <= eps)
            << "check " << k << " sample " << j << " missing, v = " << c.load.v;
      }
    }
  }
  EXPECT_GT(overlapping, 0) << "no check's final window overlaps the next check: untested";
  RecordProperty("overlapping_check_pairs", std::to_string(overlapping));
}

TEST(PlanProperties, TheStepKeepsThePhaseErrorPerStep) {
  for (const auto& [c, s] : plans()) {
    const double hn = s.layout.h / s.layout.element_order, v = c.load.v, w = c.load.omega;
    const double xi = c.model.xi();
    EXPECT_LE(v * s.dt, hn / 4 * (1 + kRound)) << "4 steps per node crossing";
    // (ω dt)²/12 within that of 64 steps per period, scaled by ξ/0.1 below ξ = 0.1
    const double damping = std::clamp(xi / 0.1, 0.05, 1.0);
    if (w > 0) {
      EXPECT_LE(std::pow(w * s.dt, 2) / 12,
                std::pow(2 * M_PI / 64, 2) / 12 * damping * (1 + kRound))
          << "xi = " << xi;
    }
    if (s.layout.element_order > 1) {  // the shortest wave's fixed-frame phase per step
      EXPECT_LE(test::largest_wave_number(c.model, c.load) * v * s.dt,
                fem::kPhasePerStep * (1 + kRound));
    }
  }
}

TEST(PlanProperties, BuffersAndTravelReachTheStatedDecay) {
  for (const auto& [c, s] : plans()) {
    const auto& b = s.layout;
    const double rear = b.x_start - b.absorb_length;
    const bool moving = b.shift_elements > 0;
    const double run = moving ? (b.shift_elements + 1) * b.h : c.load.v * s.t_end;
    const double front = b.length - fem::front_layer_length(b) - (b.x_start + run);
    const double decay_rear = test::slowest_decay(c.model, c.load, false);
    const double decay_front = test::slowest_decay(c.model, c.load, true);
    ASSERT_GT(decay_rear, 1e-9);  // damped cases: both sides decay
    ASSERT_GT(decay_front, 1e-9);
    EXPECT_EQ(s.buffer_level, fem::kBufferLevel);  // given (plan_cases.hpp): the rule's
    EXPECT_TRUE(std::isnan(s.buffer_probe[0]));    // and nothing probed
    EXPECT_NEAR(rear, s.buffer_rear, 1e-9 * rear);
    EXPECT_LE(front, s.buffer_front + b.h * (1 + kRound));  // the length on whole elements
    EXPECT_LE(std::exp(-decay_rear * rear), fem::kBufferLevel * (1 + kRound));
    EXPECT_LE(std::exp(-decay_front * front), fem::kBufferLevel * (1 + kRound));
    EXPECT_GE(rear, -c.options.x1_min + 2 - kRound);
    EXPECT_GE(front, c.options.x1_max + 2 - kRound);
    // transients e^{−c_d t/2m} decayed by the start of sampling
    const double sigma = c.model.cd / (2 * c.model.m);
    EXPECT_LE(std::exp(-sigma * s.t_sample), fem::kDecayLevel * (1 + kRound));
  }
}

TEST(PlanProperties, EachAbsorbingLayerAttenuatesByTheStatedFactor) {
  // e^{−∫a dx/(2c)} ≤ 1e-6 across each layer for waves up to the shear-wave
  // speed c, ∫ by Simpson's rule on a(x) = a_max s³ (exact for cubics).
  for (const auto& [c, s] : plans()) {
    const auto& b = s.layout;
    auto integral = [&](double x0, double x1) {
      const int n = 2000;
      const double dx = (x1 - x0) / n;
      double sum = fem::absorbing_rate(b, x0) + fem::absorbing_rate(b, x1);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * fem::absorbing_rate(b, x0 + i * dx);
      return sum * dx / 3;
    };
    const double cs = c.model.shear_wave_speed();
    EXPECT_LE(std::exp(-integral(0, b.absorb_length) / (2 * cs)), 1e-6 * (1 + 1e-6));
    EXPECT_LE(std::exp(-integral(b.length - fem::front_layer_length(b), b.length) / (2 * cs)),
              1e-6 * (1 + 1e-6));
  }
}

TEST(PlanProperties, TheTimeGridHoldsWholeSamplesPerPeriod) {
  for (const auto& [c, s] : plans()) {
    const double w = c.load.omega, hn = s.layout.h / s.layout.element_order;
    ASSERT_GT(s.sample_dt, 0.0);
    if (w > 0) {
      EXPECT_NEAR(s.samples_per_period * s.sample_dt, 2 * M_PI / w, 1e-12 * 2 * M_PI / w);
    }
    if (w > 0 && c.options.samples_per_period == 0) {  // automatic: ≥ 32, 16 per node crossing
      EXPECT_GE(s.samples_per_period, 32);
      if (s.samples_per_period < 4096) {
        EXPECT_LE(c.load.v * s.sample_dt, hn / 16 * (1 + kRound));
      }
    }
    const double per_sample = s.sample_dt / s.dt;
    EXPECT_NEAR(per_sample, std::round(per_sample), 1e-9 * per_sample);
    EXPECT_NEAR(s.t_sample / s.dt, std::round(s.t_sample / s.dt), 1e-9 * s.t_sample / s.dt);
    const int samples = c.options.periods * s.samples_per_period;
    EXPECT_NEAR(s.t_end, s.t_sample + (samples - 1) * s.sample_dt, 1e-12 * s.t_end);
  }
}

TEST(PlanProperties, NotesAndWarningsAreTheLogs) {
  for (const auto& [c, s] : plans()) {
    EXPECT_EQ(s.notes, s.log.texts(fem::PlanEntryKind::note));
    EXPECT_EQ(s.warnings, s.log.texts(fem::PlanEntryKind::warning));
    for (const auto& e : s.log.entries()) EXPECT_FALSE(e.key.empty()) << e.text;
    // the automatic integrator says why, under its key
    const auto* why = s.log.find(fem::PlanEntryKind::note, "fem.integrator");
    EXPECT_EQ(why != nullptr, c.options.integrator == fem::Integrator::automatic);
  }
}

// At speed the plan grades the rear and shortens the front layer (only waves
// faster than the load reach a moving beam's front end); above the order
// anchor its element is the three-node one, on a graded beam whose zones hold
// 2 (coarse + fine) + 1 nodes. (Planned travels, as a study's runs: a stop on
// evidence may give the grading up for its junction's reflection,
// SteadyStop.AGradedBeamWaitsForItsJunctionOrGivesWayToAUniformOne.)
TEST(PlanProperties, AtSpeedTheRearIsGradedAndTheFrontLayerShort) {
  const Model m = test::plan_rail(1.6e7, 0.1);
  for (double v : {500.0, 700.0, 1000.0, 1300.0}) {
    fem::FemOptions o;
    o.stop = fem::StopRule::planned;
    o.buffer_level = fem::kBufferLevel;  // the probe's shorter buffers may leave no room
    const fem::FemSetup s = fem::plan(m, test::plan_load(v, 0.0), o);
    const bool fast = v / m.shear_wave_speed() > fem::kOrderAnchor;
    EXPECT_EQ(s.layout.element_order, fast ? 2 : 1) << v;
    if (!fast) continue;
    EXPECT_GE(s.layout.coarse_factor, 2) << v;
    EXPECT_GT(s.layout.coarse_length, 0.0) << v;
    EXPECT_GT(s.layout.absorb_length_front, 0.0) << v;
    EXPECT_LT(s.layout.absorb_length_front, s.layout.absorb_length) << v;
    EXPECT_EQ(fem::layout_nodes(s.layout) % 2, 1) << v;
  }
  // the two-node element's rule at 1000 m/s grades the rear too
  fem::FemOptions o;
  o.stop = fem::StopRule::planned;
  o.buffer_level = fem::kBufferLevel;
  o.element_order = 1;
  const fem::FemSetup s = fem::plan(m, test::plan_load(1000.0, 0.0), o);
  EXPECT_GE(s.layout.coarse_factor, 2);
  EXPECT_GT(s.layout.coarse_length, 0.0);
  EXPECT_LT(s.layout.absorb_length_front, s.layout.absorb_length);
}

// fem.buffer_level = auto on the random moving beams small enough to probe in
// a unit test (buffers and layers at kBufferLevel ≤ 400 m): the level taken
// is the rule's or one the probe tried and found within its bound
// (kProbeShare of the stop's: Φ, Ψ fem.steady_tol, M, V 10 × it), the
// buffers reach it, and they are no longer than the rule's.
TEST(PlanProperties, ProbedBuffersReachTheirLevelWithinTheProbesBound) {
  const auto cases = test::with_probed_buffers(test::random_plan_cases(kCases), 400.0);
  ASSERT_GE(cases.size(), 10u);
  int shorter = 0;
  for (const auto& c : cases) {
    const fem::FemSetup s = fem::plan(c.model, c.load, c.options);
    fem::FemOptions rule_options = c.options;
    rule_options.buffer_level = fem::kBufferLevel;
    const fem::FemSetup rule = fem::plan(c.model, c.load, rule_options);
    const double level = s.buffer_level;
    EXPECT_TRUE(level == fem::kBufferLevel ||
                std::count(std::begin(fem::planning::kProbeLevels),
                           std::end(fem::planning::kProbeLevels), level) == 1)
        << level;
    const double tol = fem::kDefaultSteadyTol;  // the random cases' fem.steady_tol
    if (!std::isnan(s.buffer_probe[0])) {
      for (int k = 0; k < 4; ++k) {
        EXPECT_LE(s.buffer_probe[static_cast<std::size_t>(k)],
                  fem::planning::kProbeShare * (k < 2 ? tol : fem::kForceSteadyFactor * tol))
            << k;
      }
    }
    EXPECT_LE(std::exp(-test::slowest_decay(c.model, c.load, false) * s.buffer_rear),
              level * (1 + kRound));
    EXPECT_LE(std::exp(-test::slowest_decay(c.model, c.load, true) * s.buffer_front),
              level * (1 + kRound));
    EXPECT_LE(s.buffer_rear, rule.buffer_rear * (1 + kRound));
    EXPECT_LE(s.buffer_front, rule.buffer_front * (1 + kRound));
    shorter += s.buffer_rear < rule.buffer_rear;
  }
  EXPECT_GE(shorter, 3);  // the probe shortens some of them
  RecordProperty("cases_shorter", std::to_string(cases.size()) + " " + std::to_string(shorter));
}

// The random cases reach every branch the properties above are about.
TEST(PlanProperties, TheCasesCoverTheRules) {
  int order2 = 0, fixed = 0, graded = 0, steady = 0, given = 0, short_front = 0, period = 0,
      crossing = 0;
  for (const auto& [c, s] : plans()) {
    // the step set by the load period (T/64, scaled at low damping), not the samples
    const double damping = std::sqrt(std::clamp(c.model.xi() / 0.1, 0.05, 1.0));
    period += c.load.omega > 0 && s.dt > 0.99 * 2 * M_PI / c.load.omega / 64 * damping;
    // the step set by the node crossing (a quarter of it), not the samples
    crossing += s.dt > 0.99 * s.layout.h / s.layout.element_order / (4 * c.load.v);
    order2 += s.layout.element_order == 2;
    fixed += s.layout.shift_elements == 0;
    graded += s.layout.coarse_length > 0;
    steady += c.load.omega == 0;
    given += !std::isnan(c.options.elements_per_wave);
    short_front += s.layout.absorb_length_front > 0;
  }
  for (int n : {order2, fixed, graded, steady, given, short_front, period, crossing})
    EXPECT_GE(n, 3);
  RecordProperty("cases", std::to_string(plans().size()));
  RecordProperty("order2_fixed_graded_steady_given_shortfront_period_crossing",
                 fmt_counts({order2, fixed, graded, steady, given, short_front, period, crossing}));
}
