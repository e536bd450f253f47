// Speed of the closed-form solver against its speed targets, and against the
// independent wavenumber integral at equal accuracy. Run:
//   build/bench/bench_analytic            (all, then a targets table)
// Numbers are machine-dependent; the table prints measured / target side by side.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"
#include "uic60_rail.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {

Model rail(double xi) {
  return uic60_rail(Moduli::printed, 1.6e7, xi);
}

std::vector<double> window401() {
  std::vector<double> x;
  for (int i = 0; i <= 400; ++i) x.push_back(-20.0 + 0.1 * i);
  return x;
}

MovingLoad paper_load() {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  L.omega = 391.5153701;
  return L;
}

void BM_StiffnessEvaluation(benchmark::State& state) {
  const Model m = rail(0.1);
  double v = 0.0, w = 0.0;
  for (auto _ : state) {
    v = v < 1000 ? v + 0.37 : 0.0;
    w = w < 2000 ? w + 1.3 : 0.0;
    auto K = stiffness(m, v, w, Formulation::corrected);
    benchmark::DoNotOptimize(K.det);
  }
  state.counters["evals/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StiffnessEvaluation);

void BM_Response401ClosedForm(benchmark::State& state) {
  const Model m = rail(0.1);
  const auto x = window401();
  for (auto _ : state) {
    MovingLoadSolution s(m, paper_load(), Formulation::corrected);
    auto r = s.sample(x);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_Response401ClosedForm)->Unit(benchmark::kMicrosecond);

void BM_Response401Wavenumber(benchmark::State& state) {
  // rel_tol 1e-11 gives ~3e-12 against the closed form: the closed form's own accuracy.
  const Model m = rail(0.1);
  const auto x = window401();
  for (auto _ : state) {
    auto r = wavenumber_integral(m, paper_load(), x);
    benchmark::DoNotOptimize(r.points.data());
  }
}
BENCHMARK(BM_Response401Wavenumber)->Unit(benchmark::kMillisecond);

void BM_WavenumberIntegralThroughput(benchmark::State& state) {
  // The summary's independent check at omega = 3e4 rad/s (401 points): its
  // peaks are too sharp to converge, so it runs until its budget. Stopped here
  // at a fixed 5e7 evaluation-points (wall-clock limit off), a deterministic
  // amount of work; the summary's own 2.5e8 is five times this.
  const Model m = rail(0.1);
  const auto x = window401();
  MovingLoad L = paper_load();
  L.omega = 3e4;
  WavenumberIntegralOptions o;
  o.max_work = 5e7;
  o.max_seconds = 1e9;
  for (auto _ : state) {
    try {
      auto r = wavenumber_integral(m, L, x, o);
      benchmark::DoNotOptimize(r.points.data());
    } catch (const NotChecked&) {
    }
  }
  state.counters["evaluation-points/s"] = benchmark::Counter(
      5e7 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WavenumberIntegralThroughput)->Unit(benchmark::kMillisecond);

void BM_CriticalVelocityMap50x200(benchmark::State& state) {
  for (auto _ : state) {
    std::size_t n = 0;
    for (int i = 0; i < 50; ++i) {
      Model m = rail(0.0);
      m.ks = 5e6 * std::pow(200.0, i / 49.0);  // 5e6 … 1e9
      const DispersionCurves curves(m);
      for (int j = 0; j < 200; ++j) n += curves.critical_velocities(10.0 * j).size();
    }
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_CriticalVelocityMap50x200)->Unit(benchmark::kMillisecond);

class Collect : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      seconds[r.benchmark_name()] = r.real_accumulated_time / static_cast<double>(r.iterations);
    }
  }
  std::map<std::string, double> seconds;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collect rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto t = [&](const char* n) { return rep.seconds.count(n) ? rep.seconds[n] : std::nan(""); };
  const double k = 1.0 / t("BM_StiffnessEvaluation");
  const double r = t("BM_Response401ClosedForm"), wi = t("BM_Response401Wavenumber");
  const double map = t("BM_CriticalVelocityMap50x200");
  std::printf("\n%-44s %14s %14s %10s\n", "target (issue 2)", "measured", "target", "ratio");
  std::printf("%-44s %14.3g %14s %10.2f\n", "K(v, omega) evaluations per second", k, ">= 1e6",
              k / 1e6);
  std::printf("%-44s %14.3g %14s %10.2f\n", "401-point response [ms]", r * 1e3, "<= 0.5",
              0.5e-3 / r);
  std::printf("%-44s %14.3g %14s %10.2f\n", "critical-velocity map 50 ks x 200 omega [s]", map,
              "<= 1", 1.0 / map);
  std::printf("%-44s %14.3g %14s %10s\n", "closed form / wavenumber integral speed-up", wi / r,
              "(report)", "");
  std::printf(
      "(ratio > 1 meets the target; equal accuracy: both ~3e-12 relative on the paper case)\n");
  benchmark::Shutdown();
  return 0;
}
