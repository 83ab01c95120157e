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
