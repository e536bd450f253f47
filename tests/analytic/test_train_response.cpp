// A train's response: the closed form's superposition against the
// independent wavenumber integral with the train's load spectrum (reference:
// independent method), and a single train is the single load to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/train_response.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {

constexpr double kAgreement = test::kIntegralAgreement;  // rail.hpp, as for one load

struct TrainCase {
  const char* name;
  double v, omega_ratio, xi;
  std::vector<TrainLoad> loads;
};

// Bogie and car spacings of the order of a passenger coach's (2.5 m axles,
// 17.5 m between bogie centres); scales and phases not all alike, so that
// every term counts.
const TrainCase kTrains[] = {
    {"bogie at the paper's resonance", 200, 1.0, 0.1, {{0.0, 1.0, 0.0}, {-2.5, 1.0, 0.7}}},
    {"four axles, 300 m/s, 2 omega_r",
     300,
     2.0,
     0.1,
     {{0.0, 1.0, 0.0}, {-2.5, 0.9, -1.1}, {-17.5, 1.1, 2.0}, {-20.0, 1.0, 0.3}}},
    {"eight loads above v_cr, 600 m/s", 600, 0.0, 0.05, {}},
};

std::vector<TrainLoad> eight_loads() {
  std::vector<TrainLoad> t;
  for (int i = 0; i < 8; ++i)
    t.push_back({-2.5 * i - (i >= 4 ? 12.5 : 0.0), 1.0 + 0.05 * i, 0.4 * i * i});
  return t;
}

double worst_relative(const std::vector<ResponsePoint>& a, const std::vector<ResponsePoint>& b) {
  double worst = 0.0;
  for (int q = 0; q < 4; ++q) {
    double num = 0.0, den = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      const cplx av[4] = {a[j].Phi, a[j].Psi, a[j].M, a[j].V};
      const cplx bv[4] = {b[j].Phi, b[j].Psi, b[j].M, b[j].V};
      num = std::max(num, std::abs(av[q] - bv[q]));
      den = std::max(den, std::abs(bv[q]));
    }
    worst = std::max(worst, num / den);
  }
  return worst;
}

std::pair<Model, MovingLoad> setup(double v, double omega_ratio, double xi) {
  const Model m = test::rail(true, 1.6e7, xi);
  Model undamped = m;
  undamped.cd = 0;
  MovingLoad L;
  L.F0 = -1e4;
  L.M0 = 2e3;  // a couple too: M jumps at every load
  L.v = v;
  L.omega = omega_ratio * lowest_resonant_frequency(undamped, v);
  return {m, L};
}

std::vector<double> window() {
  std::vector<double> x;
  for (int i = -400; i <= 150; ++i) x.push_back(0.1 * i);  // every load, each at its 0⁺
  return x;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST(TrainResponse, SuperpositionAgreesWithTheTrainsWavenumberIntegral) {
  for (const auto& c : kTrains) {
    SCOPED_TRACE(c.name);
    const auto [m, L] = setup(c.v, c.omega_ratio, c.xi);
    LoadTrain t;
    t.loads = c.loads.empty() ? eight_loads() : c.loads;
    const auto x = window();
    const auto sum = TrainSolution(m, L, t, Formulation::corrected).sample(x);
    const auto integral = wavenumber_integral(m, L, t, x);
    const double e = worst_relative(sum, integral.points);
    EXPECT_LT(e, kAgreement);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", e);
    RecordProperty(std::string("agreement_") + std::to_string(t.loads.size()), text);
  }
}

// The train differs from its reference load alone (the check above could
// not pass with the train ignored on both sides): the second axle changes
// the deflection under the first by a finite share.
TEST(TrainResponse, TheTrainIsNotItsFirstLoad) {
  const auto [m, L] = setup(200, 1.0, 0.1);
  LoadTrain t;
  t.loads = kTrains[0].loads;
  const std::vector<double> x = {0.0, -2.5};
  const auto train = TrainSolution(m, L, t, Formulation::corrected).sample(x);
  const auto one = MovingLoadSolution(m, L, Formulation::corrected).sample(x);
  EXPECT_GT(std::abs(train[0].Phi - one[0].Phi), 0.05 * std::abs(one[0].Phi));
  // V jumps by the local load at each axle: s_i e^{iφ_i} F0 across o_i (eq 5's jump
  // condition, each term's own), so V's jump at -2.5 m is the second load's.
  const double eps = 1e-9;
  const auto side = TrainSolution(m, L, t, Formulation::corrected).sample({-2.5 - eps, -2.5});
  const cplx jump = side[1].V - side[0].V;
  const auto single_side = MovingLoadSolution(m, L, Formulation::corrected).sample({-eps, 0.0});
  const cplx single_jump = single_side[1].V - single_side[0].V;
  const cplx expected = std::polar(1.0, 0.7) * single_jump;
  EXPECT_LT(std::abs(jump - expected), 1e-6 * std::abs(single_jump));
}

TEST(TrainResponse, ASingleTrainIsTheSingleLoadToTheBit) {
  const auto [m, L] = setup(300, 2.0, 0.1);
  const auto x = window();
  const LoadTrain single = make_train({0.0}, {1.0}, {0.0});
  ASSERT_TRUE(single.single());
  const auto a = TrainSolution(m, L, single, Formulation::corrected).sample(x);
  const auto b = MovingLoadSolution(m, L, Formulation::corrected).sample(x);
  const auto wa = wavenumber_integral(m, L, single, x).points;
  const auto wb = wavenumber_integral(m, L, x).points;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const cplx qa[4] = {a[j].Phi, a[j].Psi, a[j].M, a[j].V},
               qb[4] = {b[j].Phi, b[j].Psi, b[j].M, b[j].V};
    const cplx wqa[4] = {wa[j].Phi, wa[j].Psi, wa[j].M, wa[j].V},
               wqb[4] = {wb[j].Phi, wb[j].Psi, wb[j].M, wb[j].V};
    for (int q = 0; q < 4; ++q) {
      EXPECT_TRUE(same_bits(qa[q].real(), qb[q].real()) && same_bits(qa[q].imag(), qb[q].imag()))
          << j << " " << q;
      EXPECT_TRUE(same_bits(wqa[q].real(), wqb[q].real()) &&
                  same_bits(wqa[q].imag(), wqb[q].imag()))
          << j << " " << q;
    }
  }
}
