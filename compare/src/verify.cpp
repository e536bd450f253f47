#include "tbeam/compare/verify.hpp"

namespace tbeam::compare {

namespace {

/// Any sequence of points with x1, Phi, Psi, M, V (closed form or FE) as a Series.
template <class Point>
Series series_of(const std::vector<Point>& points) {
  Series out;
  for (auto& q : out.q) q.reserve(points.size());
  for (const auto& p : points) {
    out.x1.push_back(p.x1);
    out.q[0].push_back(p.Phi);
    out.q[1].push_back(p.Psi);
    out.q[2].push_back(p.M);
    out.q[3].push_back(p.V);
  }
  return out;
}

}  // namespace

Series from_points(const std::vector<analytic::ResponsePoint>& points) {
  return series_of(points);
}

Series from_fem(const fem::FemResult& r) {
  return series_of(r.points);
}

Series closed_form(const Model& m, const MovingLoad& L, analytic::Formulation f,
                   const std::vector<double>& x1) {
  return from_points(analytic::MovingLoadSolution(m, L, f).sample(x1));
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
