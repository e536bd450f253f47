#include "observer.hpp"

#include <algorithm>
#include <cmath>

namespace tbeam::fem {

Observer::Observer(const Model& md, const MovingLoad& L, const FemOptions& o, const FemSetup& s,
                   const FeBeam& beam, History& history)
    : md_(md),
      o_(o),
      s_(s),
      beam_(beam),
      history_(history),
      x1_(window_points(o)),
      fit_(x1_.size(), L.omega),
      u_(beam.dofs()),
      filter_(wave_filter(o.wave_filter * s.layout.h)),
      monitor_(s, x1_, L.omega) {
  for (const TrainLoad& l : beam.loads()) offsets_.push_back(l.offset);
}

void Observer::operator()(double t, const double* u) {
  if (done_) return;
  const SteadyMonitor::Role role = monitor_.role(t);
  const bool histories = !o_.history_x.empty() || !o_.history_x1.empty();
  if (role == SteadyMonitor::Role::none && !histories) return;
  std::copy(u, u + beam_.dofs(), u_.data());
  record_histories(t);
  if (role == SteadyMonitor::Role::check) check_sample(t);
  if (role == SteadyMonitor::Role::final) final_sample(t);
}

void Observer::check_sample(double t) {
  const double xl = beam_.load_position(t);
  const auto& points = monitor_.points();
  // The quantities the final fit takes (fem.wave_filter's averages where it
  // applies): a check judges the window as it will be fitted, so the mesh's
  // short-wave noise, which the filter removes, is no floor of the checks.
  for (std::size_t i = 0; i < points.size(); ++i) {
    double q[4] = {0, 0, 0, 0};
    window_quantities(points[i], xl, q);
    monitor_.add_check(t, i, q);
  }
  monitor_.end_check_sample(t);
}

void Observer::final_sample(double t) {
  const double xl = beam_.load_position(t);
  if (o_.export_history) export_nodes(t, xl);
  for (std::size_t j = 0; j < x1_.size(); ++j) {
    double q[4] = {0, 0, 0, 0};
    window_quantities(j, xl, q);
    fit_.add(t, j, q);
  }
  done_ = monitor_.end_final_sample();
}

void Observer::window_quantities(std::size_t j, double xl, double* q) const {
  // At a load (x1 = 0, or a train's o_i) the front-side limit 0⁺, as in the closed form.
  const bool at_load = std::find(offsets_.begin(), offsets_.end(), x1_[j]) != offsets_.end();
  const double x = xl + x1_[j] + (at_load ? 1e-9 * s_.layout.h : 0.0);
  if (filter_.applies_at(x1_[j], offsets_)) {
    for (std::size_t i = 0; i < filter_.u.size(); ++i) {  // the kernel stays off the load
      double qi[4];
      quantities(x + filter_.sigma * filter_.u[i], qi);
      for (int k = 0; k < 4; ++k) q[k] += filter_.w[i] * qi[k];
    }
  } else {
    quantities(x, q);
  }
}

void Observer::quantities(double x, double* q) const {
  const auto all = beam_.quantities(beam_.field(u_, x));
  std::copy(all.begin(), all.end(), q);
}

std::vector<SteadyPoint> Observer::steady_state() const {
  std::vector<SteadyPoint> points;
  for (std::size_t j = 0; j < x1_.size(); ++j) {
    const auto q = fit_.result(j);
    points.push_back({x1_[j], q[0], q[1], q[2], q[3]});
  }
  return points;
}

void Observer::record_histories(double t) {
  if (o_.history_x.empty() && o_.history_x1.empty()) return;
  history_.t.push_back(t);
  history_.fixed.resize(o_.history_x.size());
  history_.moving.resize(o_.history_x1.size());
  for (std::size_t i = 0; i < o_.history_x.size(); ++i)
    history_.fixed[i].push_back(beam_.field(u_, o_.history_x[i]).w);
  for (std::size_t i = 0; i < o_.history_x1.size(); ++i)
    history_.moving[i].push_back(beam_.field(u_, beam_.load_position(t) + o_.history_x1[i]).w);
}

// The nodes within 4 node spacings of the window, at their fixed-frame x:
// node i of the line x = i h/p (a moving beam's fine nodes stand on it too).
void Observer::export_nodes(double t, double xl) {
  const double h = s_.layout.h / s_.layout.element_order;
  const long i0 = static_cast<long>(std::floor((xl + o_.x1_min) / h)) - 4;
  const long i1 = static_cast<long>(std::ceil((xl + o_.x1_max) / h)) + 4;
  for (long i = i0; i <= i1; ++i) {
    const int k = beam_.node_at(static_cast<double>(i) * h - beam_.origin());
    if (k >= 0) history_.nodes.push_back({t, static_cast<double>(i) * h, u_(2 * k), u_(2 * k + 1)});
  }
}

}  // namespace tbeam::fem
