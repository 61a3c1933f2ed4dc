#include "coulomb/core/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace coulomb {
namespace {

TEST(NumberText, ConfigMagnitudesReadAsPlainDecimals) {
  EXPECT_EQ(exact_number_text(-20.0), "-20");
  EXPECT_EQ(exact_number_text(120.0), "120");
  EXPECT_EQ(exact_number_text(0.26), "0.26");
  EXPECT_EQ(exact_number_text(0.0), "0");
  EXPECT_EQ(exact_number_text(1e-7), "1e-07");
  EXPECT_EQ(exact_number_text(1e300), "1e+300");
}

TEST(NumberText, EveryDoubleReadsBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0), mantissa(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    EXPECT_EQ(std::strtod(exact_number_text(v).c_str(), nullptr), v) << exact_number_text(v);
  }
  EXPECT_EQ(std::strtod(exact_number_text(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
}

}  // namespace
}  // namespace coulomb
