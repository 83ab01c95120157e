#include <cs/core/presets.h>
#include <cs/io/io_error.h>
#include <cs/io/preset_json.h>
#include <gtest/gtest.h>

#include <fstream>

#include "support/temp_dir.h"

namespace cs::io {
namespace {

// The JSON stores angles in degrees, so an angle comes back as radians(degrees(x)), which
// may differ from x in its last bit; every other field must come back exactly.
core::ShadingParams as_stored(core::ShadingParams p) {
  for (core::MappingFunction* g : {&p.cycle.g, &p.hatch.g}) {
    g->profile.width = core::radians(core::degrees(g->profile.width));
    g->spacing = core::radians(core::degrees(g->spacing));
  }
  return p;
}

void expect_same(const core::ShadingParams& read, const core::ShadingParams& written) {
  EXPECT_TRUE(read == as_stored(written)) << preset_to_json(read) << "\n  written:\n" << preset_to_json(written);
}

// Every field away from its default, so that a field the JSON drops cannot come back equal.
core::ShadingParams every_field_set() {
  core::ShadingParams p;
  p.pattern = core::Pattern::Hatched;
  p.base = core::Base::CoolWarm;
  p.highlights = true;
  p.phong = {0.21, 0.52, 0.43, 17, core::Rgb{0.9, 0.8, 0.7}};
  p.cool_warm = {core::Rgb{0.1, 0.2, 0.3}, core::Rgb{0.4, 0.5, 0.6}, core::Rgb{0.7, 0.75, 0.8}, 0.31, 0.62};
  p.cycle.g.profile = {core::ProfileKind::Ramp, core::radians(1.7)};
  p.cycle.g.spacing = core::radians(7.3);
  p.cycle.g.imax = 11;
  p.cycle.g.weights = {1.0, 0.5, 0.25};
  p.cycle.g.colours = {core::Rgb{0.2, 0.6, 0.3}, core::Rgb{0.1, 0.3, 0.9}};
  p.cycle.g.gap = core::Rgb{0.15, 0.15, 0.15};
  p.cycle.arccos = false;
  p.cycle.strength = 0.37;
  p.cycle.lambert_weight = 0.41;
  p.hatch.g.profile = {core::ProfileKind::Box, core::radians(2.9)};
  p.hatch.g.spacing = core::radians(13.1);
  p.hatch.g.imax = 9;
  p.hatch.g.weights = {0.8};
  p.hatch.g.colours = {core::Rgb{0.5, 0.4, 0.3}};
  p.hatch.g.gap = core::Rgb{0.05, 0.06, 0.07};
  p.hatch.strength = 0.47;
  p.hatch.combine = core::HatchCombine::Add;
  p.zebra.vertical = true;
  p.silhouette = {true, 0.27, core::Rgb{0.3, 0.1, 0.2}};
  return p;
}

TEST(PresetJson, EveryFieldRoundTrips) {
  const core::ShadingParams p = every_field_set();
  ASSERT_FALSE(p == core::ShadingParams{});
  expect_same(preset_from_json(preset_to_json(p)), p);
}

TEST(PresetJson, EveryPresetRoundTrips) {
  for (const std::string& name : core::preset_names()) {
    const core::ShadingParams p = *core::preset(name);
    expect_same(preset_from_json(preset_to_json(p)), p);
  }
}

TEST(PresetJson, StartsFromANamedPresetAndOverridesInDegrees) {
  const core::ShadingParams p = preset_from_json(R"({"from_preset": "fig8b",
      "cycle": {"mapping": {"spacing_deg": 5, "profile": "hat", "imax": 7}}})");
  EXPECT_EQ(p.cycle.g.colours.size(), 3u);  // from fig8b
  EXPECT_NEAR(p.cycle.g.spacing, core::radians(5), 1e-15);
  EXPECT_EQ(p.cycle.g.profile.kind, core::ProfileKind::Hat);
  EXPECT_EQ(p.cycle.g.imax, 7);
}

TEST(PresetJson, ErrorsNameTheKey) {
  const auto message = [](const std::string& text) {
    try {
      (void)preset_from_json(text);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"cycle": {"mapping": {"spacing": 5}}})").find("cycle.mapping.spacing: unknown key"), std::string::npos);
  EXPECT_NE(message(R"({"pattern": "stripes"})").find("unknown value 'stripes'"), std::string::npos);
  EXPECT_NE(message(R"({"cycle": {"strength": "x"}})").find("cycle.strength: expected a number"), std::string::npos);
  EXPECT_NE(message(R"({"cycle": {"mapping": {"spacing_deg": 0}}})").find("cycle spacing"), std::string::npos);
  EXPECT_NE(message(R"({"cycle": )").find("malformed JSON"), std::string::npos);
  EXPECT_NE(message(R"([1, 2])").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(message(R"({"from_preset": "nope"})").find("unknown preset 'nope'"), std::string::npos);
}

TEST(PresetJson, FileErrorsNameTheFile) {
  const auto file = test::temp_dir() / "bad.json";
  std::ofstream(file) << "{\"cycle\": {";
  try {
    (void)read_preset_file(file);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: malformed JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_preset_file(file.parent_path() / "missing.json"), IoError);
}

TEST(PresetJson, FileRoundTrip) {
  const auto file = test::temp_dir() / "p.json";
  write_preset_file(file, *core::preset("assessment"));
  expect_same(read_preset_file(file), *core::preset("assessment"));
}

}  // namespace
}  // namespace cs::io
