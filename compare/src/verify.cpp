#include "tbeam/compare/verify.hpp"

#include "tbeam/analytic/train_response.hpp"
#include "tbeam/compare/external.hpp"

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
  Series s = series_of(r.points);
  if (!r.setup.layout.train.empty()) {
    s.loads.clear();
    for (const TrainLoad& l : r.setup.layout.train) s.loads.push_back(l.offset);
  }
  return s;
}

Series closed_form(const Model& m, const MovingLoad& L, analytic::Formulation f,
                   const std::vector<double>& x1) {
  return from_points(analytic::MovingLoadSolution(m, L, f).sample(x1));
}

Series closed_form(const Model& m, const MovingLoad& L, const LoadTrain& train,
                   analytic::Formulation f, const std::vector<double>& x1) {
  if (train.single()) return closed_form(m, L, f, x1);
  Series s = from_points(analytic::TrainSolution(m, L, train, f).sample(x1));
  s.loads.clear();
  for (const TrainLoad& l : train.loads) s.loads.push_back(l.offset);
  return s;
}

const Series& reference_series(const Verification& v) {
  return v.reference == analytic::Formulation::paper ? v.paper : v.corrected;
}

Verification verify(const Model& m, const MovingLoad& L, const Series& fe, double h,
                    const GateOptions& g, analytic::Formulation reference,
                    const SteadyEvidence* steady) {
  return verify(m, L, LoadTrain{}, fe, h, g, reference, steady);
}

Verification verify(const Model& m, const MovingLoad& L, const LoadTrain& train, const Series& fe,
                    double h, const GateOptions& g, analytic::Formulation reference,
                    const SteadyEvidence* steady) {
  check(g);
  Verification v;
  v.reference = reference;
  v.h = h;
  v.fe = fe;
  v.corrected = closed_form(m, L, train, analytic::Formulation::corrected, fe.x1);
  v.paper = closed_form(m, L, train, analytic::Formulation::paper, fe.x1);
  const double exclude = g.exclude_elements * h;
  v.corrected_full = errors(fe, v.corrected, 0.0);
  v.corrected_away = errors(fe, v.corrected, exclude);
  v.paper_full = errors(fe, v.paper, 0.0);
  v.paper_away = errors(fe, v.paper, exclude);
  const bool paper = reference == analytic::Formulation::paper;
  v.full = paper ? v.paper_full : v.corrected_full;
  v.away = paper ? v.paper_away : v.corrected_away;
  v.other_full = paper ? v.corrected_full : v.paper_full;
  v.other_away = paper ? v.corrected_away : v.paper_away;
  SteadyEvidence evidence;
  if (steady) {
    evidence = *steady;
    evidence.decay_rate = m.cd / (2.0 * m.m);
  }
  v.gate = apply_gate(v.away, v.full, fe, reference_series(v), g, steady ? &evidence : nullptr);
  // The series as judged: a quantity left out by compare.quantities is absent.
  for (int k = 0; k < kQuantities; ++k) v.fe.present[k] = v.fe.present[k] && g.judged[k];
  return v;
}

}  // namespace tbeam::compare
