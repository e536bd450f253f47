#include "tbeam/compare/verify.hpp"

#include "tbeam/analytic/response.hpp"

namespace tbeam::compare {

Series closed_form(const Model& m, const MovingLoad& L, analytic::Formulation f,
                   const std::vector<double>& x1) {
  const analytic::MovingLoadSolution s(m, L, f);
  Series out;
  out.x1 = x1;
  for (auto& q : out.q) q.reserve(x1.size());
  for (double x : x1) {
    const auto p = s.at(x);
    out.q[0].push_back(p.Phi);
    out.q[1].push_back(p.Psi);
    out.q[2].push_back(p.M);
    out.q[3].push_back(p.V);
  }
  return out;
}

Series from_fem(const fem::FemResult& r) {
  Series s;
  for (const auto& p : r.points) {
    s.x1.push_back(p.x1);
    s.q[0].push_back(p.Phi);
    s.q[1].push_back(p.Psi);
    s.q[2].push_back(p.M);
    s.q[3].push_back(p.V);
  }
  return s;
}

Verification verify(const Model& m, const MovingLoad& L, const Series& fe, double h,
                    const GateOptions& g) {
  check(g);
  Verification v;
  v.h = h;
  v.fe = fe;
  v.corrected = closed_form(m, L, analytic::Formulation::corrected, fe.x1);
  v.paper = closed_form(m, L, analytic::Formulation::paper, fe.x1);
  const double exclude = g.exclude_elements * h;
  v.full = errors(fe, v.corrected, 0.0);
  v.away = errors(fe, v.corrected, exclude);
  v.paper_full = errors(fe, v.paper, 0.0);
  v.paper_away = errors(fe, v.paper, exclude);
  v.gate = apply_gate(v.away, v.full, fe, g);
  return v;
}

}  // namespace tbeam::compare
