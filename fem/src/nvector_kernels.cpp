// Compiled replacements for SUNDIALS' serial N_Vector hot loops; see
// nvector_kernels.hpp for why. Each kernel implements the operation
// as SUNDIALS' N_Vector documentation defines it (z may alias an input
// wherever SUNDIALS allows it: every loop reads element i of all inputs
// before it writes element i of the output).
#include "nvector_kernels.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <stdexcept>

namespace tbeam::fem {
namespace {

inline double* data(N_Vector v) {
  return NV_DATA_S(v);
}
inline sunindextype length(N_Vector v) {
  return NV_LENGTH_S(v);
}

// z = a x + b y
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(realtype c, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

// Σ (x_i w_i)², over i with id_i > 0 when id is given; four partial sums so the
// loop vectorises without reassociation flags.
double weighted_square_sum(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w);
  const double* idd = id ? data(id) : nullptr;
  const sunindextype n = length(x);
  double s[4] = {0, 0, 0, 0};
  sunindextype i = 0;
  if (!idd) {
    for (; i + 4 <= n; i += 4)
      for (int k = 0; k < 4; ++k) {
        const double p = xd[i + k] * wd[i + k];
        s[k] += p * p;
      }
    for (; i < n; ++i) {
      const double p = xd[i] * wd[i];
      s[0] += p * p;
    }
  } else {
    for (; i + 4 <= n; i += 4)
      for (int k = 0; k < 4; ++k) {
        const double p = idd[i + k] > 0 ? xd[i + k] * wd[i + k] : 0.0;
        s[k] += p * p;
      }
    for (; i < n; ++i) {
      const double p = idd[i] > 0 ? xd[i] * wd[i] : 0.0;
      s[0] += p * p;
    }
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

realtype wsqrsum_local(N_Vector x, N_Vector w) {
  return weighted_square_sum(x, w, nullptr);
}
realtype wsqrsum_mask_local(N_Vector x, N_Vector w, N_Vector id) {
  return weighted_square_sum(x, w, id);
}
realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w, nullptr) / static_cast<double>(length(x)));
}
realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum(x, w, id) / static_cast<double>(length(x)));
}

realtype max_norm(N_Vector x) {
  const double* xd = data(x);
  const sunindextype n = length(x);
  double m = 0.0;
  for (sunindextype i = 0; i < n; ++i) m = std::fmax(m, std::fabs(xd[i]));
  return m;
}

// z = Σ_j c_j X_j (z may be X_0, or any X_j: elementwise).
int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  switch (nvec) {
    case 1:
      scale(c[0], X[0], z);
      return 0;
    case 2: {
      linear_sum(c[0], X[0], c[1], X[1], z);
      return 0;
    }
    case 3: {
      const double *a = data(X[0]), *b = data(X[1]), *d = data(X[2]);
      for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * a[i] + c[1] * b[i] + c[2] * d[i];
      return 0;
    }
    case 4: {
      const double *a = data(X[0]), *b = data(X[1]), *d = data(X[2]), *e = data(X[3]);
      for (sunindextype i = 0; i < n; ++i)
        zd[i] = c[0] * a[i] + c[1] * b[i] + c[2] * d[i] + c[3] * e[i];
      return 0;
    }
    default:
      for (sunindextype i = 0; i < n; ++i) {
        double s = 0.0;
        for (int j = 0; j < nvec; ++j) s += c[j] * data(X[j])[i];
        zd[i] = s;
      }
      return 0;
  }
}

// Z_j = a_j x + Y_j
int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) linear_sum(a[j], x, 1.0, Y[j], Z[j]);
  return 0;
}

// Z_j = a X_j + b Y_j
int linear_sum_vector_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y,
                            N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) linear_sum(a, X[j], b, Y[j], Z[j]);
  return 0;
}

// Z_j = c_j X_j
int scale_vector_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) scale(c[j], X[j], Z[j]);
  return 0;
}

int const_vector_array(int nvec, realtype c, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) constant(c, Z[j]);
  return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, realtype* nrm) {
  for (int j = 0; j < nvec; ++j) nrm[j] = wrms_norm(X[j], W[j]);
  return 0;
}

}  // namespace

void install_fast_serial_ops(N_Vector v) {
  if (!v || !v->ops || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
    throw std::invalid_argument("install_fast_serial_ops: not a serial N_Vector");
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvscale = scale;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvwsqrsumlocal = wsqrsum_local;
  o->nvwsqrsummasklocal = wsqrsum_mask_local;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvlinearsumvectorarray = linear_sum_vector_array;
  o->nvscalevectorarray = scale_vector_array;
  o->nvconstvectorarray = const_vector_array;
  o->nvwrmsnormvectorarray = wrms_norm_vector_array;
}

}  // namespace tbeam::fem
