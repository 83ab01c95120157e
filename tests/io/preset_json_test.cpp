#include <cs/core/presets.h>
#include <cs/io/io_error.h>
#include <cs/io/preset_json.h>
#include <gtest/gtest.h>

#include <fstream>

#include "support/temp_dir.h"

namespace cs::io {
namespace {

void expect_same(const core::ShadingParams& a, const core::ShadingParams& b) {
  EXPECT_EQ(a.pattern, b.pattern);
  EXPECT_EQ(a.base, b.base);
  EXPECT_EQ(a.highlights, b.highlights);
  for (auto [x, y] : {std::pair{&a.cycle.g, &b.cycle.g}, std::pair{&a.hatch.g, &b.hatch.g}}) {
    EXPECT_EQ(x->profile.kind, y->profile.kind);
    EXPECT_NEAR(x->profile.width, y->profile.width, 1e-12);
    EXPECT_NEAR(x->spacing, y->spacing, 1e-12);
    EXPECT_EQ(x->imax, y->imax);
    EXPECT_EQ(x->weights, y->weights);
    EXPECT_EQ(x->colours, y->colours);
    EXPECT_EQ(x->gap, y->gap);
  }
  EXPECT_EQ(a.cycle.arccos, b.cycle.arccos);
  EXPECT_EQ(a.cycle.strength, b.cycle.strength);
  EXPECT_EQ(a.hatch.combine, b.hatch.combine);
  EXPECT_EQ(a.phong.ns, b.phong.ns);
  EXPECT_EQ(a.cool_warm.warm, b.cool_warm.warm);
  EXPECT_EQ(a.silhouette.enabled, b.silhouette.enabled);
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
