#include "cs/scene/benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <iterator>

#include <tbb/task_arena.h>
#include <tbb/version.h>

#include <cs/core/presets.h>
#include <cs/core/sanitizers.h>
#include <cs/geom/benchmark_scenes.h>

#include "cs/scene/build_info.h"  // generated at build time (src/scene/build_info.cmake): CS_GIT_COMMIT
#include "cs/scene/values.h"
#include "cs/scene/volume_request.h"

// Set by src/scene/CMakeLists.txt; Embree's version comes from CMake because only
// render/cpu may include Embree (scripts/check-layers).
#ifndef CS_BUILD_TYPE
#define CS_BUILD_TYPE ""
#endif
#ifndef CS_EMBREE_VERSION
#define CS_EMBREE_VERSION ""
#endif

namespace cs::scene {
namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

struct Mode {
  std::string name, eval;
  bool aa;
};

std::string or_unknown(std::string s) { return s.empty() ? "unknown" : s; }

// Now, in UTC, as ISO 8601 ("2026-12-17T09:38:50Z").
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  char text[32] = "";
  if (gmtime_r(&now, &utc)) std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// /proc/cpuinfo's first "model name" (x86; other machines may name none).
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0)
      if (const auto colon = line.find(':'); colon != std::string::npos) {
        const auto first = line.find_first_not_of(" \t", colon + 1);
        return first == std::string::npos ? "" : line.substr(first);
      }
  return "";
}

// An argument as a POSIX shell reads it back: as is where it is plain, else in single quotes.
std::string shell_quoted(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                           "0123456789_@%+=:,./-") == std::string::npos;
  if (plain) return arg;
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// This process's arguments, NUL-separated in /proc/self/cmdline.
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  for (std::size_t begin = 0; begin < all.size();) {
    const std::size_t end = std::min(all.find('\0', begin), all.size());
    line += (line.empty() ? "" : " ") + shell_quoted(all.substr(begin, end - begin));
    begin = end + 1;
  }
  return line;
}

std::string build_type() {
  std::string type = or_unknown(CS_BUILD_TYPE);
  if (kAddressSanitizer) type += " (AddressSanitizer)";
  return type;
}

// What every record of one run carries about where and how it ran.
io::BenchRecord provenance(const BenchRequest& o) {
  io::BenchRecord r;
  r.commit = or_unknown(CS_GIT_COMMIT);
  r.date = or_unknown(utc_now());
  r.cpu = or_unknown(cpu_model());
  r.threads = tbb::this_task_arena::max_concurrency();
  r.build_type = build_type();
  r.embree_version = or_unknown(CS_EMBREE_VERSION);
  r.tbb_version = std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR);
  r.command_line = or_unknown(o.command_line.empty() ? own_command_line() : o.command_line);
  return r;
}

// Keeps a scenario's scene uploaded across its modes' calls (gl), and lets it go before
// the scene does, also when a row throws.
class KeptUpload {
 public:
  KeptUpload(render::Renderer& renderer, const geom::Scene& scene) : renderer_(renderer) {
    renderer_.keep_uploaded(&scene);
  }
  ~KeptUpload() {
    try {
      renderer_.keep_uploaded(nullptr);
    } catch (...) {  // a lost context: nothing left to let go of, and a destructor must not throw
    }
  }
  KeptUpload(const KeptUpload&) = delete;
  KeptUpload& operator=(const KeptUpload&) = delete;

 private:
  render::Renderer& renderer_;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

core::ShadingParams mode_params(const std::string& name) {
  if (name == "phong") return *core::preset("phong");
  core::ShadingParams p = *core::preset("default");
  if (name == "hatched") p.pattern = core::Pattern::Hatched;
  if (name == "zebra") p.pattern = core::Pattern::Zebra;  // the same mapping function, another argument
  return p;
}

}  // namespace

const std::vector<std::string>& benchmark_scenarios() {
  static const std::vector<std::string> names{"floor", "quad", "car", "big", "iso", "dvr"};
  return names;
}

