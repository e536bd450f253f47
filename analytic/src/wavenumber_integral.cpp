#include "tbeam/analytic/wavenumber_integral.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"

namespace tbeam::analytic {
namespace {

using Poly = std::vector<cplx>;  // ascending coefficients in κ

Poly mul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}
Poly add(const Poly& a, const Poly& b, cplx sb = 1.0) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += sb * b[i];
  return r;
}
Poly scale(const Poly& a, cplx s) {
  Poly r = a;
  for (auto& x : r) x *= s;
  return r;
}

/// p̃(u) = u^d p(κ(u)), κ(u) = i(λu − 1)/u, d = nominal degree of p.
Poly to_u(const Poly& p, int d, double lambda) {
  const cplx I(0.0, 1.0);
  Poly r(static_cast<std::size_t>(d) + 1, 0.0);
  const Poly lin = {-1.0, lambda};  // (λu − 1)
  Poly pw = {1.0};                  // (λu − 1)^k
  cplx ik = 1.0;                    // i^k
  for (int k = 0; k <= d; ++k) {
    if (k < static_cast<int>(p.size()) && p[static_cast<std::size_t>(k)] != cplx(0.0)) {
      // a_k i^k (λu − 1)^k u^{d−k}
      for (std::size_t j = 0; j < pw.size(); ++j)
        r[j + static_cast<std::size_t>(d - k)] += p[static_cast<std::size_t>(k)] * ik * pw[j];
    }
    pw = mul(pw, lin);
    ik *= I;
  }
  return r;
}

/// First `n` Taylor coefficients of a(u)/b(u), b(0) ≠ 0.
Poly series_divide(const Poly& a, const Poly& b, int n) {
  Poly q(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    cplx s = k < static_cast<int>(a.size()) ? a[static_cast<std::size_t>(k)] : 0.0;
    for (int j = 1; j <= k && j < static_cast<int>(b.size()); ++j)
      s -= b[static_cast<std::size_t>(j)] * q[static_cast<std::size_t>(k - j)];
    q[static_cast<std::size_t>(k)] = s / b[0];
  }
  return q;
}

cplx eval(const Poly& p, cplx x) {
  cplx r = 0.0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) r = r * x + *it;
  return r;
}

constexpr int kQ = 4;  // Φ, Ψ, M, V

