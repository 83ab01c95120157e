#include <cs/core/profile.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/reference_model.h"

namespace cs::core {
namespace {

TEST(Profile, HatIsTriangleOfHalfWidthW) {
  const Profile p{ProfileKind::Hat, 0.2};
  EXPECT_DOUBLE_EQ(p(0.0), 1.0);
  EXPECT_DOUBLE_EQ(p(0.1), 0.5);
  EXPECT_DOUBLE_EQ(p(-0.1), 0.5);
  EXPECT_DOUBLE_EQ(p(0.2), 0.0);
  EXPECT_DOUBLE_EQ(p(0.3), 0.0);
}

TEST(Profile, BoxIsOneStrictlyInsideW) {
  const Profile p{ProfileKind::Box, 0.2};
  EXPECT_EQ(p(0.0), 1.0);
  EXPECT_EQ(p(0.1999), 1.0);
  EXPECT_EQ(p(-0.1999), 1.0);
  EXPECT_EQ(p(0.2), 0.0);
  EXPECT_EQ(p(-0.2), 0.0);
}

TEST(Profile, GaussHasSigmaW) {
  const Profile p{ProfileKind::Gauss, 0.1};
  EXPECT_DOUBLE_EQ(p(0.0), 1.0);
  EXPECT_NEAR(p(0.1), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(p(-0.2), std::exp(-2.0), 1e-15);
}

TEST(Profile, RampHasOneSharpEdgeAtZero) {
  const Profile p{ProfileKind::Ramp, 0.2};
  EXPECT_EQ(p(-1e-9), 0.0);  // sharp edge: 0 just left of 0 ...
  EXPECT_EQ(p(0.0), 1.0);    // ... 1 at 0
  EXPECT_DOUBLE_EQ(p(0.05), 0.75);
  EXPECT_EQ(p(0.2), 0.0);
}

TEST(Profile, MatchesReferenceEverywhereAndVanishesOutsideSupport) {
  for (ProfileKind k : {ProfileKind::Hat, ProfileKind::Box, ProfileKind::Gauss, ProfileKind::Ramp}) {
    const Profile p{k, 0.07};
    for (double x = -1.0; x <= 1.0; x += 0.0013) {
      EXPECT_NEAR(p(x), test::ref_prototype(k, 0.07, x), 1e-15) << to_string(k) << " x=" << x;
      if (std::abs(x) >= p.support()) {
        EXPECT_LT(p(x), 1e-12) << to_string(k) << " x=" << x;
      }
    }
  }
}

TEST(Profile, NamesRoundTrip) {
  for (ProfileKind k : {ProfileKind::Hat, ProfileKind::Box, ProfileKind::Gauss, ProfileKind::Ramp})
    EXPECT_EQ(profile_kind_from_string(to_string(k)), k);
  EXPECT_FALSE(profile_kind_from_string("triangle"));
}

}  // namespace
}  // namespace cs::core
