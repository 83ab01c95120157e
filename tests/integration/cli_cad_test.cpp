// CAD parts through the program: Debian's occt-misc corpus renders, continuity and edges
// work (the bad-input corpus is tests/integration/hostile_corpus_test.cpp's).
#include <cs/io/image_writers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <cs/core/math.h>
#include <cs/core/sanitizers.h>

#include "cad/test_parts.h"
#include "integration/cli_run.h"
#include "support/temp_dir.h"
#include "support/require.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

const fs::path kOcctData = "/usr/share/opencascade/data";

// occt-misc is installed by scripts/install-deps, so CI always has it; elsewhere the
// corpus tests are skipped when it is missing.
#define REQUIRE_OCCT_DATA() CS_REQUIRE_PATH(kOcctData, "occt-misc")

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(CliCad, EveryPartOfTheOcctCorpusRenders) {
  REQUIRE_OCCT_DATA();
  const fs::path dir = temp_dir();
  int rendered = 0, seen = 0;
  // Under the sanitizers every fourth part: Open CASCADE (not instrumented) does most of the
  // work, and our code meets the same there with each part; the regular build renders all.
  const int every = kAddressSanitizer ? 4 : 1;
  for (const char* sub : {"step", "iges", "stl", "occ"})
    for (const auto& entry : fs::directory_iterator(kOcctData / sub)) {
      const fs::path f = entry.path();
      const std::string ext = f.extension().string();
      if (ext != ".step" && ext != ".iges" && ext != ".stl" && ext != ".brep") continue;
      // Left out: two files of curves only (they fail by name; the hostile corpus checks edge.brep) and
      // a terrain whose one noisy face takes BRepMesh a minute (docs/benchmarks.md).
      const std::string name = f.filename().string();
      if (name == "edge.brep" || name == "asahi.brep" || name == "terrain.brep") continue;
      if (seen++ % every != 0) continue;
      const fs::path out = dir / (name + ".png");
      const CliResult r = run_cycleshade({"render", f.string(), "-o", out.string(), "--size", "64x48"});
      EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
      EXPECT_TRUE(fs::exists(out)) << name;
      ++rendered;
    }
  EXPECT_GE(rendered, (2 + 2 + 10 + 30) / every);
}