// QUADPACK qk15 nodes and weights.
constexpr double kXgk[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr double kWgk[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975,
                           0.417959183673469387755102040816327};

class Integrand {
 public:
  Integrand(const Model& md, const MovingLoad& L, int T) : T_(T) {
    const cplx I(0.0, 1.0);
    const double v = L.v, w = L.omega;
    const double S = md.kAG() - md.N - md.m * v * v;
    const double B = md.EI() - v * v * md.J;
    kAG_ = md.kAG();
    kN_ = md.kAG() - md.N;
    EI_ = md.EI();
    F0_ = L.F0;
    M0_ = L.M0;
    // Fourier transform of eqs (5)–(6), ∂/∂x1 → iκ, ∂/∂t → iω.
    a11_ = {cplx(md.ks - md.m * w * w, w * md.cd), cplx(2.0 * md.m * w * v, -md.cd * v), S};
    a22_ = {kAG_ - md.J * w * w, 2.0 * md.J * w * v, B};
    a12_ = {0.0, I * kAG_};
    a21_ = {0.0, -I * kAG_};
    const Poly det = add(mul(a11_, a22_), mul(a12_, a21_), -1.0);
    // Root-modulus scale of det (a bound of Fujiwara type), used as λ.
    lambda_ = 0.0;
    for (int k = 0; k < 4; ++k)
      lambda_ = std::max(
          lambda_, std::pow(std::abs(det[static_cast<std::size_t>(k)] / det[4]), 1.0 / (4 - k)));
    const Poly nphi = add(scale(a22_, F0_), scale(a12_, M0_), -1.0);
    const Poly npsi = add(scale(a11_, M0_), scale(a21_, F0_), -1.0);
    const Poly ik = {0.0, I};
    const Poly nm = scale(mul(ik, npsi), EI_);
    const Poly nv = add(scale(npsi, kAG_), scale(mul(ik, nphi), kN_), -1.0);
    const Poly dt = to_u(det, 4, lambda_);
    const Poly* num[kQ] = {&nphi, &npsi, &nm, &nv};
    const int deg[kQ] = {2, 2, 3, 3};
    for (int q = 0; q < kQ; ++q) {
      const Poly nt = to_u(*num[q], deg[q], lambda_);
      const Poly s = series_divide(nt, dt, T_);
      c_[q].assign(static_cast<std::size_t>(T_) + 1, 0.0);  // c_n, n = 0..T
      const int shift = 4 - deg[q];
      for (int n = 0; n + shift <= T_; ++n)
        c_[q][static_cast<std::size_t>(n + shift)] = s[static_cast<std::size_t>(n)];
    }
  }

  double lambda() const { return lambda_; }

  /// The train's load spectrum Σ s_i e^{iφ_i} e^{−iκ o_i}: the transform of
  /// its loads relative to the reference load's (core/train.hpp).
  static cplx spectrum(const std::vector<TrainLoad>& loads, double kappa) {
    cplx s = 0.0;
    for (const auto& l : loads) s += l.scale * std::polar(1.0, l.phase - kappa * l.offset);
    return s;
  }

  /// Remainders r_q(κ) = R_q(κ) − Σ c_n uⁿ.
  std::array<cplx, kQ> remainder(double kappa) const {
    const cplx I(0.0, 1.0);
    const cplx A11 = eval(a11_, kappa), A22 = eval(a22_, kappa);
    const cplx A12 = I * kAG_ * kappa, A21 = -A12;
    const cplx det = A11 * A22 - A12 * A21;
    const cplx phi = (A22 * F0_ - A12 * M0_) / det;
    const cplx psi = (A11 * M0_ - A21 * F0_) / det;
    const std::array<cplx, kQ> R = {phi, psi, EI_ * I * kappa * psi,
                                    kAG_ * psi - kN_ * I * kappa * phi};
    const cplx u = 1.0 / cplx(lambda_, kappa);
    std::array<cplx, kQ> r;
    for (int q = 0; q < kQ; ++q) {
      cplx model = 0.0, un = u;
      for (int n = 1; n <= T_; ++n, un *= u) model += c_[q][static_cast<std::size_t>(n)] * un;
      r[static_cast<std::size_t>(q)] = R[static_cast<std::size_t>(q)] - model;
    }
    return r;
  }

  /// Closed-form inverse of the subtracted series at x (x = 0: the 0⁺ limit).
  cplx model_inverse(int q, double x) const {
    if (x < 0.0) return 0.0;
    cplx s = 0.0;
    double term = 1.0;  // x^{n−1}/(n−1)!
    for (int n = 1; n <= T_; ++n) {
      s += c_[q][static_cast<std::size_t>(n)] * term;
      term *= x / n;
    }
    return s * std::exp(-lambda_ * x);
  }

 private:
  int T_;
  double kAG_, kN_, EI_, F0_, M0_, lambda_;
  Poly a11_, a22_, a12_, a21_;
  std::array<Poly, kQ> c_;
};

}  // namespace

WavenumberIntegralResult wavenumber_integral(const Model& model, const MovingLoad& load,
                                             const std::vector<double>& x1,
                                             const WavenumberIntegralOptions& opt) {
  return wavenumber_integral(model, load, LoadTrain{}, x1, opt);
}

