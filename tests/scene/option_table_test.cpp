// The option table: settings -> command line -> settings is the identity, option by option
// and all at once, through the same CLI11 registration the programs use.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <set>
#include <type_traits>

#include <cs/scene/option_table.h>

#include "cli_options.h"

namespace cs::scene {
namespace {

// A value unlike the default for option number `i`, of the field's type (numbers that need
// all 17 digits, so that a rounded write would not read back the same).
void set_unusual(const Option& o, SceneRequest& r, int i) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *p = o.form == Form::OnOff ? (*p == "off" ? "on" : "off") : "value-" + std::to_string(i) + " with space";
        } else if constexpr (std::is_same_v<T, bool>) {
          *p = true;
        } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
          *p = 0.1 + i / 3.0;
        } else {
          *p = static_cast<T>(i + 7);
        }
      },
      o.field(r));
}

SceneRequest parsed(const std::vector<std::string>& args) {
  CLI::App app;
  SceneRequest r;
  app::add_options(app, r, all_groups());
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  app.parse(reversed);
  return r;
}

// The fields themselves, not their text (a text written too short would compare equal).
bool same_field(const Field& a, const Field& b) {
  return std::visit(
      [&](auto* pa) {
        using P = decltype(pa);
        auto* pb = std::get<P>(b);
        using T = std::remove_pointer_t<P>;
        if constexpr (std::is_same_v<T, double>) return *pa == *pb || (std::isnan(*pa) && std::isnan(*pb));
        else return *pa == *pb;
      },
      a);
}

void expect_same(SceneRequest a, SceneRequest b, const std::string& what) {
  for (const Option& o : options())
    EXPECT_TRUE(same_field(o.field(a), o.field(b)))
        << o.flag << " after " << what << ": " << value_text(o, a).value_or("(unset)") << " against "
        << value_text(o, b).value_or("(unset)");
}

TEST(OptionTable, FlagsAndKeywordsAreUniqueAndDocumented) {
  std::set<std::string> flags, keywords;
  for (const Option& o : options()) {
    EXPECT_TRUE(flags.insert(o.flag).second) << o.flag;
    EXPECT_TRUE(keywords.insert(keyword(o)).second) << keyword(o);
    EXPECT_GT(o.help.size(), 10u) << o.flag;
    EXPECT_EQ(find_option(o.flag), &o);
    EXPECT_EQ(find_option(keyword(o)), &o);
  }
  EXPECT_EQ(keyword(*find_option("--aa-spacing")), "aa_spacing");
  EXPECT_EQ(keyword(*find_option("--hspacing")), "hspacing");
  EXPECT_EQ(find_option("--no-such-option"), nullptr);
}

TEST(OptionTable, DefaultsWriteNoArguments) {
  EXPECT_EQ(to_arguments(SceneRequest{}), std::vector<std::string>{});
}

TEST(OptionTable, EachOptionRoundTripsThroughTheCommandLine) {
  int i = 0;
  for (const Option& o : options()) {
    SceneRequest r;
    set_unusual(o, r, ++i);
    const std::vector<std::string> args = to_arguments(r);
    ASSERT_FALSE(args.empty()) << o.flag << ": a changed value must be written";
    expect_same(parsed(args), r, o.flag);
  }
}

TEST(OptionTable, AllOptionsAtOnceRoundTrip) {
  SceneRequest r;
  int i = 0;
  for (const Option& o : options()) set_unusual(o, r, ++i);
  expect_same(parsed(to_arguments(r)), r, "all options");
}

TEST(OptionTable, FlagsSetTheFieldsTheyName) {
  // Written by hand, not through the table: a flag bound to the wrong field fails here.
  const SceneRequest r = parsed({"part.step", "--hwidth", "3", "--aa", "off", "--eye", "1,2,3", "--seed", "5",
                                 "--deflection", "0.5", "--g1-angle", "2", "--rake", "0,0,0:1,0,0:4", "--volume-mode",
                                 "dvr", "--curve-width", "4", "--spacing", "7", "--fov", "30", "--exact-normals",
                                 "--study-tilt", "6", "--samples", "9", "--time-step", "0.5", "--raw-offset", "12"});
  EXPECT_EQ(r.model, "part.step");
  EXPECT_EQ(r.shading.hwidth, 3.0);
  EXPECT_EQ(r.aa, "off");
  EXPECT_EQ(r.eye, "1,2,3");
  EXPECT_EQ(r.seed, 5);
  EXPECT_EQ(r.cad.deflection, 0.5);
  EXPECT_EQ(r.cad.g1_angle, 2.0);
  EXPECT_EQ(r.flow.rake, "0,0,0:1,0,0:4");
  EXPECT_EQ(r.volume.mode, "dvr");
  EXPECT_EQ(r.curves.width, 4.0);
  EXPECT_EQ(r.shading.spacing, 7.0);
  EXPECT_EQ(r.fov, 30.0);
  EXPECT_TRUE(r.exact_normals);
  EXPECT_EQ(r.study_tilt, 6.0);
  EXPECT_EQ(r.cad.samples, 9);
  EXPECT_EQ(r.flow.time_step, 0.5);
  EXPECT_EQ(r.volume.raw_offset, 12u);
  EXPECT_EQ(r.shading.width, std::nullopt) << "--hwidth is not --width";
}

TEST(OptionTable, GroupsSelectWhatIsWritten) {
  SceneRequest r;
  r.shading.spacing = 12;
  r.flow.rake = "0,0,0:1,0,0:5";
  EXPECT_EQ(to_arguments(r, {Group::Shading}), (std::vector<std::string>{"--spacing", "12"}));
  EXPECT_EQ(to_arguments(r, {Group::Flow}), (std::vector<std::string>{"--rake", "0,0,0:1,0,0:5"}));
}

TEST(OptionTable, TextForANumberIsRefusedByName) {
  SceneRequest r;
  try {
    set_from_text(*find_option("--spacing"), r, "wide");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--spacing"), std::string::npos) << e.what();
  }
  set_from_text(*find_option("spp"), r, "4");
  EXPECT_EQ(r.spp, 4);
  set_from_text(*find_option("--silhouettes"), r, "off");
  EXPECT_FALSE(r.shading.silhouettes);
  set_from_text(*find_option("--silhouettes"), r, "");
  EXPECT_TRUE(r.shading.silhouettes);
  EXPECT_THROW(set_from_text(*find_option("--silhouettes"), r, "maybe"), std::invalid_argument);
}

}  // namespace
}  // namespace cs::scene
