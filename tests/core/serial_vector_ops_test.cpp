// The compiled serial-vector operations (serial_vector_ops.hpp) give bit for bit what the SUNDIALS library's own
// N_V*_Serial give, for every special case of the coefficients and for aliased arguments: the integration, and so
// the pinned results, must not move by a single rounding.
#include "marops/core/serial_vector_ops.hpp"

#include <gtest/gtest.h>
#include <sundials/sundials_context.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

constexpr sunindextype n = 67;  // the vessel's state size (any length works)

class SerialVectorOps : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    std::mt19937_64 engine(12);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < 4; ++k) {
      library_.push_back(N_VNew_Serial(n, context_));
      compiled_.push_back(N_VNew_Serial(n, context_));
      marops::detail::use_compiled_serial_vector_ops(compiled_.back());
      for (sunindextype i = 0; i < n; ++i) {
        // Values that round differently under reassociation, a zero of each sign and a tiny and a huge value.
        double v = u(engine) * (1.0 + 1e-9 * static_cast<double>(i));
        if (i == 3) v = 0.0;
        if (i == 4) v = -0.0;
        if (i == 5) v = 1e-300;
        if (i == 6) v = 1e300;
        NV_Ith_S(library_.back(), i) = v;
        NV_Ith_S(compiled_.back(), i) = v;
      }
    }
  }
  void TearDown() override {
    for (auto* v : library_) N_VDestroy(v);
    for (auto* v : compiled_) N_VDestroy(v);
    SUNContext_Free(&context_);
  }
  void expect_same(const char* what) {
    for (std::size_t k = 0; k < library_.size(); ++k) {
      ASSERT_EQ(std::memcmp(N_VGetArrayPointer(library_[k]), N_VGetArrayPointer(compiled_[k]), n * sizeof(double)), 0)
          << what << ": vector " << k << " differs";
    }
  }
  SUNContext context_ = nullptr;
  std::vector<N_Vector> library_, compiled_;
};

const double coefficients[] = {1.0, -1.0, 0.0, 0.37, -0.37, 2.5, 1.0 / 3.0, -1e-7};

TEST_F(SerialVectorOps, LinearSumMatchesEveryCaseAndAliasingBitForBit) {
  for (double a : coefficients) {
    for (double b : coefficients) {
      // z distinct, z == y, z == x.
      for (int alias = 0; alias < 3; ++alias) {
        for (auto* set : {&library_, &compiled_}) {
          auto& v = *set;
          N_Vector z = alias == 0 ? v[2] : alias == 1 ? v[1] : v[0];
          N_VLinearSum(a, v[0], b, v[1], z);
        }
        expect_same("N_VLinearSum");
      }
    }
  }
}

TEST_F(SerialVectorOps, ElementwiseOperationsAndNormsMatchBitForBit) {
  for (auto* set : {&library_, &compiled_}) {
    auto& v = *set;
    N_VScale(0.37, v[0], v[2]);
    N_VScale(-1.0, v[2], v[3]);
    N_VScale(1.0, v[1], v[1]);
    N_VAbs(v[0], v[3]);
    N_VAddConst(v[3], 1e-8, v[3]);
    N_VInv(v[3], v[3]);
    N_VProd(v[0], v[1], v[2]);
  }
  expect_same("scale, abs, add-constant, inverse, product");
  const double norm_library = N_VWrmsNorm(library_[0], library_[3]);
  const double norm_compiled = N_VWrmsNorm(compiled_[0], compiled_[3]);
  EXPECT_EQ(std::memcmp(&norm_library, &norm_compiled, sizeof(double)), 0) << norm_library << " " << norm_compiled;
  EXPECT_EQ(N_VMaxNorm(library_[1]), N_VMaxNorm(compiled_[1]));
  for (auto* set : {&library_, &compiled_}) N_VConst(0.25, (*set)[2]);
  expect_same("const");
}

TEST_F(SerialVectorOps, FusedOperationsMatchTheLibrarysFallbackLoopsBitForBit) {
  double c[4] = {0.37, 1.0, -1.0, 2.5};
  for (int count = 1; count <= 4; ++count) {
    for (auto* set : {&library_, &compiled_}) {
      auto& v = *set;
      N_Vector x[4] = {v[0], v[1], v[2], v[3]};
      N_VLinearCombination(count, c, x, v[3]);  // z aliases the last vector when count == 4
    }
    expect_same("N_VLinearCombination");
  }
  for (int count = 1; count <= 3; ++count) {
    for (auto* set : {&library_, &compiled_}) {
      auto& v = *set;
      N_Vector y[3] = {v[1], v[2], v[3]};
      N_Vector z[3] = {v[1], v[3], v[0]};  // in place, distinct, and z == x (which later terms then read)
      N_VScaleAddMulti(count, c, v[0], y, z);
    }
    expect_same("N_VScaleAddMulti");
  }
}

}  // namespace
