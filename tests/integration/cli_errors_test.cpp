// Bad input: one line naming the problem, a non-zero exit, no crash, no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <cs/io/image_writers.h>
#include <nlohmann/json.hpp>

#include "integration/cli_run.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

struct BadCase {
  std::vector<std::string> args;
  std::string expected;  // a piece of the error line
};

void expect_clean_failure(const BadCase& c, const fs::path& dir) {
  std::vector<std::string> args{"render", "-o", (dir / "out.png").string()};
  if (std::find(c.args.begin(), c.args.end(), "--size") == c.args.end()) args.insert(args.end(), {"--size", "16x16"});
  args.insert(args.end(), c.args.begin(), c.args.end());
  const CliResult r = run_cycleshade(args);
  std::string joined;
  for (const auto& a : c.args) joined += a + " ";
  EXPECT_NE(r.exit_code, 0) << joined;
  EXPECT_LT(r.exit_code, 128) << joined << ": crashed";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << ": " << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << joined << ": " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.png")) << joined;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0) << joined << ": left files";
}

TEST(CliErrors, BadValuesAreNamed) {
  const std::vector<BadCase> cases{
      {{"--frobnicate"}, "frobnicate"},
      {{"--scene", "teapot"}, "unknown scene 'teapot'"},
      {{"--preset", "fig9z"}, "unknown preset 'fig9z'"},
      {{"--mode", "contour"}, "unknown mode 'contour'"},
      {{"--mode", "curvature", "--curvature", "total"}, "--curvature: unknown quantity 'total'"},
      {{"--mode", "draft", "--pull", "0,0,0"}, "--pull"},
      {{"--mode", "draft", "--draft-angle", "90"}, "--draft-angle: must be above 0 and below 90"},
      {{"--mode", "curvature", "--range", "1,1"}, "--range: expected LO,HI with LO < HI"},
      {{"--mode", "curvature", "--range", "1"}, "--range"},
      {{"--mode", "curvature", "--percentiles", "50,10"}, "--percentiles"},
      {{"--mode", "zebra", "--tubes", "diagonal"}, "--tubes: expected horizontal or vertical"},
      {{"--profile", "sinc"}, "unknown profile 'sinc'"},
      {{"--spacing", "abc"}, "spacing"},
      {{"--spacing", "0"}, "cycle spacing must be between"},
      {{"--spacing", "-3"}, "cycle spacing must be between"},
      {{"--spacing", "nan"}, "cycle spacing"},
      {{"--width", "0"}, "cycle width must be between"},
      {{"--hspacing", "1e9"}, "hatch spacing"},
      {{"--size", "0x10"}, "--size"},
      {{"--size", "12"}, "--size"},
      {{"--size", "90000x90000"}, "over the budget"},
      {{"--light", "0,0,0"}, "light direction is the zero vector"},
      {{"--light", "1,2"}, "--light: expected x,y,z"},
      {{"--up", "0,0,0"}, "up vector is zero"},
      {{"--eye", "nan,0,1"}, "--eye"},
      {{"--eye", "0,0,0", "--target", "0,0,0"}, "coincide"},
      {{"--fov", "0"}, "field of view"},
      {{"--fov", "nan"}, "field of view"},
      {{"--fov", "30", "--ortho", "2"}, "exclude each other"},
      {{"--view", "under"}, "--view: unknown view 'under' (front, top, side, iso)"},
      {{"--view", "top", "--eye", "1,2,3"}, "--view and --eye exclude each other"},
      {{"--zoom", "0"}, "--zoom: must be between 0.001 and 1000"},
      {{"--background", "pink"}, "--background: expected r,g,b (each 0 to 1), #rrggbb, white, black or transparent"},
      {{"--background", "1,2,0"}, "--background: expected r,g,b (each 0 to 1)"},
      {{"--background", "#12345g"}, "--background"},
      {{"--ortho", "-1"}, "view height"},
      {{"--spp", "0"}, "samples per pixel"},
      {{"--aov", "colour", "--aov-out", "x.npy"}, "unknown channel 'colour'"},
      {{"--aov", "s_c"}, "go together"},
      {{"--backend", "vulkan"}, "unknown backend 'vulkan'"},
      {{"--eval", "fast"}, "--eval"},
      {{"--aa", "maybe"}, "--aa: expected on or off"},
      {{"--aa-spacing", "0"}, "anti-aliasing spacing"},
      {{"--study-type", "blob"}, "--study-type"},
      {{"some/model.obj"}, "some/model.obj: no such file"},
      {{"some/model.obj", "--scene", "torus"}, "not both"},
  };
  for (const BadCase& c : cases) expect_clean_failure(c, temp_dir());
}

