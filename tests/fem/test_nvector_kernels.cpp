// Each compiled N_Vector kernel (fem/nvector_kernels.hpp) against SUNDIALS' own
// serial implementation on the same data. Reference: the library's own
// operation (an independent implementation of the same definition).
// Element-wise operations must agree exactly; reductions differ only in
// summation order, so they must agree to kReductionTol.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <random>
#include <vector>

#include "nvector_kernels.hpp"

namespace {

// Reordering a sum of n positive terms changes it by at most ~n ε relative; n = 1003.
constexpr double kReductionTol = 1003 * 2.3e-16;
constexpr sunindextype kN = 1003;  // not a multiple of 4: exercises the remainder loops

class Kernels : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    for (int k = 0; k < 2; ++k) {
      base[k] = N_VNew_Serial(kN, ctx);
      N_VEnableFusedOps_Serial(base[k], SUNTRUE);
    }
    tbeam::fem::install_fast_serial_ops(base[1]);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < kVecs; ++j) v[k][j] = N_VClone(base[k]);
    for (int j = 0; j < kVecs; ++j)
      for (sunindextype i = 0; i < kN; ++i) {
        const double x = j == kVecs - 1 ? (i % 3 == 0 ? -1.0 : 1.0) : d(gen);  // last: a mask
        NV_Ith_S(v[0][j], i) = x;
        NV_Ith_S(v[1][j], i) = x;
      }
  }
  void TearDown() override {
    for (int k = 0; k < 2; ++k) {
      for (auto* x : v[k]) N_VDestroy(x);
      N_VDestroy(base[k]);
    }
    SUNContext_Free(&ctx);
  }
  /// Element-wise equality of vector j between the library (0) and tbeam (1) sets.
  void expect_same(int j) {
    for (sunindextype i = 0; i < kN; ++i)
      ASSERT_EQ(NV_Ith_S(v[0][j], i), NV_Ith_S(v[1][j], i)) << "vector " << j << " entry " << i;
  }
  static constexpr int kVecs = 8;
  SUNContext ctx = nullptr;
  N_Vector base[2] = {nullptr, nullptr};
  N_Vector v[2][kVecs] = {};
};

TEST_F(Kernels, InstalledOnTheVectorAndInheritedByClones) {
  EXPECT_NE(base[0]->ops->nvwrmsnorm, base[1]->ops->nvwrmsnorm);
  EXPECT_EQ(v[1][0]->ops->nvwrmsnorm, base[1]->ops->nvwrmsnorm);
}

TEST_F(Kernels, ElementwiseOperationsAgreeExactly) {
  // The tbeam kernels compute a x + b y as written; SUNDIALS special-cases
  // a = b (c (x + y)), so use distinct coefficients where that matters.
  for (int k = 0; k < 2; ++k) {
    N_VLinearSum(0.7, v[k][0], -1.3, v[k][1], v[k][2]);
    N_VLinearSum(1.0, v[k][3], 1.0, v[k][2], v[k][3]);  // z aliases x
    N_VScale(-2.5, v[k][1], v[k][4]);
    N_VProd(v[k][0], v[k][1], v[k][5]);
    N_VConst(3.25, v[k][6]);
  }
  for (int j = 2; j <= 6; ++j) expect_same(j);
}

TEST_F(Kernels, FusedOperationsAgree) {
  double c[5] = {0.5, -1.5, 2.0, 0.25, -0.75};
  for (int nvec = 1; nvec <= 5; ++nvec) {
    for (int k = 0; k < 2; ++k) {
      N_Vector X[5] = {v[k][0], v[k][1], v[k][2], v[k][3], v[k][4]};
      ASSERT_EQ(N_VLinearCombination(nvec, c, X, v[k][5]), 0);
    }
    // SUNDIALS accumulates c0 x0 + c1 x1 + … in the same order for nvec ≥ 3; for
    // nvec ≤ 2 both call a linear sum / scale: agreement is exact or within ε.
    for (sunindextype i = 0; i < kN; ++i)
      ASSERT_NEAR(NV_Ith_S(v[0][5], i), NV_Ith_S(v[1][5], i), 4e-16 * 8) << nvec;
  }
  for (int k = 0; k < 2; ++k) {  // z aliases X[0], as IDA uses it
    N_Vector X[3] = {v[k][5], v[k][1], v[k][2]};
    ASSERT_EQ(N_VLinearCombination(3, c, X, v[k][5]), 0);
  }
  for (sunindextype i = 0; i < kN; ++i)
    ASSERT_NEAR(NV_Ith_S(v[0][5], i), NV_Ith_S(v[1][5], i), 4e-16 * 32);
  for (int k = 0; k < 2; ++k) {
    N_Vector Y[2] = {v[k][1], v[k][2]}, Z[2] = {v[k][3], v[k][4]};
    ASSERT_EQ(N_VScaleAddMulti(2, c, v[k][0], Y, Z), 0);
    N_Vector X2[2] = {v[k][0], v[k][1]};
    ASSERT_EQ(N_VLinearSumVectorArray(2, 0.3, X2, -0.9, Z, Z), 0);
    ASSERT_EQ(N_VScaleVectorArray(2, c, Z, Z), 0);
  }
  expect_same(3);
  expect_same(4);
}

TEST_F(Kernels, ReductionsAgreeToRoundOff) {
  auto near = [](double a, double b) { return std::abs(a - b) <= kReductionTol * std::abs(a); };
  EXPECT_PRED2(near, N_VWrmsNorm(v[0][0], v[0][1]), N_VWrmsNorm(v[1][0], v[1][1]));
  const int m = kVecs - 1;
  EXPECT_PRED2(near, N_VWrmsNormMask(v[0][0], v[0][1], v[0][m]),
               N_VWrmsNormMask(v[1][0], v[1][1], v[1][m]));
  EXPECT_PRED2(near, N_VWSqrSumLocal(v[0][2], v[0][3]), N_VWSqrSumLocal(v[1][2], v[1][3]));
  EXPECT_PRED2(near, N_VWSqrSumMaskLocal(v[0][2], v[0][3], v[0][m]),
               N_VWSqrSumMaskLocal(v[1][2], v[1][3], v[1][m]));
  EXPECT_EQ(N_VMaxNorm(v[0][4]), N_VMaxNorm(v[1][4]));
  double n0[2], n1[2];
  N_Vector X0[2] = {v[0][0], v[0][1]}, W0[2] = {v[0][2], v[0][3]};
  N_Vector X1[2] = {v[1][0], v[1][1]}, W1[2] = {v[1][2], v[1][3]};
  ASSERT_EQ(N_VWrmsNormVectorArray(2, X0, W0, n0), 0);
  ASSERT_EQ(N_VWrmsNormVectorArray(2, X1, W1, n1), 0);
  EXPECT_PRED2(near, n0[0], n1[0]);
  EXPECT_PRED2(near, n0[1], n1[1]);
}

TEST(KernelsInput, RejectsNonSerialVector) {
  EXPECT_THROW(tbeam::fem::install_fast_serial_ops(nullptr), std::invalid_argument);
}

}  // namespace
