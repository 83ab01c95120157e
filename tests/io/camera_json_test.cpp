#include <cs/io/camera_json.h>
#include <cs/io/io_error.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/temp_dir.h"

namespace cs::io {
namespace {

void expect_error(const std::string& text, const std::string& words) {
  try {
    (void)camera_from_json(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CameraJson, RoundTripsExactlyInBothProjections) {
  geom::Camera c;
  c.eye = {0.1, -2.0 / 3.0, 1e-7 + 4};
  c.target = {1.0 / 3.0, 0.2, -0.3};
  c.up = {0, 0, 1};
  c.fov_y = 0.61234567890123;
  geom::Camera back = camera_from_json(camera_to_json(c));
  EXPECT_EQ(back.eye, c.eye);
  EXPECT_EQ(back.target, c.target);
  EXPECT_EQ(back.up, c.up);
  EXPECT_NEAR(back.fov_y, c.fov_y, 1e-15);
  EXPECT_EQ(back.projection, geom::Projection::Perspective);
  c.projection = geom::Projection::Orthographic;
  c.view_height = 3.25;
  back = camera_from_json(camera_to_json(c));
  EXPECT_EQ(back.projection, geom::Projection::Orthographic);
  EXPECT_EQ(back.view_height, 3.25);
}

TEST(CameraJson, BadTextNamesTheKey) {
  expect_error("[1, 2]", "expected an object");
  expect_error("{\"eye\": [1, 2]}", "eye: expected [x, y, z]");
  expect_error("{\"eye\": [0, 0, 4], \"fov\": 30}", "fov: unknown key");
  expect_error("{\"target\": [0, 0, 0]}", "eye: missing");
  expect_error("{\"eye\": [0, 0, 0], \"target\": [0, 0, 0]}", "");  // eye on the target: invalid
  expect_error("{\"eye\": [0, 0, 4], \"projection\": \"fisheye\"}", "projection");
  expect_error("{\"eye\": [0, 0", "not JSON");
}

TEST(CameraJson, FilesNameThemselvesInErrors) {
  const auto dir = test::temp_dir();
  const auto file = dir / "view.json";
  geom::Camera c;
  c.eye = {1, 2, 3};
  write_camera_file(file, c);
  EXPECT_EQ(read_camera_file(file).eye, c.eye);
  std::ofstream(dir / "bad.json") << "{\"eye\": \"here\"}";
  try {
    (void)read_camera_file(dir / "bad.json");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_camera_file(dir / "missing.json"), IoError);
}

}  // namespace
}  // namespace cs::io