std::vector<io::BenchRecord> run_benchmark(const BenchRequest& o, render::Renderer& renderer, Reporter& reporter) {
  const int width = o.width, height = o.height;
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("--size: width and height must be from 1 to 16384 pixels, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  check_count("--frames", o.frames, 0, 100000, "frames", "", " (0: about 2 seconds' worth)");
  check_count("--warmup", o.warmup, 0, 1000, "frames");
  VolumeRequest::check_samples(o.volume_samples);
  check_count("--big-triangles", o.big_triangles, 2, 200'000'000, "triangles");
  const auto& known = benchmark_scenarios();
  for (const std::string& s : o.scenarios)
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::invalid_argument("--scenario: unknown scenario '" + s + "' (" + join(known) + ")");
  if (o.scenarios.empty() && o.model.empty()) throw std::invalid_argument("--scenario: no scenario given");
  std::vector<std::string> scenarios = o.scenarios;
  if (!o.model.empty()) scenarios.push_back("model");

  const io::BenchRecord run = provenance(o);  // the run's start: its date
  std::vector<io::BenchRecord> records;
  for (const std::string& scenario : scenarios) {
    geom::Scene scene;
    std::vector<Mode> modes;
    std::string name = scenario;  // as recorded
    if (scenario == "model") {
      SceneRequest load = o.model_request;
      load.model = o.model;
      load.size = std::to_string(width) + "x" + std::to_string(height);
      reporter.message(Level::Status, "loading " + o.model + " ...");
      scene = load_scene(load, reporter);
      scene.camera = render_settings(load, scene).camera;  // the first view render would show
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"cycle", "direct", false},
               {"hatched", "lut", false}, {"cycle", "lut", true}};
      name = "model:" + std::filesystem::path(o.model).filename().string();
    } else if (scenario == "floor") {  // the speed of light: the quad's formulas in a minimal program
      scene = geom::quad_scene(static_cast<double>(width) / height);
      modes = {{"phong", "direct", false}, {"cycle", "direct", false}, {"hatched", "direct", false}};
    } else if (scenario == "quad") {
      scene = geom::quad_scene(static_cast<double>(width) / height);
      modes = {{"phong", "direct", false}, {"cycle", "lut", false}, {"cycle", "direct", false},
               {"hatched", "lut", false}, {"cycle", "lut", true}, {"zebra", "lut", false}};
    } else if (scenario == "iso" || scenario == "dvr") {
      reporter.message(Level::Status, "sampling the " + std::to_string(o.volume_samples) + "^3 volume...");
      scene = geom::volume_bench_scene(o.volume_samples, scenario == "dvr");
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"hatched", "lut", false}};
    } else {
      reporter.message(Level::Status, "building the " + scenario + " mesh...");
      scene = scenario == "car" ? geom::body_scene(geom::kPaperCarTriangles, false)
                                : geom::body_scene(static_cast<std::size_t>(o.big_triangles), true);
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"hatched", "lut", false}};
    }
    long long triangles = 0;
    for (const auto& m : scene.meshes) triangles += static_cast<long long>(m.triangle_count());
    if (scenario == "floor") triangles = 1;  // one full-screen triangle
    const KeptUpload kept(renderer, scene);
    for (const Mode& mode : modes) {
      render::RenderSettings s;
      s.width = width, s.height = height;
      s.camera = scene.camera;
      s.shading = mode_params(mode.name);
      s.eval = mode.eval == "lut" ? core::Eval::Lut : core::Eval::Direct;
      s.aa = mode.aa;
      if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
      const auto time = [&](int count) {
        if (scenario != "floor") return renderer.frame_seconds(scene, s, o.warmup, count);
        std::vector<double> t = renderer.floor_frame_seconds(s, o.warmup, count);
        if (t.empty())
          throw std::invalid_argument("--scenario floor: the " + renderer.backend() +
                                      " backend has no minimal program to time (the floor is gl's: --backend gl)");
        return t;
      };
      int frames = o.frames;
      if (frames == 0) {  // automatic: about two seconds of frames, at least 3
        const double one = time(1).front();
        frames = static_cast<int>(std::clamp(2.0 / std::max(one, 1e-6), 3.0, 500.0));
      }
      const std::vector<double> each = time(frames);
      double sum = 0;
      for (const double t : each) sum += t;
      const double seconds = sum / static_cast<double>(each.size());
      io::BenchRecord r = run;
      r.scenario = name, r.mode = mode.name, r.eval = mode.eval, r.aa = mode.aa;
      r.backend = renderer.backend(), r.renderer = renderer.device();
      r.width = width, r.height = height, r.triangles = triangles, r.frames = frames;
      r.ms_per_frame = 1000 * seconds, r.fps = 1 / seconds;
      r.mpixel_per_s = width * static_cast<double>(height) / seconds / 1e6;
      r.mtriangle_per_s = static_cast<double>(triangles) / seconds / 1e6;
      r.peak_rss_mb = peak_rss_mb();
      r.ms_min = 1000 * *std::min_element(each.begin(), each.end());
      r.ms_median = 1000 * median(each);
      r.ms_max = 1000 * *std::max_element(each.begin(), each.end());
      char line[512];
      std::snprintf(line, sizeof line, "%-5s %-8s %-6s aa=%-3s %9.2f ms/frame", name.c_str(), mode.name.c_str(),
                    mode.eval.c_str(), mode.aa ? "on" : "off", r.ms_per_frame);
      reporter.message(Level::Status, line);
      records.push_back(r);
      if (reporter.cancelled()) throw Cancelled();
    }
  }
  return records;
}

}  // namespace cs::scene

