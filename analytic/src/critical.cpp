#include "tbeam/analytic/critical.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "tbeam/core/error.hpp"

namespace tbeam::analytic {
namespace {

/// A point (κ, Ω) on the dispersion curve P(κ, Ω) = 0 and the (v, ω) at which it
/// is a double root of P(κ; v, ω) (see header).
struct Tangency {
  double v, omega;
};

class Dispersion {
 public:
  explicit Dispersion(const Model& m) : md_(m), kAG_(m.kAG()), EI_(m.EI()) {}

  int branches() const { return md_.J > 0.0 ? 2 : 1; }

  /// Branch j, sign sigma of Ω; nullopt where Ω² ≤ 0 (no real frequency).
  std::optional<Tangency> at(double kappa, int j, int sigma) const {
    const double k2 = kappa * kappa;
    const double N = md_.N, m = md_.m, J = md_.J;
    const double ka = (kAG_ - N) * k2 + md_.ks;
    const double kb = EI_ * k2 + kAG_;
    // c0 = ka kb − kAG² κ², expanded so that the kAG² terms cancel exactly.
    const double c0 = EI_ * (kAG_ - N) * k2 * k2 + (md_.ks * EI_ - N * kAG_) * k2 + md_.ks * kAG_;
    double X, Aa, Bb;  // Ω², ka − mΩ², kb − JΩ²
    if (J == 0.0) {
      X = c0 / (m * kb);
      Bb = kb;
      Aa = kAG_ * kAG_ * k2 / Bb;
    } else {
      const double Bs = m * kb + J * ka;
      const double disc =
          std::sqrt((m * kb - J * ka) * (m * kb - J * ka) + 4.0 * m * J * kAG_ * kAG_ * k2);
      if (j == 0) {
        X = 2.0 * c0 / (Bs + disc);  // lower root without cancellation
        Bb = kb - J * X;             // well conditioned on the flexural branch
        Aa = kAG_ * kAG_ * k2 / Bb;  // from P = Aa Bb − kAG² κ² = 0
      } else {
        X = (Bs + disc) / (2.0 * m * J);
        Aa = ka - m * X;  // well conditioned on the shear branch
        Bb = (k2 == 0.0) ? kb - J * X : kAG_ * kAG_ * k2 / Aa;
      }
    }
    if (!(X > 0.0)) return std::nullopt;
    const double Omega = sigma * std::sqrt(X);
    // P_κ = 2κ T with the kAG² terms cancelled exactly; P_Ω = −2Ω(m Bb + J Aa).
    const double T = (kAG_ - N) * (EI_ * k2 - J * X) - N * kAG_ + EI_ * Aa;
    const double PO = -Omega * (m * Bb + J * Aa);
    if (PO == 0.0) return std::nullopt;
    const double v = kappa * T / PO;        // v = P_κ / P_Ω = −dΩ/dκ
    return Tangency{v, Omega + v * kappa};  // Ω = ω − vκ
  }

  double kappa_scale() const { return std::sqrt(std::sqrt(md_.ks / EI_)); }