TEST(CliErrors, UnwritableOutputFailsBeforeRendering) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"render", "--size", "16x16", "-o", (dir / "no" / "such" / "x.png").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("directory does not exist"), std::string::npos) << r.err;
  const CliResult wrong = run_cycleshade({"render", "--size", "16x16", "-o", (dir / "x.jpg").string()});
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.err.find(".png"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "x.jpg"));
}

TEST(CliErrors, MalformedPresetFileIsNamed) {
  const fs::path dir = temp_dir();
  const fs::path preset = dir / "broken.json";
  std::ofstream(preset) << "{\"cycle\": {\"mapping\": ";
  const CliResult r = run_cycleshade({"render", "--size", "16x16", "--preset", preset.string(), "-o", (dir / "x.png").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("broken.json: malformed JSON"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliErrors, InputPresetIsNeverOverwritten) {
  const fs::path dir = temp_dir();
  const fs::path preset = dir / "mine.json";
  const std::string text = "{\"from_preset\": \"kinks\"}";
  std::ofstream(preset) << text;
  const CliResult r = run_cycleshade({"render", "--size", "16x16", "--preset", preset.string(), "--save-preset",
                                      preset.string(), "-o", (dir / "x.png").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
  std::ifstream in(preset);
  std::string back((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(back, text);
}

TEST(CliErrors, HelpDocumentsUnits) {
  const CliResult r = run_cycleshade({"render", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--spacing", "--width", "--hspacing", "--fov", "--ortho", "--light", "--aov", "--spp"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  EXPECT_NE(r.out.find("degrees"), std::string::npos);
  EXPECT_NE(r.out.find("world units"), std::string::npos);
}

TEST(Cli, SavedPresetReproducesTheRender) {
  const fs::path dir = temp_dir();
  const CliResult a = run_cycleshade({"render", "--scene", "torus", "--size", "48x32", "--preset", "fig8b",
                                      "--spacing", "7", "--save-preset", (dir / "p.json").string(), "-o",
                                      (dir / "a.png").string()});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = run_cycleshade({"render", "--scene", "torus", "--size", "48x32", "--preset",
                                      (dir / "p.json").string(), "-o", (dir / "b.png").string()});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::ifstream fa(dir / "a.png", std::ios::binary), fb(dir / "b.png", std::ios::binary);
  const std::string da((std::istreambuf_iterator<char>(fa)), {}), db((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(da, db);
}

TEST(Cli, EveryPresetModeAndSceneRenders) {
  const fs::path dir = temp_dir();
  for (const char* scene : {"sphere", "torus", "heightfield", "study", "blend"})
    for (const char* mode : {"phong", "coolwarm", "cycle", "hatched"}) {
      const CliResult r = run_cycleshade({"render", "--scene", scene, "--mode", mode, "--size", "24x16",
                                          "--silhouettes", "-o", (dir / "x.png").string()});
      EXPECT_EQ(r.exit_code, 0) << scene << " " << mode << ": " << r.err;
    }
  for (const char* preset : {"default", "phong", "fig8a", "fig8b", "fig8c", "fig8d", "assessment", "kinks",
                             "visualization", "hatched"}) {
    const CliResult r = run_cycleshade({"render", "--preset", preset, "--eval", "lut", "--size", "24x16", "-o",
                                        (dir / "x.png").string()});
    EXPECT_EQ(r.exit_code, 0) << preset << ": " << r.err;
    const CliResult p = run_cycleshade({"plot", "--preset", preset, "-o", (dir / "plot.png").string()});
    EXPECT_EQ(p.exit_code, 0) << preset << ": " << p.err;
  }
}

}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {

TEST(Cli, RendersAMeshFileAndNeverOverwritesIt) {
  const fs::path dir = temp_dir();
  const fs::path model = dir / "tet.obj";
  std::ofstream(model) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const CliResult r = run_cycleshade({"render", model.string(), "--size", "64x64", "--aov", "mask", "--aov-out",
                                      (dir / "m.npy").string(), "-o", (dir / "tet.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "tet.png"));
  // A model that happens to be named like the output is refused before anything is written.
  fs::copy_file(model, dir / "weird.png");
  const auto before = fs::file_size(dir / "weird.png");
  const CliResult same = run_cycleshade({"render", (dir / "weird.png").string(), "-o", (dir / "weird.png").string()});
  EXPECT_NE(same.exit_code, 0);
  EXPECT_NE(same.err.find("refusing to overwrite"), std::string::npos) << same.err;
  EXPECT_EQ(fs::file_size(dir / "weird.png"), before);
}

}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {

TEST(CliBench, WritesRecordsForEveryRow) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"bench", "--backend", "cpu", "--scenario", "quad", "--size", "64x48", "--frames",
                                      "2", "--warmup", "0", "--json", (dir / "b.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "b.json");
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  for (const char* key : {"\"scenario\"", "\"mode\"", "\"eval\"", "\"aa\"", "\"backend\"", "\"renderer\"", "\"width\"",
                          "\"height\"", "\"triangles\"", "\"frames\"", "\"ms_per_frame\"", "\"fps\"", "\"peak_rss_mb\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), 6);  // phong, cycle lut, cycle direct, hatched, cycle+aa, zebra
  EXPECT_NE(r.out.find("x Phong"), std::string::npos);
  // The volume scenarios: phong, cycle and hatched each.
  const CliResult v = run_cycleshade({"bench", "--backend", "cpu", "--scenario", "iso,dvr", "--volume-samples", "16", "--size",
                                      "32x32", "--frames", "1", "--warmup", "0", "--json", (dir / "v.json").string()});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  std::ifstream vin(dir / "v.json");
  const std::string vjson((std::istreambuf_iterator<char>(vin)), {});
  EXPECT_EQ(std::count(vjson.begin(), vjson.end(), '{'), 6);
  EXPECT_NE(vjson.find("\"dvr\""), std::string::npos);
}

TEST(CliBench, TimesAModelFileAsRenderLoadsIt) {
  const fs::path dir = temp_dir();
  const fs::path model = dir / "tet.obj";  // a tetrahedron: 4 triangles
  std::ofstream(model) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const auto records = [&](const std::vector<std::string>& extra, const std::string& json) {
    std::vector<std::string> args{"bench", "--backend", "cpu", "--model", model.string(), "--size", "48x32",
                                  "--frames", "1", "--warmup", "0", "--json", (dir / json).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_cycleshade(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(std::ifstream(dir / json));
  };
  // Alone: phong, cycle lut and direct, hatched, cycle with AA, on the model's 4 triangles.
  const nlohmann::json alone = records({}, "m.json");
  ASSERT_EQ(alone.size(), 5u) << alone.dump();
  for (const auto& r : alone) {
    EXPECT_EQ(r["scenario"], "model:tet.obj");
    EXPECT_EQ(r["triangles"], 4);
    EXPECT_EQ(r["width"], 48);
  }
  // With --scenario: the scenarios, then the model.
  const nlohmann::json both = records({"--scenario", "quad"}, "q.json");
  ASSERT_EQ(both.size(), 6u + 5u);
  EXPECT_EQ(both.front()["scenario"], "quad");
  EXPECT_EQ(both.back()["scenario"], "model:tet.obj");
  // A file that is not there: one error line naming it, after bench's status line for the load.
  const CliResult missing = run_cycleshade({"bench", "--backend", "cpu", "--model", (dir / "none.stl").string()});
  EXPECT_NE(missing.exit_code, 0);
  const std::size_t error = missing.err.find("cycleshade: error: ");
  ASSERT_NE(error, std::string::npos) << missing.err;
  const std::string line = missing.err.substr(error);
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << "the error is the last line, and one: " << missing.err;
  EXPECT_NE(line.find("none.stl: no such file"), std::string::npos) << missing.err;
}

#if CS_HAVE_GL
// The floor: the quad's formulas in a minimal gl program, Phong, cycle and hatched.
// (Without leak checks under the sanitizers, as the other gl runs of the program: the EGL
// driver unloaded at exit now and then leaves 112 bytes LeakSanitizer cannot name.)
TEST(CliBench, TheFloorTimesAMinimalProgramOnGl) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"bench", "--backend", "gl", "--scenario", "floor", "--size", "64x48", "--frames",
                                      "2", "--warmup", "0", "--json", (dir / "f.json").string()},
                                     {"ASAN_OPTIONS=detect_leaks=0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(std::ifstream(dir / "f.json"));
  ASSERT_EQ(rows.size(), 3u) << rows.dump();
  for (const auto& row : rows) {
    EXPECT_EQ(row["scenario"], "floor");
    EXPECT_EQ(row["backend"], "gl");
    EXPECT_EQ(row["frames"], 2);
    EXPECT_GT(row["ms_per_frame"].get<double>(), 0.0);
  }
  EXPECT_EQ(rows[0]["mode"], "phong");
  EXPECT_EQ(rows[1]["mode"], "cycle");
  EXPECT_EQ(rows[2]["mode"], "hatched");
}
#endif

TEST(CliBench, BadValuesAreNamed) {
  for (const auto& [args, expected] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--scenario", "teapot"}, "unknown scenario 'teapot'"},
           {{"--frames", "-1"}, "--frames"},
           {{"--size", "0x0"}, "--size"},
           {{"--big-triangles", "1"}, "--big-triangles"},
           {{"--volume-samples", "1"}, "--volume-samples: 2 to 1024"},
           {{"--scenario", "floor"}, "--scenario floor: the cpu backend has no minimal program to time"}}) {
    std::vector<std::string> full{"bench", "--backend", "cpu"};
    full.insert(full.end(), args.begin(), args.end());
    const CliResult r = run_cycleshade(full);
    EXPECT_NE(r.exit_code, 0) << expected;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
}

// With no EGL vendor to load, there is no OpenGL: gl fails in one line pointing to the CPU
// backend, auto falls back to it with a note.
TEST(CliBackend, MissingOpenGlIsReportedAndAutoFallsBack) {
  const fs::path dir = temp_dir();
  const std::vector<std::string> no_gl{"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json",
                                       "__EGL_VENDOR_LIBRARY_DIRS=/nonexistent"};
  const CliResult gl = run_cycleshade({"render", "--backend", "gl", "--size", "16x16", "-o", (dir / "a.png").string()}, no_gl);
  EXPECT_NE(gl.exit_code, 0);
  EXPECT_EQ(std::count(gl.err.begin(), gl.err.end(), '\n'), 1) << gl.err;
  EXPECT_NE(gl.err.find("use --backend cpu"), std::string::npos) << gl.err;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  const CliResult autob = run_cycleshade({"render", "--backend", "auto", "--size", "16x16", "-o", (dir / "b.png").string()}, no_gl);
  EXPECT_EQ(autob.exit_code, 0) << autob.err;
  EXPECT_NE(autob.err.find("note:"), std::string::npos) << autob.err;
  EXPECT_NE(autob.err.find("using the CPU renderer"), std::string::npos) << autob.err;
  EXPECT_TRUE(fs::exists(dir / "b.png"));
}

TEST(CliBackend, AutoNamesItsRendererWithVerbose) {
  const fs::path dir = temp_dir();
  // Mesa's driver keeps allocations to exit, which a sanitizer build would report as leaks.
  const CliResult r = run_cycleshade({"render", "--backend", "auto", "--size", "32x24", "-v", "-o", (dir / "a.png").string()},
                                     {"ASAN_OPTIONS=detect_leaks=0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Either the GL renderer's name, or the CPU fallback with a note saying why.
  EXPECT_TRUE(r.err.find("gl (") != std::string::npos || r.err.find("note:") != std::string::npos) << r.err;
}

TEST(Cli, VerbosePrintsACameraThatReproducesTheImage) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"render", "--backend", "cpu", "--scene", "torus", "--view", "top", "--zoom", "1.5",
                                      "--size", "48x36", "-v", "-o", (dir / "a.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.err.find("camera: ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string line = r.err.substr(at + 8, r.err.find('\n', at) - at - 8);
  std::vector<std::string> again{"render", "--backend", "cpu", "--scene", "torus", "--size", "48x36", "-o",
                                 (dir / "b.png").string()};
  std::istringstream words(line);
  for (std::string w; words >> w;) again.push_back(w);
  ASSERT_EQ(again.size(), 9u + 8u) << line;  // --eye, --target, --up and --fov with their values
  const CliResult b = run_cycleshade(again);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::ifstream fa(dir / "a.png", std::ios::binary), fb(dir / "b.png", std::ios::binary);
  const std::string pa((std::istreambuf_iterator<char>(fa)), {}), pb((std::istreambuf_iterator<char>(fb)), {});
  ASSERT_FALSE(pa.empty());
  EXPECT_TRUE(pa == pb) << line;  // exact numbers: the same camera, the same PNG bytes
}

TEST(Cli, StripesThatFillTheSurfaceAreWarnedAbout) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"render", "--backend", "cpu", "--preset", "zebra", "--spacing", "5", "--size",
                                      "32x24", "-o", (dir / "a.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: stripes: a spacing of 5 degrees leaves no gap between box stripes 2.5 degrees wide"),
            std::string::npos)
      << r.err;
  const CliResult fine = run_cycleshade({"render", "--backend", "cpu", "--preset", "zebra", "--size", "32x24", "-o",
                                         (dir / "b.png").string()});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(fine.err.find("warning"), std::string::npos) << fine.err;
}

TEST(Cli, BackgroundsColouredAndTransparent) {
  const fs::path dir = temp_dir();
  const auto render = [&](const std::string& background, const std::string& name) {
    const CliResult r = run_cycleshade({"render", "--backend", "cpu", "--scene", "sphere", "--size", "40x30", "--spp",
                                        "4", "--background", background, "-o", (dir / name).string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return io::read_png_rgba(dir / name);
  };
  const io::RgbaImage white = render("#ffffff", "white.png"), grey = render("0.5,0.5,0.5", "grey.png");
  const io::RgbaImage clear = render("transparent", "clear.png");
  EXPECT_EQ(white.rgb[0], 1.0f);  // a corner is background
  EXPECT_EQ(white.alpha[0], 1.0f);  // an opaque PNG reads with alpha 1
  EXPECT_NEAR(grey.rgb[0], 0.5f, 0.5f / 255 + 1e-6f);  // half an 8-bit level (0.5 rounds to 128)
  EXPECT_EQ(clear.alpha[0], 0.0f);
  const std::size_t centre = 15 * 40 + 20;
  EXPECT_EQ(clear.alpha[centre], 1.0f);
  // Composited over white, the transparent picture is the one rendered over white (to 8 bits).
  int partial = 0;
  for (std::size_t i = 0; i < clear.alpha.size(); ++i) {
    const float a = clear.alpha[i];
    partial += a > 0 && a < 1;
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(a * clear.rgb[3 * i + c] + (1 - a), white.rgb[3 * i + c], 2.5 / 255) << i;
  }
  EXPECT_GT(partial, 10);  // the rim's anti-aliased pixels keep their share
}

TEST(CliErrors, UnexpectedArgumentsAreNamedInTheOrderTyped) {
  const CliResult r = run_cycleshade({"plot", "--backend", "cpu"});
  EXPECT_EQ(r.exit_code, 2);  // a malformed command line (docs/cli.md)
  EXPECT_EQ(r.err, "cycleshade: error: unexpected arguments: --backend cpu (--help lists the options)\n");
  const CliResult spaced = run_cycleshade({"plot", "my part.stl"});  // one argument with a space stays one
  EXPECT_EQ(spaced.err, "cycleshade: error: unexpected argument: my part.stl (--help lists the options)\n");
  const CliResult help = run_cycleshade({"render", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--background"), std::string::npos);
}

}  // namespace
}  // namespace cs::test