WavenumberIntegralResult wavenumber_integral(const Model& model, const MovingLoad& load,
                                             const LoadTrain& train, const std::vector<double>& x1,
                                             const WavenumberIntegralOptions& opt) {
  validate(model, load);
  if (!(model.cd > 0.0))
    throw InputError(keys::kFoundationCd,
                     "the wavenumber integral needs damping > 0 (poles on the real axis "
                     "otherwise); allowed range (0, inf)");
  if (opt.series_terms < 2 || opt.series_terms > 16)
    throw InputError("series_terms", "allowed range [2, 16]");
  const Integrand F(model, load, opt.series_terms);
  const double lambda = F.lambda();
  const std::size_t nx = x1.size();
  // A train: the spectrum multiplies the remainder, and the closed-form tail
  // is each load's, shifted to it and weighted (single load: neither).
  const std::vector<TrainLoad> loads = train.members();
  const bool single = train.single();
  double weight = 0.0;  // Σ |s_i| ≥ |spectrum|
  for (const auto& l : loads) weight += std::abs(l.scale);
  const auto tail = [&](int q, double x) {
    if (single) return F.model_inverse(q, x);
    cplx s = 0.0;
    for (const auto& l : loads)
      s += l.scale * std::polar(1.0, l.phase) * F.model_inverse(q, x - l.offset);
    return s;
  };
  double xmax = 0.0;
  for (double x : x1)
    for (const auto& l : loads) xmax = std::max(xmax, std::abs(x - l.offset));

  WavenumberIntegralResult res;
  // Per-quantity scale: max |model part| + (1/2π)∫|r| (a crude trapezoid in
  // κ = λ sinh t): together an upper bound of max_x |q(x)|.
  std::array<double, kQ> sc{};
  for (std::size_t j = 0; j < nx; ++j)
    for (int q = 0; q < kQ; ++q) sc[q] = std::max(sc[q], std::abs(tail(q, x1[j])));
  {
    constexpr int n = 4000;
    constexpr double tmax = 12.0;
    const double dt = 2.0 * tmax / n;
    for (int i = 0; i <= n; ++i) {
      const double t = -tmax + i * dt;
      const double kappa = lambda * std::sinh(t);
      const auto r = F.remainder(kappa);
      const double jac = weight * lambda * std::cosh(t) * dt / (2.0 * M_PI);
      for (int q = 0; q < kQ; ++q) sc[q] += std::abs(r[static_cast<std::size_t>(q)]) * jac;
    }
    res.evaluations += n + 1;
  }
  for (int q = 0; q < kQ; ++q)
    if (!(sc[q] > 0.0)) sc[q] = 1.0;  // quantity identically zero (e.g. no load of that kind)
  res.scale = sc[0];

  // Cut-off: the tail beyond K is ≈ |r(K)| K / T; ask for a tenth of the tolerance.
  double K = 4.0 * lambda;
  for (int it = 0; it < 60; ++it, K *= 1.5) {
    const auto rp = F.remainder(K), rm = F.remainder(-K);
    double worst = 0.0;
    for (int q = 0; q < kQ; ++q)
      worst = std::max(worst, weight * (std::abs(rp[q]) + std::abs(rm[q])) * K / opt.series_terms /
                                  (2.0 * M_PI) / sc[q]);
    if (worst < 0.1 * opt.rel_tol) break;
  }
  res.cutoff = K;

  // Adaptive GK15 with a local criterion: accept [a, b] when its normalised
  // error estimate is ≤ rel_tol (b − a)/(2K); the accepted errors then sum to
  // ≤ rel_tol. Accepted intervals are added at once (no storage).
  std::vector<cplx> total(kQ * nx, 0.0), k15(kQ * nx), g7(kQ * nx);
  std::vector<cplx> ex(nx);
  struct Interval {
    double a, b;
    int depth;
  };
  std::vector<Interval> stack;
  const double period = 2.0 * M_PI / std::max(xmax, 1.0 / lambda);
  const int n0 = static_cast<int>(std::min(1e6, std::ceil(2.0 * K / (2.0 * period)))) + 16;
  for (int i = n0 - 1; i >= 0; --i)
    stack.push_back({-K + 2.0 * K * i / n0, -K + 2.0 * K * (i + 1) / n0, 0});
  const double budget_per_length = opt.rel_tol / (2.0 * K);
  // e^{iκ x_j} for every x_j: on a uniform grid (a range's), exact every
  // kPhaseRestart points and by powers of the step's factor e^{iκ Δx} in
  // between, which replaces most of the sin/cos (the integral's main cost) by
  // complex products at a phase error of < kPhaseRestart ulp (plus the grid's
  // own rounding, κ·ulp(x_j)); elsewhere each one exactly.
  constexpr std::size_t kPhaseRestart = 16;
  bool uniform = nx >= 3;
  const double dx = uniform ? (x1[nx - 1] - x1[0]) / static_cast<double>(nx - 1) : 0.0;
  // uniform: each x_j within 8 ulp of x_0 + j Δx, so the phase differs from
  // κ x_j's by no more than the rounding of that product itself
  const double grid_ulp = 8.0 * std::numeric_limits<double>::epsilon() * std::max(xmax, 1e-300);
  for (std::size_t j = 0; uniform && j < nx; ++j)
    uniform = std::abs(x1[j] - (x1[0] + static_cast<double>(j) * dx)) <= grid_ulp;
  auto phases = [&](double kappa, std::vector<cplx>& e) {
    if (!uniform) {
      for (std::size_t j = 0; j < nx; ++j) e[j] = std::polar(1.0, kappa * x1[j]);
      return;
    }
    // pw[k] = e^{iκ k Δx}, k < kPhaseRestart, by repeated products; then
    // e_j = e_{j0} pw[j − j0] with each j0 = multiple of kPhaseRestart exact.
    std::array<double, kPhaseRestart> pr, pi;
    pr[0] = 1.0, pi[0] = 0.0;
    const cplx step = std::polar(1.0, kappa * dx);
    for (std::size_t k = 1; k < kPhaseRestart; ++k) {
      pr[k] = pr[k - 1] * step.real() - pi[k - 1] * step.imag();
      pi[k] = pr[k - 1] * step.imag() + pi[k - 1] * step.real();
    }
    for (std::size_t j0 = 0; j0 < nx; j0 += kPhaseRestart) {
      const cplx base = std::polar(1.0, kappa * (x1[0] + static_cast<double>(j0) * dx));
      const double br = base.real(), bi = base.imag();
      const std::size_t n = std::min(kPhaseRestart, nx - j0);
      for (std::size_t k = 0; k < n; ++k)
        e[j0 + k] = cplx(br * pr[k] - bi * pi[k], br * pi[k] + bi * pr[k]);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  auto over_budget = [&](long evaluations) {
    const double work = static_cast<double>(evaluations) * static_cast<double>(nx);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (evaluations > opt.max_evaluations || work > opt.max_work || seconds > opt.max_seconds)
      throw NotChecked(fmt::format(
          "the wavenumber integral stopped at its budget after {} evaluations × {} points in "
          "{:.1f} s (limits {} evaluations, {:g} evaluation-points, {:g} s) at v = {} m/s, "
          "omega = {} rad/s, xi = {:.3g}: the integrand's peaks are too sharp or too many for "
          "this x1 window (fewer --x1 points or more damping make it cheaper)",
          evaluations, nx, seconds, opt.max_evaluations, opt.max_work, opt.max_seconds, load.v,
          load.omega, model.xi()));
  };
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    const double c = 0.5 * (iv.a + iv.b), h = 0.5 * (iv.b - iv.a);
    std::fill(k15.begin(), k15.end(), cplx(0.0));
    std::fill(g7.begin(), g7.end(), cplx(0.0));
    for (int node = 0; node < 15; ++node) {
      const int idx = node < 8 ? node : 14 - node;
      const double xk = node < 8 ? -kXgk[idx] : kXgk[idx];
      const double kappa = c + h * xk;
      const double wk = kWgk[idx] * h;
      const double wg = (idx % 2 == 1) ? kWg[idx / 2] * h : 0.0;
      auto r = F.remainder(kappa);
      if (!single) {
        const cplx S = Integrand::spectrum(loads, kappa);
        for (auto& rq : r) rq *= S;
      }
      phases(kappa, ex);
      for (int q = 0; q < kQ; ++q) {
        const cplx rq = r[static_cast<std::size_t>(q)];
        cplx* K15 = &k15[q * nx];
        cplx* G7 = &g7[q * nx];
        for (std::size_t j = 0; j < nx; ++j) {
          const cplx t = rq * ex[j];
          K15[j] += wk * t;
          if (wg != 0.0) G7[j] += wg * t;
        }
      }
    }
    res.evaluations += 15;
    double err = 0.0;
    for (int q = 0; q < kQ; ++q)
      for (std::size_t j = 0; j < nx; ++j)
        err = std::max(err, std::abs(k15[q * nx + j] - g7[q * nx + j]) / (2.0 * M_PI) / sc[q]);
    if (err <= budget_per_length * (iv.b - iv.a) || iv.depth > 50) {
      if (iv.depth > 50)
        throw NumericalError(
            fmt::format("wavenumber integral: interval [{}, {}] 1/m not resolved after "
                        "50 bisections (v = {} m/s, omega = {} rad/s)",
                        iv.a, iv.b, load.v, load.omega));
      for (std::size_t i = 0; i < total.size(); ++i) total[i] += k15[i];
      res.error_estimate = std::max(res.error_estimate, err);
    } else {
      stack.push_back({c, iv.b, iv.depth + 1});
      stack.push_back({iv.a, c, iv.depth + 1});
    }
    if ((res.evaluations & 1023) < 15) over_budget(res.evaluations);
  }
  res.points.resize(nx);
  for (std::size_t j = 0; j < nx; ++j) {
    ResponsePoint& p = res.points[j];
    p.x1 = x1[j];
    cplx* out[kQ] = {&p.Phi, &p.Psi, &p.M, &p.V};
    for (int q = 0; q < kQ; ++q) *out[q] = total[q * nx + j] / (2.0 * M_PI) + tail(q, x1[j]);
  }
  return res;
}

}  // namespace tbeam::analytic
