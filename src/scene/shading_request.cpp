#include "cs/scene/shading_request.h"

#include "cs/scene/analysis_request.h"

#include <stdexcept>

#include <cs/core/presets.h>
#include <cs/io/preset_json.h>

#include "cs/scene/values.h"

namespace cs::scene {

bool ShadingRequest::preset_is_file() const {
  return preset.find('/') != std::string::npos ||
         (preset.size() > 5 && preset.ends_with(".json"));
}

namespace {

bool on_off(const std::string& option, const std::string& v) {
  if (v == "on") return true;
  if (v == "off") return false;
  throw std::invalid_argument(option + ": expected on or off, got '" + v + "'");
}

core::ProfileKind profile_kind(const std::string& option, const std::string& v) {
  if (auto k = core::profile_kind_from_string(v)) return *k;
  throw std::invalid_argument(option + ": unknown profile '" + v + "' (gauss, hat, box, ramp)");
}

// An angle option, in degrees as given: named and checked here (core::validate checks the
// preset's own, in radians, with the same bounds).
void set_angle(double& target, const std::optional<double>& degrees, const char* option, const char* what) {
  if (!degrees) return;
  check_number(option, *degrees, inclusive(0.01, 180, "degrees"), what);
  target = core::radians(*degrees);
}

void set_weight(double& target, const std::optional<double>& weight, const char* option, const char* what) {
  if (!weight) return;
  check_number(option, *weight, inclusive(0, 10), what);
  target = *weight;
}

}  // namespace

core::ShadingParams ShadingRequest::preset_params() const {
  if (preset_is_file()) return io::read_preset_file(preset);
  if (auto named = core::preset(preset)) return *named;
  throw std::invalid_argument("--preset: unknown preset '" + preset + "' (" + join(core::preset_names()) +
                              ", or a FILE.json)");
}

core::ShadingParams ShadingRequest::resolve() const { return applied_to(preset_params()); }

core::ShadingParams ShadingRequest::applied_to(core::ShadingParams p) const {
  // The analysis modes draw a map instead of the shading (render_settings): the preset stays.
  if (!mode.empty() && !is_analysis_mode(mode)) {
    const auto m = core::mode_from_string(mode);
    if (!m)
      throw std::invalid_argument("--mode: unknown mode '" + mode +
                                  "' (phong, coolwarm, cycle, hatched, zebra, isophotes, highlight-lines, curvature, draft)");
    core::apply_mode(p, *m);
  }
  if (!base.empty()) {
    const auto b = core::base_from_string(base);
    if (!b) throw std::invalid_argument("--base: unknown base '" + base + "' (none, phong, coolwarm)");
    p.base = *b;
  }
  if (!tubes.empty()) {
    if (tubes != "horizontal" && tubes != "vertical")
      throw std::invalid_argument("--tubes: expected horizontal or vertical, got '" + tubes + "'");
    p.zebra.vertical = tubes == "vertical";
  }
  if (!highlights.empty()) p.highlights = on_off("--highlights", highlights);
  if (!arccos.empty()) p.cycle.arccos = on_off("--arccos", arccos);
  if (!profile.empty()) p.cycle.g.profile.kind = profile_kind("--profile", profile);
  if (!hprofile.empty()) p.hatch.g.profile.kind = profile_kind("--hprofile", hprofile);
  if (!combine.empty()) {
    const auto c = core::hatch_combine_from_string(combine);
    if (!c) throw std::invalid_argument("--combine: expected modulate or add, got '" + combine + "'");
    p.hatch.combine = *c;
  }
  set_angle(p.cycle.g.spacing, spacing, "--spacing", "cycle spacing");
  set_angle(p.cycle.g.profile.width, width, "--width", "cycle width");
  set_angle(p.hatch.g.spacing, hspacing, "--hspacing", "hatch spacing");
  set_angle(p.hatch.g.profile.width, hwidth, "--hwidth", "hatch width");
  set_weight(p.cycle.strength, strength, "--strength", "cycle strength");
  set_weight(p.hatch.strength, hstrength, "--hstrength", "hatch strength");
  if (silhouettes) p.silhouette.enabled = true;
  if (auto e = core::validate(p); !e.empty()) throw std::invalid_argument(e);
  return p;
}

}  // namespace cs::scene
