// The order-of-accuracy gate on manufactured error series (exact power laws
// e = C r^p, and sums of two, whose orders are known in closed form).
#include <gtest/gtest.h>

#include <cmath>

#include "input_errors.hpp"
#include "tbeam/compare/order_gate.hpp"

using namespace tbeam::compare;
using tbeam::test::expect_input_error;

namespace {

const std::vector<double> kR = {0.32, 0.16, 0.08, 0.04};

std::vector<double> power_law(const std::vector<double>& r, double C, double p) {
  std::vector<double> e;
  for (double x : r) e.push_back(C * std::pow(x, p));
  return e;
}

/// Φ alone given, with errors `e`.
OrderGateResult judge_phi(const std::vector<double>& r, const std::vector<double>& e, double P) {
  std::array<std::vector<double>, kQuantities> errors;
  errors[0] = e;
  OrderGateOptions o;
  o.formal[0] = P;
  return judge_orders(r, errors, {true, false, false, false}, o);
}

}  // namespace

TEST(OrderGate, ASeriesAtItsFormalOrderPasses) {
  const auto g = judge_phi(kR, power_law(kR, 0.01, 2.0), 2.0);
  EXPECT_EQ(g.verdict, Verdict::pass) << g.reason;
  EXPECT_NEAR(g.q[0].observed, 2.0, 1e-12);
  EXPECT_EQ(g.q[0].range_first, 0u);  // every successive order equal: the whole series
}

TEST(OrderGate, AnOrderLostFailsNamingTheQuantityAndItsOrder) {
  const auto g = judge_phi(kR, power_law(kR, 0.025, 1.0), 2.0);
  EXPECT_EQ(g.verdict, Verdict::fail);
  EXPECT_NEAR(g.q[0].observed, 1.0, 1e-12);
  EXPECT_NE(g.reason.find("Phi"), std::string::npos) << g.reason;
  EXPECT_NE(g.reason.find("1.00"), std::string::npos) << g.reason;
}

TEST(OrderGate, TheBandIsTheDecision) {
  // p = 2 − 0.49 passes the default 0.5 band, 2 − 0.51 fails it.
  EXPECT_EQ(judge_phi(kR, power_law(kR, 1, 1.51), 2.0).verdict, Verdict::pass);
  EXPECT_EQ(judge_phi(kR, power_law(kR, 1, 1.49), 2.0).verdict, Verdict::fail);
}

TEST(OrderGate, APreAsymptoticSeriesCannotBeJudged) {
  // e = h² + 100 h⁴: successive orders 3.66, 3.12, 2.50, the finest two 0.62 apart.
  std::vector<double> e;
  for (double x : kR) e.push_back(x * x + 100 * std::pow(x, 4));
  const auto g = judge_phi(kR, e, 2.0);
  EXPECT_EQ(g.verdict, Verdict::cannot_judge);
  EXPECT_NE(g.reason.find("asymptotic"), std::string::npos) << g.reason;
}

TEST(OrderGate, TheRangeStartsWhereTheOrdersSettle) {
  // A coarse run far off the power law: the range is the three finest runs.
  std::vector<double> e = power_law(kR, 0.01, 2.0);
  e[0] *= 4;  // successive order 4.0 first, then 2, 2
  const auto g = judge_phi(kR, e, 2.0);
  EXPECT_EQ(g.verdict, Verdict::pass) << g.reason;
  EXPECT_EQ(g.q[0].range_first, 1u);
  EXPECT_NEAR(g.q[0].observed, 2.0, 1e-12);
}

TEST(OrderGate, TooFewRunsOrUnmeasurableErrorsCannotBeJudged) {
  const std::vector<double> two = {0.2, 0.1};
  EXPECT_EQ(judge_phi(two, power_law(two, 1, 2), 2).verdict, Verdict::cannot_judge);
  auto e = power_law(kR, 1, 2);
  e[3] = kOrderErrorFloor / 2;
  EXPECT_EQ(judge_phi(kR, e, 2).verdict, Verdict::cannot_judge);
  e[3] = std::nan("");
  EXPECT_EQ(judge_phi(kR, e, 2).verdict, Verdict::cannot_judge);
}

TEST(OrderGate, FailBeatsCannotJudgeAndUngivenQuantitiesAreNotJudged) {
  std::array<std::vector<double>, kQuantities> e;
  e[0] = power_law(kR, 1, 1.0);  // fails P = 2
  e[1] = {1, 1, 1, 1};           // no convergence, but Ψ is given no formal order
  e[2] = power_law(kR, 1, 2.0);
  e[3] = power_law(kR, 1, 2.0);
  OrderGateOptions o = parse_formal_orders("Phi=2,M=2", "--formal-order");
  const auto g = judge_orders(kR, e, {true, true, true, false}, o);
  EXPECT_EQ(g.verdict, Verdict::fail);
  EXPECT_FALSE(g.q[1].judged);  // Ψ: no formal order given
  EXPECT_FALSE(g.q[3].judged);  // V: not present
  EXPECT_EQ(g.q[2].verdict, Verdict::pass);
  // Nothing judged: cannot judge, never pass.
  EXPECT_EQ(
      judge_orders(kR, e, {false, false, false, false}, parse_formal_orders("2", "f")).verdict,
      Verdict::cannot_judge);
}

TEST(OrderGate, FormalOrdersAreParsedWithErrorsNamingTheFlag) {
  const auto all = parse_formal_orders("2", "--formal-order");
  for (const auto& f : all.formal) EXPECT_EQ(f, 2.0);
  const auto some = parse_formal_orders("Phi=2,V=1", "--formal-order");
  EXPECT_EQ(some.formal[0], 2.0);
  EXPECT_FALSE(some.formal[1].has_value());
  EXPECT_EQ(some.formal[3], 1.0);
  for (const char* bad : {"", "0", "-1", "11", "two", "Phi=2,Phi=3", "W=2", "Phi", "Phi=nan"})
    expect_input_error([&] { parse_formal_orders(bad, "--formal-order"); }, "--formal-order");
}

TEST(OrderGate, AnErrorAtItsRunsSteadinessFloorCannotBeJudged) {
  const auto e = power_law(kR, 0.01, 2.0);
  std::array<std::vector<double>, kQuantities> errors;
  errors[0] = e;
  OrderGateOptions o;
  o.formal[0] = 2.0;
  ErrorFloors floors;
  floors[0] = {std::nan(""), 0.0, e[2] / 2, e[3] * 1.01};  // the finest run's error below its floor
  const auto g = judge_orders(kR, errors, {true, false, false, false}, o, floors);
  EXPECT_EQ(g.verdict, Verdict::cannot_judge);
  EXPECT_NE(g.reason.find("steadiness floor"), std::string::npos) << g.reason;
  floors[0][3] = e[3] / 2;  // every error above its floor (NaN: not known)
  EXPECT_EQ(judge_orders(kR, errors, {true, false, false, false}, o, floors).verdict,
            Verdict::pass);
}

TEST(OrderGate, AStallIsNotAnOrder) {
  // e = 1e-2 h² + 3.5e-3: a dt study over a fixed mesh's error (successive
  // orders 0.27, 0.08, 0.02): cannot judge, not a fail at order 0.
  std::vector<double> e;
  for (double x : kR) e.push_back(1e-2 * x * x + 3.5e-3);
  const auto g = judge_phi(kR, e, 2.0);
  EXPECT_EQ(g.verdict, Verdict::cannot_judge);
  EXPECT_NE(g.reason.find("stalls"), std::string::npos) << g.reason;
}
