#include "coulomb/core/trig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>

namespace coulomb {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

TEST(Trig, SinAndCosOfDegreesAgreeWithTheLibraryToWithinRoundingOfTheArgument) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  for (int i = 0; i < 200000; ++i) {
    const double deg = angle(rng);
    const SinCos got = sin_cos_deg(deg);
    // The library sees deg·π/180 rounded: up to half an ulp of 12.6 rad, 0.9e-15, off.
    ASSERT_NEAR(got.sin, std::sin(deg * kRadPerDeg), 1.5e-15) << deg;
    ASSERT_NEAR(got.cos, std::cos(deg * kRadPerDeg), 1.5e-15) << deg;
  }
}

TEST(Trig, NearZeroTheSineKeepsItsRelativePrecision) {
  for (double deg : {1e-300, 1e-12, 3e-7, 0.01}) {
    EXPECT_NEAR(sin_cos_deg(deg).sin / std::sin(deg * kRadPerDeg), 1.0, 1e-15) << deg;
    EXPECT_NEAR(sin_cos_deg(-deg).sin / std::sin(-deg * kRadPerDeg), 1.0, 1e-15) << deg;
  }
}

TEST(Trig, MultiplesOfNinetyDegreesAreExact) {
  EXPECT_EQ(sin_cos_deg(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos_deg(0.0).cos, 1.0);
  EXPECT_EQ(sin_cos_deg(90.0).sin, 1.0);
  EXPECT_EQ(sin_cos_deg(90.0).cos, 0.0);
  EXPECT_EQ(sin_cos_deg(180.0).sin, 0.0);
  EXPECT_EQ(sin_cos_deg(180.0).cos, -1.0);
  EXPECT_EQ(sin_cos_deg(-90.0).sin, -1.0);
  EXPECT_EQ(sin_cos_deg(270.0).sin, -1.0);
  EXPECT_EQ(sin_cos_deg(-360.0).cos, 1.0);
}

TEST(Trig, HugeAndNonFiniteAnglesFallBackToTheLibrary) {
  EXPECT_EQ(sin_cos_deg(1e20).sin, std::sin(1e20 * kRadPerDeg));
  EXPECT_TRUE(std::isnan(sin_cos_deg(std::numeric_limits<double>::infinity()).sin));
  EXPECT_TRUE(std::isnan(sin_cos_deg(std::numeric_limits<double>::quiet_NaN()).cos));
}

TEST(Trig, Atan2InDegreesAgreesWithTheLibraryOverEveryQuadrantAndScale) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 200000; ++i) {
    const double y = std::ldexp(coordinate(rng), exponent(rng)), x = std::ldexp(coordinate(rng), exponent(rng));
    const double want = std::atan2(y, x) / kRadPerDeg;
    ASSERT_NEAR(atan2_deg(y, x), want, 1e-13) << y << ", " << x;  // 1e-13 deg = 2e-15 rad
  }
}

TEST(Trig, Atan2AxesAndTheOriginAndANegativeZeroGiveTheConventionsAngles) {
  EXPECT_EQ(atan2_deg(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2_deg(1.0, 0.0), 90.0);
  EXPECT_EQ(atan2_deg(-1.0, 0.0), -90.0);
  EXPECT_EQ(atan2_deg(0.0, -1.0), 180.0);
  EXPECT_EQ(atan2_deg(-0.0, -1.0), 180.0);  // angles are in (-180, 180]
  EXPECT_EQ(atan2_deg(0.0, 0.0), 0.0);
  EXPECT_NEAR(atan2_deg(1.0, 1.0), 45.0, 1e-14);
  EXPECT_NEAR(atan2_deg(-1.0, -1.0), -135.0, 1e-13);
  EXPECT_TRUE(std::isnan(atan2_deg(std::numeric_limits<double>::quiet_NaN(), 1.0)));
  EXPECT_EQ(atan2_deg(1.0, std::numeric_limits<double>::infinity()), 0.0);
}

TEST(Trig, Atan2OfSubnormalAndHugeCoordinatesStaysExact) {
  for (const auto& [y, x] : {std::pair{2e-320, 3e-320}, std::pair{1e-315, 1.2e-315}, std::pair{-4e-300, 7e-301},
                             std::pair{1e305, -1.3e305}}) {
    EXPECT_NEAR(atan2_deg(y, x), std::atan2(y, x) / kRadPerDeg, 1e-13) << y << ", " << x;
  }
}

}  // namespace
}  // namespace coulomb
