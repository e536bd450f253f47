// The study case shared by the convergence tests: the paper's rail (ξ = 0.1)
// under a constant 10 kN load at 200 m/s.
#pragma once

#include "uic60_rail.hpp"

namespace tbeam::test {

inline Model study_rail() {
  return uic60_rail(Moduli::printed, 1.6e7, 0.1);
}

inline MovingLoad constant_load() {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  return L;
}

}  // namespace tbeam::test
