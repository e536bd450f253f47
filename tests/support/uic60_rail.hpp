// tests/support/uic60_rail.hpp — the paper's example (§7): a UIC60 rail, as
// the tests and benchmarks build it (the bundled cases/uic60_paper.toml is the
// same rail as a case file).
//
// A = 7.686e-3 m², I = 3.06e-5 m⁴, m = 60.34 kg/m, E = 2e11 Pa, k' = 0.2, ν = 0.3,
// G and J as printed (7.69e10 Pa, 0.241 kg m) or unrounded (E/(2(1+ν)), m I/A):
// the paper's quoted speeds and frequencies come out to their last digit with
// the unrounded ones (docs/theory.md).
#pragma once

#include "tbeam/core/model.hpp"

namespace tbeam {

enum class Moduli { printed, unrounded };

inline Model uic60_rail(Moduli moduli = Moduli::printed, double ks = 1.6e7, double xi = 0.0) {
  Model m;
  m.E = 2e11;
  m.A = 7.686e-3;
  m.I = 3.06e-5;
  m.kappa = 0.2;
  m.m = 60.34;
  m.G = moduli == Moduli::printed ? 7.69e10 : m.E / 2.6;
  m.J = moduli == Moduli::printed ? 0.241 : m.m * m.I / m.A;
  m.ks = ks;
  m.cd = m.cd_for_xi(xi);
  return m;
}

}  // namespace tbeam
