#include "coulomb/world/arpl.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.h"

namespace coulomb {
namespace {

TEST(ArplScale, ClassBoundsGrowExponentiallyFromTangentToFarthestPoint) {
  const ArplScale s(0.26, 20.0);
  const double q = std::pow(20.0 / 0.26, 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.lower_bound(FuzzyDistance::Close), 0.0);
  for (int k = 0; k < 8; ++k) {
    const auto c = static_cast<FuzzyDistance>(k);
    EXPECT_NEAR(s.upper_bound(c), 0.26 * std::pow(q, k + 1), 1e-12) << to_string(c);
    if (k > 0) {
      EXPECT_NEAR(s.upper_bound(c) / s.lower_bound(c), q, 1e-12) << "constant ratio for " << k;
    }
  }
  EXPECT_NEAR(s.upper_bound(FuzzyDistance::TooFar), 20.0, 1e-12);
  EXPECT_TRUE(std::isinf(s.upper_bound(FuzzyDistance::Infinite)));
}

TEST(ArplScale, C2FuzzyPutsBoundariesInTheUpperClass) {
  const ArplScale s(0.26, 20.0);
  EXPECT_EQ(s.to_fuzzy(0.0), FuzzyDistance::Close);
  EXPECT_EQ(s.to_fuzzy(0.26), FuzzyDistance::Close);
  EXPECT_EQ(s.to_fuzzy(s.upper_bound(FuzzyDistance::Close)), FuzzyDistance::TooNear);
  EXPECT_EQ(s.to_fuzzy(std::nextafter(s.upper_bound(FuzzyDistance::Near), 0.0)), FuzzyDistance::Near);
  EXPECT_EQ(s.to_fuzzy(20.0), FuzzyDistance::Infinite);
  EXPECT_EQ(s.to_fuzzy(1e9), FuzzyDistance::Infinite);
}

TEST(ArplScale, C2RealThenC2FuzzyIsTheIdentityOnClasses) {
  const ArplScale s(0.26, 20.0);
  for (int k = 0; k < kFuzzyClassCount; ++k) {
    const auto c = static_cast<FuzzyDistance>(k);
    EXPECT_EQ(s.to_fuzzy(s.to_real(c)), c) << to_string(c);
  }
}

TEST(ArplScale, C2FuzzyThenC2RealStaysWithinHalfAClassInLogSpace) {
  const ArplScale s(0.26, 20.0);
  for (double d = 0.3; d < 19.9; d *= 1.07) {
    const double back = s.to_real(s.to_fuzzy(d));
    EXPECT_LE(std::abs(std::log(back / d)), 0.5 * std::log(s.ratio()) + 1e-12) << d;
  }
}

TEST(ArplScale, RejectsATangentBeyondTheFarthestPoint) {
  EXPECT_THROW(ArplScale(5.0, 4.0), std::invalid_argument);
  EXPECT_THROW(ArplScale(0.0, 4.0), std::invalid_argument);
}

TEST(ArplObject, ComparesWithFuzzyClassesAsTheTreeDoes) {
  const ArplObject ball = test::seen(2.0, 10.0);  // Near at the default scale
  EXPECT_EQ(ball.fuzzy, FuzzyDistance::Near);
  EXPECT_TRUE(ball <= FuzzyDistance::Near);
  EXPECT_TRUE(ball < FuzzyDistance::Middle);
  EXPECT_FALSE(ball < FuzzyDistance::Near);
  EXPECT_TRUE(ball > FuzzyDistance::SoNear);
  EXPECT_TRUE(ball >= FuzzyDistance::Near);
  EXPECT_TRUE(ball == FuzzyDistance::Near);
  EXPECT_TRUE(ball != FuzzyDistance::Far);
}

}  // namespace
}  // namespace coulomb
