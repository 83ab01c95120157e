// `cycleshade continuity` as a table an engineer acts on: the table and --json say the same
// (faces, midpoints, types; a seam's face twice), --class lists some classes but counts all,
// and `render --edge-labels` writes the edges' numbers at their midpoints and nowhere else.
#include <cs/geom/camera.h>
#include <cs/io/image_writers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "integration/cli_run.h"
#include "support/require.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

const fs::path kBottle = "/usr/share/opencascade/data/occ/bottle.brep";

#define REQUIRE_BOTTLE() CS_REQUIRE_PATH(kBottle, "occt-misc")

nlohmann::json continuity_json(const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"continuity", kBottle.string(), "--json"};
  args.insert(args.end(), more.begin(), more.end());
  const CliResult r = run_cycleshade(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// The table's edge rows by edge number: the words of each row after the column heads.
std::map<int, std::vector<std::string>> table_rows(const std::string& out) {
  std::map<int, std::vector<std::string>> rows;
  std::istringstream lines(out);
  bool in_rows = false;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (!w.empty() && w[0] == "edge") in_rows = true;
    else if (in_rows && !w.empty()) rows[std::stoi(w[0])] = w;
  }
  return rows;
}

std::string joined(const nlohmann::json& list, const char* sep) {
  std::string out;
  for (const auto& item : list) {
    std::ostringstream s;
    if (item.is_string()) s << item.get<std::string>();
    else s << item;
    out += (out.empty() ? "" : sep) + s.str();
  }
  return out;
}

TEST(CliContinuity, TheTableSaysWhatTheJsonSays) {
  REQUIRE_BOTTLE();
  const nlohmann::json j = continuity_json();
  const CliResult table = run_cycleshade({"continuity", kBottle.string()});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  const auto rows = table_rows(table.out);
  ASSERT_EQ(rows.size(), j["edges"].size());
  int seams = 0;
  for (const auto& e : j["edges"]) {
    const int edge = e["edge"].get<int>();
    SCOPED_TRACE("edge " + std::to_string(edge));
    ASSERT_EQ(rows.count(edge), 1u);
    // edge faces class length angle jump gap midpoint curve surfaces
    const std::vector<std::string>& w = rows.at(edge);
    ASSERT_EQ(w.size(), 10u);
    EXPECT_EQ(w[1], joined(e["faces"], "/"));
    EXPECT_EQ(w[2], e["class"].get<std::string>());
    if (e["class"] == "seam") {
      ++seams;  // the face meets itself: both sides are it
      ASSERT_EQ(e["faces"].size(), 2u);
      EXPECT_EQ(e["faces"][0], e["faces"][1]);
    }
    EXPECT_EQ(e["faces"].size(), e["surfaces"].size());
    EXPECT_EQ(w[8], e["curve"].get<std::string>());
    EXPECT_EQ(w[9], joined(e["surfaces"], "/"));
    // The midpoint to the table's 4 digits.
    std::istringstream xyz(w[7]);
    for (int k = 0; k < 3; ++k) {
      double v = 0;
      char comma = 0;
      xyz >> v;
      if (k < 2) xyz >> comma;
      const double want = e["midpoint"][k].get<double>();
      EXPECT_NEAR(v, want, 1e-3 * std::max(1.0, std::abs(want))) << w[7];
    }
    EXPECT_EQ(e["ends"].size(), 2u);
  }
  EXPECT_GT(seams, 0) << "the bottle's neck and body have seams";
}