TEST(CliCad, ContinuityOfTheBottleAsJson) {
  REQUIRE_OCCT_DATA();
  const CliResult r = run_cycleshade({"continuity", (kOcctData / "occ/bottle.brep").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int total = 0;
  for (const auto& [name, n] : j["counts"].items()) total += n.get<int>();
  EXPECT_EQ(total, static_cast<int>(j["edges"].size()));
  // The bottle's body is filleted: tangent edges between the fillets and the flat sides,
  // creases where the neck meets the body.
  EXPECT_GT(j["counts"]["G1"].get<int>(), 4);
  EXPECT_GT(j["counts"]["G0"].get<int>(), 0);
  for (const auto& e : j["edges"]) {
    if (e["class"] == "G1" || e["class"] == "G2") {
      EXPECT_LE(e["max_angle_deg"].get<double>(), 1.0);
    } else if (e["class"] == "G0") {
      EXPECT_GT(e["max_angle_deg"].get<double>(), 1.0);
    }
  }
  // A wider angle tolerance makes no crease tangent that was not: G0 only shrinks.
  const CliResult wide = run_cycleshade({"continuity", (kOcctData / "occ/bottle.brep").string(), "--json",
                                         "--g1-angle", "89"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  EXPECT_LT(nlohmann::json::parse(wide.out)["counts"]["G0"].get<int>(), j["counts"]["G0"].get<int>());
  // The table names every class.
  const CliResult table = run_cycleshade({"continuity", (kOcctData / "occ/bottle.brep").string()});
  ASSERT_EQ(table.exit_code, 0);
  for (const char* c : {"G0", "G1", "G2", "boundary", "seam"}) EXPECT_NE(table.out.find(c), std::string::npos) << c;
}

TEST(CliCad, FacesOfAConeWithTheirCurvatureAndDraft) {
  // A truncated cone narrowing upwards (r 2 -> 1 over 2): its side faces up by atan(1/2)
  // = 26.57 deg and bends around the axis only (k1 = cos(26.57 deg) / radius, from
  // 1 / (2 / cos) at the bottom to 1 / (1 / cos) at the top, k2 = 0); the caps are planes
  // at +90 and -90 degrees.
  const fs::path dir = temp_dir();
  const fs::path part = write_cone(dir, 2, 1, 2);
  const CliResult r = run_cycleshade({"continuity", part.string(), "--json", "--faces", "--draft-angle", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["face_shapes"].size(), 3u);
  EXPECT_EQ(j["draft"]["angle_deg"].get<double>(), 30.0);
  const double half = std::atan(0.5);
  int planes = 0;
  for (const auto& f : j["face_shapes"]) {
    const double share_sum = f["draft_share"]["positive"].get<double>() + f["draft_share"]["negative"].get<double>() +
                             f["draft_share"]["in-between"].get<double>() + f["draft_share"]["vertical"].get<double>();
    EXPECT_NEAR(share_sum, 1.0, 1e-9);
    if (f["surface"] == "cone") {
      EXPECT_NEAR(f["draft_min_deg"].get<double>(), 26.565, 1e-3);
      EXPECT_NEAR(f["draft_max_deg"].get<double>(), 26.565, 1e-3);
      EXPECT_EQ(f["draft_share"]["in-between"].get<double>(), 1.0);  // 26.6 < the 30 asked for
      EXPECT_NEAR(f["k1_max"].get<double>(), std::cos(half) / 1.0, 1e-6);  // at the top rim
      EXPECT_NEAR(f["k2_min"].get<double>(), 0.0, 1e-9);
      EXPECT_NEAR(f["min_radius"].get<double>(), 1.0 / std::cos(half), 1e-6);
      // The lateral area of the frustum, pi (r1 + r2) s, less the chords' shortfall: chords
      // over at most 12 degrees (the angular deflection) keep sin(6 deg) / 6 deg = 99.82% of
      // their arcs.
      const double lateral = core::kPi * 3 * std::sqrt(5.0);
      EXPECT_LE(f["area"].get<double>(), lateral);
      EXPECT_GE(f["area"].get<double>(), std::sin(core::radians(6)) / core::radians(6) * lateral);
    } else {
      ASSERT_EQ(f["surface"], "plane");
      ++planes;
      EXPECT_EQ(f["k1_max"].get<double>(), 0.0);
      EXPECT_TRUE(f["min_radius"].is_null()) << "infinite: JSON has none";
      const double d = f["draft_min_deg"].get<double>();
      EXPECT_NEAR(std::abs(d), 90.0, 1e-6);
      EXPECT_EQ(f["draft_share"][d > 0 ? "positive" : "negative"].get<double>(), 1.0);
    }
  }
  EXPECT_EQ(planes, 2);
  // Without --faces the JSON has none; the table lists them with --faces.
  const CliResult plain = run_cycleshade({"continuity", part.string(), "--json"});
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("face_shapes"));
  const CliResult table = run_cycleshade({"continuity", part.string(), "--faces", "--pull", "0,0,-1"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("-26.6..-26.6"), std::string::npos) << table.out;
}

// Pixels of the yellow that G1 edges are drawn in.
int yellow_pixels(const fs::path& png) {
  const io::RgbImage im = io::read_png(png);
  int n = 0;
  for (std::size_t p = 0; p + 2 < im.rgb.size(); p += 3)
    n += im.rgb[p] > 0.8f && im.rgb[p + 1] > 0.6f && im.rgb[p + 2] < 0.3f;
  return n;
}

TEST(CliCad, EdgesAreDrawnInTheirContinuityColours) {
  REQUIRE_OCCT_DATA();
  const fs::path dir = temp_dir();
  const std::string part = (kOcctData / "occ/bottle.brep").string();
  const CliResult plain = run_cycleshade({"render", part, "-o", (dir / "plain.png").string(), "--size", "200x150"});
  const CliResult edges = run_cycleshade({"render", part, "-o", (dir / "edges.png").string(), "--size", "200x150",
                                          "--edges", "continuity", "--aov", "nz", "--aov-out", (dir / "a.npy").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(edges.exit_code, 0) << edges.err;
  EXPECT_LT(yellow_pixels(dir / "plain.png"), 5);
  EXPECT_GT(yellow_pixels(dir / "edges.png"), 100);
  // The depth channel the lines needed is not written where it was not asked for.
  EXPECT_EQ(fs::file_size(dir / "a.npy"), 128u + 200u * 150u * 4u);
}

TEST(CliCad, BadCadOptionsAreNamed) {
  REQUIRE_OCCT_DATA();
  const fs::path dir = temp_dir();
  const std::string part = (kOcctData / "occ/bottle.brep").string();
  const std::string mesh = (kOcctData / "stl/shape.stl").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"render", part, "--deflection", "-1"}, "--deflection"},
      {{"render", part, "--angular-deflection", "200"}, "--angular-deflection"},
      {{"render", part, "--edges", "zebra"}, "--edges"},
      {{"render", part, "--g1-angle", "0"}, "--g1-angle"},
      {{"render", mesh, "--exact-normals"}, "only CAD parts"},
      {{"render", mesh, "--edges", "continuity"}, "only CAD parts"},
      {{"render", "--exact-normals"}, "only CAD parts"},
      {{"render", part, "--exact-normals", "--flat"}, "exclude"},
      {{"continuity", (dir / "missing.step").string()}, "no such file"},
      {{"continuity", mesh}, "not a CAD file"},
      {{"continuity", part, "--samples", "0"}, "--samples"},
  };
  for (auto [args, text] : cases) {
    if (args[0] == "render") args.insert(args.end(), {"-o", (dir / "out.png").string(), "--size", "16x16"});
    const CliResult r = run_cycleshade(args);
    SCOPED_TRACE(args[1] + " " + (args.size() > 2 ? args[2] : "") + ": " + r.err);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(count_lines(r.err), 1);
    EXPECT_NE(r.err.find(text), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "out.png"));
  }
}

}  // namespace
}  // namespace cs::test
