// An installed tbeam used as a library: Φ(0) of a case by the closed form, and
// a small history of "another code" (here the closed form sampled on nodes)
// judged by the gate. Prints Re Φ(0), Im Φ(0) round-trip exact, then the verdict;
// exits 0 on a pass.
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <iostream>

#include "tbeam/analytic/response.hpp"
#include "tbeam/compare/external.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/resolved_case.hpp"

int run(const char* case_path) {
  using namespace tbeam;
  const verify::ResolvedCase rc = verify::resolve(case_path, {});
  const analytic::MovingLoadSolution sol(rc.c.model, rc.load, rc.formulation);
  const auto at0 = sol.at(0.0);
  std::cout << format_exact(at0.Phi.real()) << ',' << format_exact(at0.Phi.imag()) << '\n';
  // w, θ at nodes every 5 cm over three load periods, 32 samples a period
  interop::ExternalHistory h;
  h.has_theta = true;
  const double T = 2 * M_PI / rc.load.omega, dx = 0.05;
  for (int k = 0; k <= 96; ++k) {
    const double t = k * T / 32;
    h.times.push_back(t);
    h.x.emplace_back(), h.w.emplace_back(), h.theta.emplace_back();
    for (double x = -4.0; x <= 14.0; x += dx) {
      const auto p = sol.at(x - rc.load.v * t);
      const std::complex<double> e = std::polar(1.0, rc.load.omega * t);
      h.x.back().push_back(x), h.w.back().push_back((p.Phi * e).real());
      h.theta.back().push_back((p.Psi * e).real());
    }
  }
  const auto x1 = std::vector<double>{-2.0, -1.5, -1.0, -0.5, 0.5, 1.0, 1.5, 2.0};
  compare::SteadyEvidence evidence;
  const auto fe = compare::extract_steady_state(h, rc.load, x1, 2, &evidence, 3 * dx);
  const auto v = compare::verify(rc.c.model, rc.load, fe, dx, verify::gate_options(rc.c),
                                 rc.formulation, &evidence);
  std::cout << compare::to_string(v.gate.verdict) << '\n';
  return v.gate.pass ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: consumer CASE\n"), 2;
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 3;
  }
}
