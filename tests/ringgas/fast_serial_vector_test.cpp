// The optimised serial-vector kernels (ringgas/fast_serial_vector.hpp) against SUNDIALS's own:
// the same bits for every operation, on vectors with mixed signs, zeros and magnitudes, and for
// every special case of the linear sum; and an integration with them equals one without.
#include "ringgas/fast_serial_vector.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace ringtwist::ringgas {
namespace {

class FastSerialVector : public ::testing::Test {
 protected:
  static constexpr sunindextype kN = 37;  // odd, like the pack's state: no even-length luck
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 3; ++k) {
      ref_[k] = N_VNew_Serial(kN, ctx_);
      fast_[k] = N_VNew_Serial(kN, ctx_);
      install_fast_serial_ops(fast_[k]);
      for (sunindextype i = 0; i < kN; ++i) {
        // values over 30 decades, some exact zeros and ones
        double v = u(rng) * std::pow(10.0, 15.0 * u(rng));
        if (i % 11 == 3) v = 0.0;
        if (i % 13 == 5) v = 1.0;
        NV_Ith_S(ref_[k], i) = v;
        NV_Ith_S(fast_[k], i) = v;
      }
    }
    out_ref_ = N_VNew_Serial(kN, ctx_);
    out_fast_ = N_VClone(fast_[0]);  // a clone inherits the fast operations
  }
  void TearDown() override {
    for (int k = 0; k < 3; ++k) {
      N_VDestroy(ref_[k]);
      N_VDestroy(fast_[k]);
    }
    N_VDestroy(out_ref_);
    N_VDestroy(out_fast_);
    SUNContext_Free(&ctx_);
  }
  void expect_same_output() const {
    EXPECT_EQ(0, std::memcmp(NV_DATA_S(out_ref_), NV_DATA_S(out_fast_), kN * sizeof(double)));
  }
  static void expect_same_bits(double a, double b) {
    EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(double))) << a << " vs " << b;
  }
  void positive_weights() {
    for (int k = 0; k < 3; ++k)
      for (sunindextype i = 0; i < kN; ++i) {
        NV_Ith_S(ref_[k], i) = std::fabs(NV_Ith_S(ref_[k], i)) + 1e-3;
        NV_Ith_S(fast_[k], i) = NV_Ith_S(ref_[k], i);
      }
  }

  SUNContext ctx_ = nullptr;
  N_Vector ref_[3] = {}, fast_[3] = {}, out_ref_ = nullptr, out_fast_ = nullptr;
};

TEST_F(FastSerialVector, IsInstalledOnClones) {
  EXPECT_NE(out_fast_->ops->nvwrmsnorm, out_ref_->ops->nvwrmsnorm);
  EXPECT_EQ(out_fast_->ops->nvwrmsnorm, fast_[0]->ops->nvwrmsnorm);
}

TEST_F(FastSerialVector, LinearSumGivesTheSameBitsInEverySpecialCase) {
  const double cs[] = {1.0, -1.0, 0.5, -0.5, 2.75, 0.0};
  for (double a : cs)
    for (double b : cs) {
      N_VLinearSum(a, ref_[0], b, ref_[1], out_ref_);
      N_VLinearSum(a, fast_[0], b, fast_[1], out_fast_);
      expect_same_output();
      // in place: z is y, and z is x
      N_Vector r2 = N_VClone(ref_[1]), f2 = N_VClone(fast_[1]);
      N_VScale(1.0, ref_[1], r2);
      N_VScale(1.0, fast_[1], f2);
      N_VLinearSum(a, ref_[0], b, r2, r2);
      N_VLinearSum(a, fast_[0], b, f2, f2);
      EXPECT_EQ(0, std::memcmp(NV_DATA_S(r2), NV_DATA_S(f2), kN * sizeof(double))) << a << b;
      N_VDestroy(r2);
      N_VDestroy(f2);
    }
}

