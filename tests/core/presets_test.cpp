#include <cs/core/presets.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cs::core {
namespace {

TEST(Presets, EveryNamedPresetIsValid) {
  for (const std::string& name : preset_names()) {
    const auto p = preset(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(validate(*p), "") << name;
  }
  EXPECT_FALSE(preset("fig8e"));
}

TEST(ShadingWarnings, StripesThatLeaveNoGapAreNamedAndNoPresetHasThem) {
  for (const std::string& name : preset_names()) EXPECT_TRUE(shading_warnings(*preset(name)).empty()) << name;
  ShadingParams p = *preset("zebra");  // box stripes 2.5 degrees either side of their centre
  p.cycle.g.spacing = radians(5.0);    // twice the width: the boxes touch
  ASSERT_EQ(shading_warnings(p).size(), 1u);
  EXPECT_EQ(shading_warnings(p)[0], "stripes: a spacing of 5 degrees leaves no gap between box stripes 2.5 degrees "
                                    "wide, so they fill the surface with one tone (give a spacing above twice the "
                                    "width, or a narrower width)");
  p.cycle.g.spacing = radians(5.01);
  EXPECT_TRUE(shading_warnings(p).empty());
  // Overlapping hats (half-width 2.5) still swing between 2 - d/w and 1 until d = w.
  p.cycle.g.profile.kind = ProfileKind::Hat;
  p.cycle.g.spacing = radians(3.75);  // the midpoint at 0.5
  EXPECT_TRUE(shading_warnings(p).empty());
  p.cycle.g.spacing = radians(2.5);
  ASSERT_EQ(shading_warnings(p).size(), 1u);
  EXPECT_NE(shading_warnings(p)[0].find("(give a spacing above the width,"), std::string::npos);
  // Ramps 2.5 long: 1 - d/w + 1 - 2d/w + ... is 1 at d = w/3.
  p.cycle.g.profile.kind = ProfileKind::Ramp;
  p.cycle.g.spacing = radians(1.0);  // 0.6 + 0.2 below the next ramp's start
  EXPECT_TRUE(shading_warnings(p).empty());
  p.cycle.g.spacing = radians(2.5 / 3);
  ASSERT_EQ(shading_warnings(p).size(), 1u);
  EXPECT_NE(shading_warnings(p)[0].find("above a third of the width"), std::string::npos);
  // Hatching only where the pattern has it, and nothing for plain Phong.
  ShadingParams h = *preset("hatched");
  h.hatch.g.spacing = 2 * h.hatch.g.profile.width;
  ASSERT_EQ(shading_warnings(h).size(), 1u);
  EXPECT_EQ(shading_warnings(h)[0].rfind("hatching: ", 0), 0u);
  h.pattern = Pattern::Cycle;
  EXPECT_TRUE(shading_warnings(h).empty());
  p.pattern = Pattern::None;
  EXPECT_TRUE(shading_warnings(p).empty());
}

TEST(Presets, MatchThePapersFigures) {
  EXPECT_EQ(preset("fig8a")->base, Base::None);
  EXPECT_EQ(preset("fig8a")->cycle.g.colours.size(), 3u);
  EXPECT_EQ(preset("fig8b")->base, Base::Phong);
  EXPECT_TRUE(preset("fig8c")->cycle.g.colours.empty());  // grey
  EXPECT_EQ(preset("fig8d")->base, Base::CoolWarm);
  EXPECT_TRUE(preset("fig8d")->highlights);
  EXPECT_EQ(preset("assessment")->cycle.g.profile.kind, ProfileKind::Box);
  EXPECT_EQ(preset("assessment")->cycle.g.gap, Rgb{0.5});
  EXPECT_EQ(preset("kinks")->cycle.g.profile.kind, ProfileKind::Ramp);
  EXPECT_GT(preset("visualization")->cycle.g.spacing, preset("default")->cycle.g.spacing);
  EXPECT_EQ(preset("hatched")->pattern, Pattern::Hatched);
  for (const std::string& name : preset_names()) {
    const ShadingParams p = *preset(name);
    for (const Rgb& c : p.cycle.g.colours)
      for (int ch = 0; ch < 3; ++ch) EXPECT_TRUE(c[ch] >= 0 && c[ch] <= 1) << name;
  }
}

TEST(Presets, PaperColoursAreRoughlyIsoluminant) {
  for (const Rgb& c : paper_cycle_colours()) {
    const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;  // Rec. 709
    EXPECT_NEAR(y, 0.52, 0.03);
  }
}

TEST(Validate, NamesTheBadValue) {
  ShadingParams p = *preset("default");
  p.cycle.g.spacing = 0;
  EXPECT_NE(validate(p).find("cycle spacing"), std::string::npos);
  p = *preset("default");
  p.hatch.g.profile.width = -1;
  EXPECT_NE(validate(p).find("hatch width"), std::string::npos);
  p = *preset("default");
  p.cycle.lambert_weight = NAN;
  EXPECT_NE(validate(p).find("lambert"), std::string::npos);
}

}  // namespace
}  // namespace cs::core
