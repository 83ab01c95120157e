#include <cs/core/illumination.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::core {
namespace {

TEST(Phong, DiffuseIsOneSided) {
  const PhongParams p;
  EXPECT_EQ(phong_diffuse(p, 1.0), Rgb{p.ka + p.kd});
  EXPECT_EQ(phong_diffuse(p, 0.5), Rgb{p.ka + 0.5 * p.kd});
  EXPECT_EQ(phong_diffuse(p, -0.5), Rgb{p.ka});
}

TEST(Phong, SpecularIsOneSidedPowerOfRdotV) {
  const PhongParams p;
  EXPECT_NEAR(phong_specular(p, 0.5, 0.9), p.ks * std::pow(0.9, p.ns), 1e-15);
  EXPECT_EQ(phong_specular(p, -0.1, 0.9), 0.0);  // facing away from the light
  EXPECT_EQ(phong_specular(p, 0.5, -0.2), 0.0);
}

TEST(CoolWarm, BlendsFromCoolToWarmAcrossTheWholeSphere) {
  const CoolWarmParams p;
  const Rgb cool = p.cool + p.a * p.object, warm = p.warm + p.b * p.object;
  EXPECT_EQ(cool_warm(p, -1.0), cool);
  EXPECT_EQ(cool_warm(p, 1.0), warm);
  const Rgb mid = cool_warm(p, 0.0);
  EXPECT_NEAR(mid.b, 0.5 * (cool.b + warm.b), 1e-15);
}

TEST(LambertWeight, IsAffineFromOneMinusWtToOne) {
  EXPECT_DOUBLE_EQ(lambert_weight(0.75, 0.0), 0.25);
  EXPECT_DOUBLE_EQ(lambert_weight(0.75, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(lambert_weight(0.75, 0.5), 0.625);
  EXPECT_DOUBLE_EQ(lambert_weight(0.75, -0.7), 0.25);  // max(0, L.N)
}

}  // namespace
}  // namespace cs::core