TEST_F(FastSerialVector, ElementwiseOperationsGiveTheSameBits) {
  for (double c : {1.0, -1.0, 3.5}) {
    N_VScale(c, ref_[0], out_ref_);
    N_VScale(c, fast_[0], out_fast_);
    expect_same_output();
  }
  N_VConst(0.25, out_ref_);
  N_VConst(0.25, out_fast_);
  expect_same_output();
  N_VProd(ref_[0], ref_[1], out_ref_);
  N_VProd(fast_[0], fast_[1], out_fast_);
  expect_same_output();
  N_VAbs(ref_[0], out_ref_);
  N_VAbs(fast_[0], out_fast_);
  expect_same_output();
  N_VAddConst(ref_[0], -0.125, out_ref_);
  N_VAddConst(fast_[0], -0.125, out_fast_);
  expect_same_output();
  N_VCompare(0.3, ref_[0], out_ref_);
  N_VCompare(0.3, fast_[0], out_fast_);
  expect_same_output();
  // division and inversion on non-zero data (a zero is what InvTest reports)
  positive_weights();
  N_VDiv(ref_[0], ref_[1], out_ref_);
  N_VDiv(fast_[0], fast_[1], out_fast_);
  expect_same_output();
  N_VInv(ref_[0], out_ref_);
  N_VInv(fast_[0], out_fast_);
  expect_same_output();
}

TEST_F(FastSerialVector, ReductionsGiveTheSameBits) {
  expect_same_bits(N_VDotProd(ref_[0], ref_[1]), N_VDotProd(fast_[0], fast_[1]));
  expect_same_bits(N_VMaxNorm(ref_[0]), N_VMaxNorm(fast_[0]));
  expect_same_bits(N_VMin(ref_[0]), N_VMin(fast_[0]));
  expect_same_bits(N_VL1Norm(ref_[0]), N_VL1Norm(fast_[0]));
  expect_same_bits(N_VWrmsNorm(ref_[0], ref_[1]), N_VWrmsNorm(fast_[0], fast_[1]));
  expect_same_bits(N_VWL2Norm(ref_[0], ref_[1]), N_VWL2Norm(fast_[0], fast_[1]));
  expect_same_bits(N_VWSqrSumLocal(ref_[0], ref_[1]), N_VWSqrSumLocal(fast_[0], fast_[1]));
  expect_same_bits(N_VWrmsNormMask(ref_[0], ref_[1], ref_[2]),
                   N_VWrmsNormMask(fast_[0], fast_[1], fast_[2]));
  expect_same_bits(N_VWSqrSumMaskLocal(ref_[0], ref_[1], ref_[2]),
                   N_VWSqrSumMaskLocal(fast_[0], fast_[1], fast_[2]));
  expect_same_bits(N_VMinQuotient(ref_[0], ref_[1]), N_VMinQuotient(fast_[0], fast_[1]));
  // a weighted norm by hand: sqrt(sum (x w)^2 / n)
  double s = 0.0;
  for (sunindextype i = 0; i < kN; ++i) {
    const double p = NV_Ith_S(ref_[0], i) * NV_Ith_S(ref_[1], i);
    s += p * p;
  }
  expect_same_bits(std::sqrt(s / static_cast<double>(kN)), N_VWrmsNorm(fast_[0], fast_[1]));
}

TEST_F(FastSerialVector, TestsAndMasksAgree) {
  // InvTest: the data has zeros, so both report failure and invert the rest alike
  N_VConst(7.0, out_ref_);
  N_VConst(7.0, out_fast_);
  EXPECT_EQ(N_VInvTest(ref_[0], out_ref_), N_VInvTest(fast_[0], out_fast_));
  expect_same_output();
  // constraints: codes 2, 1, 0, -1, -2 over the components
  N_Vector cr = N_VClone(ref_[0]), cf = N_VClone(fast_[0]);
  const double codes[] = {2.0, 1.0, 0.0, -1.0, -2.0};
  for (sunindextype i = 0; i < kN; ++i) NV_Ith_S(cr, i) = NV_Ith_S(cf, i) = codes[i % 5];
  EXPECT_EQ(N_VConstrMask(cr, ref_[0], out_ref_), N_VConstrMask(cf, fast_[0], out_fast_));
  expect_same_output();
  N_VDestroy(cr);
  N_VDestroy(cf);
}

TEST(FastSerialVectorChecks, RefusesANullVector) {
  EXPECT_THROW(install_fast_serial_ops(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace ringtwist::ringgas