TEST(CliContinuity, ClassFilterListsSomeAndCountsAll) {
  REQUIRE_BOTTLE();
  const nlohmann::json all = continuity_json();
  const nlohmann::json g1 = continuity_json({"--class", "G1"});
  EXPECT_EQ(g1["counts"], all["counts"]);
  EXPECT_EQ(g1["class_filter"], nlohmann::json::array({"G1"}));
  ASSERT_EQ(g1["edges"].size(), all["counts"]["G1"].get<std::size_t>());
  for (const auto& e : g1["edges"]) EXPECT_EQ(e["class"], "G1");
  // Repeated and comma lists, in any case: the classes as the table spells them.
  const nlohmann::json some = continuity_json({"--class", "g0,SEAM", "--class", "boundary"});
  EXPECT_EQ(some["class_filter"], nlohmann::json::array({"G0", "seam", "boundary"}));
  const std::size_t want = all["counts"]["G0"].get<std::size_t>() + all["counts"]["seam"].get<std::size_t>() +
                           all["counts"]["boundary"].get<std::size_t>();
  EXPECT_EQ(some["edges"].size(), want);
  for (const auto& e : some["edges"]) EXPECT_TRUE(e["class"] == "G0" || e["class"] == "seam" || e["class"] == "boundary");
  // The table says how many it shows.
  const CliResult table = run_cycleshade({"continuity", kBottle.string(), "--class", "G1"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find(std::to_string(all["edges"].size()) + " edges, " + std::to_string(g1["edges"].size()) +
                           " shown: G1 ("),
            std::string::npos)
      << table.out;
  EXPECT_EQ(table_rows(table.out).size(), g1["edges"].size());
  // A class that is none: a usage error naming the option, the value and what it takes.
  const CliResult bad = run_cycleshade({"continuity", kBottle.string(), "--class", "G3"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  for (const char* part : {"--class", "'G3'", "G0, G1, G2, boundary, seam, non-manifold"})
    EXPECT_NE(bad.err.find(part), std::string::npos) << part << " in " << bad.err;
}

// The camera `render -v` reports ("camera: --eye X,Y,Z --target X,Y,Z --up X,Y,Z --fov F").
geom::Camera reported_camera(const std::string& err) {
  const std::size_t at = err.find("camera: ");
  if (at == std::string::npos) throw std::runtime_error("no camera in: " + err);
  std::istringstream s(err.substr(at + 8));
  geom::Camera c;
  const auto vec = [&](geom::Vec3& v) {
    std::string flag, value;
    s >> flag >> value;
    std::replace(value.begin(), value.end(), ',', ' ');
    std::istringstream(value) >> v.x >> v.y >> v.z;
  };
  vec(c.eye), vec(c.target), vec(c.up);
  std::string flag;
  double fov = 0;
  s >> flag >> fov;
  c.fov_y = core::radians(fov);
  return c;
}

TEST(CliContinuity, EdgeLabelsAreDrawnAtTheEdgesMidpointsOnly) {
  REQUIRE_BOTTLE();
  const fs::path dir = temp_dir();
  const std::vector<std::string> render{"render", kBottle.string(), "--edges", "continuity", "--size", "320x240",
                                        "--backend", "cpu", "-v"};
  auto with = render, without = render;
  with.insert(with.end(), {"--edge-labels", "-o", (dir / "labels.png").string()});
  without.insert(without.end(), {"-o", (dir / "plain.png").string()});
  const CliResult a = run_cycleshade(with), b = run_cycleshade(without);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const io::RgbImage labelled = io::read_png(dir / "labels.png"), plain = io::read_png(dir / "plain.png");
  ASSERT_EQ(labelled.rgb.size(), plain.rgb.size());
  // Where the midpoints appear in the image, from the JSON and the camera the render used.
  const geom::Camera camera = reported_camera(b.err);
  const geom::CameraFrame frame = geom::camera_frame(camera);
  std::vector<geom::ImagePoint> midpoints;
  const nlohmann::json report = continuity_json();
  for (const auto& e : report["edges"]) {
    const geom::Vec3 m{e["midpoint"][0].get<double>(), e["midpoint"][1].get<double>(), e["midpoint"][2].get<double>()};
    if (const auto p = geom::project_to_image(camera, frame, 320, 240, m)) midpoints.push_back(*p);
  }
  ASSERT_GT(midpoints.size(), 100u);
  // A label is at most "141" (3 glyphs of 7 px and 2 px around: 25 x 17), centred on its
  // point, or moved inside at the border: every changed pixel is that near some midpoint.
  const auto changed_pixels = [&](const io::RgbImage& with_labels, const io::RgbImage& without_labels) {
    int changed = 0;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x) {
        const std::size_t p = 3 * (static_cast<std::size_t>(y) * 320 + x);
        if (with_labels.rgb[p] == without_labels.rgb[p] && with_labels.rgb[p + 1] == without_labels.rgb[p + 1] &&
            with_labels.rgb[p + 2] == without_labels.rgb[p + 2])
          continue;
        ++changed;
        bool near = false;
        for (const auto& m : midpoints) near = near || (std::abs(x + 0.5 - m.x) <= 25 && std::abs(y + 0.5 - m.y) <= 17);
        EXPECT_TRUE(near) << "pixel " << x << ", " << y << " changed far from every midpoint";
      }
    return changed;
  };
  const int seen_labels = changed_pixels(labelled, plain);
  EXPECT_GT(seen_labels, 500) << "dozens of labels of 11 x 17 px or more";
  // The labels of edges behind the bottle are left out by the depth channel render keeps for
  // them (and drops again): the picture is the one a run that asks for the depth gives.
  // (Which labels are hidden is tested in tests/report/edge_labels_test.cpp; here about half
  // of the bottle's edges are on its far side.)
  auto with_depth = render;
  with_depth.insert(with_depth.end(), {"--edge-labels", "--aov", "depth", "--aov-out", (dir / "a.npy").string(), "-o",
                                       (dir / "labels-depth.png").string()});
  ASSERT_EQ(run_cycleshade(with_depth).exit_code, 0);
  EXPECT_EQ(io::read_png(dir / "labels-depth.png").rgb, labelled.rgb);
  // Without --edges continuity there are no labels to draw: a usage mistake, named.
  const CliResult alone = run_cycleshade({"render", kBottle.string(), "--edge-labels", "--size", "16x16", "-o",
                                          (dir / "alone.png").string()});
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_NE(alone.err.find("--edge-labels"), std::string::npos) << alone.err;
}

}  // namespace
}  // namespace cs::test