 private:
  Model md_;
  double kAG_, EI_;
};

/// Brent's method on [a, b] with f(a) f(b) < 0, to round-off in x.
double brent(const std::function<double(double)>& f, double a, double b, double fa, double fb) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < 200; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 1e-300;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol || fb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > tol) ? d : (xm > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

// Scan: κ = κs sinh(u), u ∈ [−U, U], κ = 0 included. U reaches 1e4 κs, where the
// flexural branch's tangency speed is within 1e-7 of its asymptote.
constexpr int kScanHalf = 3000;
constexpr double kScanU = 9.90348755;  // asinh(1e4)
// Two roots closer than this (relative) are the same critical point found on two
// branches (e.g. ω = 0, where (κ, Ω) and (−κ, −Ω) give the same speed).
constexpr double kDuplicateTolerance = 1e-9;

std::vector<CriticalPoint> unique_sorted(std::vector<CriticalPoint> pts, bool by_v) {
  auto key = [by_v](const CriticalPoint& p) { return by_v ? p.v : p.omega; };
  std::sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  std::vector<CriticalPoint> out;
  for (const auto& p : pts) {
    if (!out.empty() && std::abs(key(p) - key(out.back())) <=
                            kDuplicateTolerance * std::max(std::abs(key(p)), 1e-300))
      continue;
    out.push_back(p);
  }
  return out;
}

}  // namespace

DispersionCurves::DispersionCurves(const Model& model) : model_(model) {
  validate(model);
  const Dispersion disp(model);
  const double ks = disp.kappa_scale();
  for (int j = 0; j < disp.branches(); ++j)
    for (int sigma : {+1, -1}) {
      std::vector<Sample> c;
      c.reserve(2 * kScanHalf + 1);
      for (int i = -kScanHalf; i <= kScanHalf; ++i) {
        const double kappa = ks * std::sinh(kScanU * i / kScanHalf);
        const auto t = disp.at(kappa, j, sigma);
        c.push_back(t ? Sample{kappa, t->v, t->omega, true} : Sample{kappa, 0.0, 0.0, false});
      }
      curves_.push_back(std::move(c));
      ids_.emplace_back(j, sigma);
    }
}

/// All κ where target(tangency(κ)) = 0 on every branch and sign: sign changes of
/// the cached samples, refined by Brent on the exact tangency function.
template <class Target>
std::vector<CriticalPoint> DispersionCurves::solve(const Target& target) const {
  const Dispersion disp(model_);
  std::vector<CriticalPoint> out;
  for (std::size_t c = 0; c < curves_.size(); ++c) {
    const auto [j, sigma] = ids_[c];
    auto F = [&, j = j, sigma = sigma](double kappa) {
      auto t = disp.at(kappa, j, sigma);
      return t ? target(*t) : std::numeric_limits<double>::quiet_NaN();
    };
    auto record = [&, j = j, sigma = sigma](double kappa) {
      auto t = disp.at(kappa, j, sigma);
      if (t) out.push_back({t->v, t->omega, kappa, j});
    };
    const auto& curve = curves_[c];
    for (std::size_t i = 0; i < curve.size(); ++i) {
      if (!curve[i].valid) continue;
      const double f = target(Tangency{curve[i].v, curve[i].omega});
      if (f == 0.0) record(curve[i].kappa);
      if (i == 0 || !curve[i - 1].valid) continue;
      const double fp = target(Tangency{curve[i - 1].v, curve[i - 1].omega});
      if (fp != 0.0 && f != 0.0 && (fp > 0) != (f > 0))
        record(brent(F, curve[i - 1].kappa, curve[i].kappa, fp, f));
    }
  }
  return out;
}

std::vector<CriticalPoint> DispersionCurves::critical_velocities(double omega) const {
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw InputError(
        "omega", fmt::format("must be finite and >= 0 (allowed range [0, inf)); got {}", omega));
  const double vmax = model_.limit_speed();
  auto pts = solve([omega](const Tangency& t) { return t.omega - omega; });
  std::vector<CriticalPoint> keep;
  for (const auto& p : pts)
    if (p.v > 0.0 && p.v < vmax) keep.push_back(p);
  return unique_sorted(keep, true);
}

std::vector<CriticalPoint> DispersionCurves::resonant_frequencies(double v,
                                                                  double omega_max) const {
  MovingLoad probe;
  probe.v = v;
  validate(model_, probe);
  auto pts = solve([v](const Tangency& t) { return t.v - v; });
  std::vector<CriticalPoint> keep;
  for (auto p : pts) {
    p.v = v;
    if (p.omega >= 0.0 && p.omega <= omega_max) keep.push_back(p);
  }
  return unique_sorted(keep, false);
}

namespace {

bool same_model(const Model& a, const Model& b) {
  return a.E == b.E && a.G == b.G && a.A == b.A && a.I == b.I && a.kappa == b.kappa && a.m == b.m &&
         a.J == b.J && a.N == b.N && a.ks == b.ks && a.cd == b.cd;
}

/// The curves of the model last asked about, per thread. They depend on the
/// model alone, and a sweep resolves thousands of points of one track where
/// only the load (or the damping, which the undamped curves leave out)
/// changes: the points then share one set of curves.
const DispersionCurves& curves_of(const Model& model) {
  thread_local std::optional<Model> last;
  thread_local std::optional<DispersionCurves> curves;
  if (!last || !same_model(*last, model)) {
    last.reset();  // if the construction throws, nothing stale is kept
    curves.emplace(model);
    last = model;
  }
  return *curves;
}

}  // namespace

std::vector<CriticalPoint> critical_velocities(const Model& model, double omega) {
  return curves_of(model).critical_velocities(omega);
}

std::vector<CriticalPoint> resonant_frequencies(const Model& model, double v, double omega_max) {
  return curves_of(model).resonant_frequencies(v, omega_max);
}

double lowest_resonant_frequency(const Model& model, double v) {
  const auto r = resonant_frequencies(model, v);
  if (r.empty())
    throw NumericalError(fmt::format(
        "no resonant frequency exists at v = {} m/s (above the constant-load critical velocity?)",
        v));
  return r.front().omega;
}

}  // namespace tbeam::analytic
