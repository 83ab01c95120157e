#include "cs/core/shading_params.h"

#include "cs/core/mapping_table.h"
#include "cs/core/presets.h"

#include <cmath>
#include <sstream>

namespace cs::core {

std::string to_string(Pattern p) {
  switch (p) {
    case Pattern::None: return "none";
    case Pattern::Cycle: return "cycle";
    case Pattern::Hatched: return "hatched";
    case Pattern::Zebra: return "zebra";
    case Pattern::Isophotes: return "isophotes";
    case Pattern::HighlightLines: return "highlight-lines";
  }
  return "?";
}

std::string to_string(Base b) {
  switch (b) {
    case Base::None: return "none";
    case Base::Phong: return "phong";
    case Base::CoolWarm: return "coolwarm";
  }
  return "?";
}

std::string to_string(HatchCombine c) {
  return c == HatchCombine::Modulate ? "modulate" : "add";
}

std::optional<Pattern> pattern_from_string(const std::string& s) {
  if (s == "none") return Pattern::None;
  if (s == "cycle") return Pattern::Cycle;
  if (s == "hatched") return Pattern::Hatched;
  if (s == "zebra") return Pattern::Zebra;
  if (s == "isophotes") return Pattern::Isophotes;
  if (s == "highlight-lines") return Pattern::HighlightLines;
  return std::nullopt;
}

std::optional<Base> base_from_string(const std::string& s) {
  if (s == "none") return Base::None;
  if (s == "phong") return Base::Phong;
  if (s == "coolwarm") return Base::CoolWarm;
  return std::nullopt;
}

std::optional<Mode> mode_from_string(const std::string& s) {
  if (s == "phong") return Mode::Phong;
  if (s == "coolwarm") return Mode::CoolWarm;
  if (s == "cycle") return Mode::Cycle;
  if (s == "hatched") return Mode::Hatched;
  if (s == "zebra") return Mode::Zebra;
  if (s == "isophotes") return Mode::Isophotes;
  if (s == "highlight-lines") return Mode::HighlightLines;
  return std::nullopt;
}

void apply_mode(ShadingParams& p, Mode m) {
  switch (m) {
    case Mode::Phong:
    case Mode::CoolWarm:
      p.pattern = Pattern::None;
      p.base = m == Mode::Phong ? Base::Phong : Base::CoolWarm;
      p.highlights = true;
      break;
    case Mode::Cycle: p.pattern = Pattern::Cycle; break;
    case Mode::Hatched: p.pattern = Pattern::Hatched; break;
    case Mode::Zebra: {
      // Zebra means the classic look, whatever the preset: the zebra preset's black and white
      // tubes of equal width without a base (issue 23: the default preset's faint stripes
      // over another argument looked like cycle shading). The tubes' direction stays.
      const ShadingParams zebra = *preset("zebra");
      p.pattern = Pattern::Zebra;
      p.base = zebra.base;
      p.cycle = zebra.cycle;
      p.highlights = zebra.highlights;
      break;
    }
    case Mode::Isophotes: p.pattern = Pattern::Isophotes; break;
    case Mode::HighlightLines: p.pattern = Pattern::HighlightLines; break;
  }
}

std::optional<HatchCombine> hatch_combine_from_string(const std::string& s) {
  if (s == "modulate") return HatchCombine::Modulate;
  if (s == "add") return HatchCombine::Add;
  return std::nullopt;
}

namespace {

constexpr double kMinAngle = radians(0.01);
constexpr double kMaxAngle = kPi;
constexpr int kMaxIndex = 100000;

bool finite(const Rgb& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

std::string check_angle(const char* name, double v) {
  if (!std::isfinite(v) || v < kMinAngle || v > kMaxAngle) {
    std::ostringstream s;
    s << name << " must be between 0.01 and 180 degrees, got " << degrees(v);
    return s.str();
  }
  return {};
}

std::string check_mapping(const char* which, const MappingFunction& g) {
  const std::string prefix = std::string(which) + " ";
  if (auto e = check_angle((prefix + "spacing").c_str(), g.spacing); !e.empty()) return e;
  if (auto e = check_angle((prefix + "width").c_str(), g.profile.width); !e.empty()) return e;
  if (g.imax && (*g.imax < 0 || *g.imax > kMaxIndex))
    return prefix + "imax must be between 0 and " + std::to_string(kMaxIndex);
  if (g.weights.size() > static_cast<std::size_t>(kMaxListLength) ||
      g.colours.size() > static_cast<std::size_t>(kMaxListLength))
    return prefix + "weight and colour lists may have at most " + std::to_string(kMaxListLength) + " entries";
  for (double w : g.weights)
    if (!std::isfinite(w)) return prefix + "weights must be finite numbers";
  for (const Rgb& c : g.colours)
    if (!finite(c)) return prefix + "colours must be finite numbers";
  if (!finite(g.gap)) return prefix + "gap colour must be finite";
  return {};
}

std::string check_range(const char* name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << name << " must be between " << lo << " and " << hi << ", got " << v;
    return s.str();
  }
  return {};
}

}  // namespace

std::string validate(const ShadingParams& p) {
  if (auto e = check_mapping("cycle", p.cycle.g); !e.empty()) return e;
  if (auto e = check_mapping("hatch", p.hatch.g); !e.empty()) return e;
  if (auto e = check_range("cycle strength", p.cycle.strength, 0, 10); !e.empty()) return e;
  if (auto e = check_range("hatch strength", p.hatch.strength, 0, 10); !e.empty()) return e;
  if (auto e = check_range("lambert weight", p.cycle.lambert_weight, 0, 1); !e.empty()) return e;
  if (auto e = check_range("ka", p.phong.ka, 0, 10); !e.empty()) return e;
  if (auto e = check_range("kd", p.phong.kd, 0, 10); !e.empty()) return e;
  if (auto e = check_range("ks", p.phong.ks, 0, 10); !e.empty()) return e;
  if (auto e = check_range("ns", p.phong.ns, 0, 100000); !e.empty()) return e;
  if (auto e = check_range("silhouette threshold", p.silhouette.threshold, 0, 1); !e.empty())
    return e;
  if (!finite(p.phong.colour) || !finite(p.silhouette.colour) || !finite(p.cool_warm.cool) ||
      !finite(p.cool_warm.warm) || !finite(p.cool_warm.object))
    return "colours must be finite numbers";
  return {};
}

ShadingParams tinted(const ShadingParams& p, const Rgb& tint) {
  ShadingParams t = p;
  t.phong.colour *= tint;
  t.cool_warm.object *= tint;
  return t;
}

namespace {

// Whether neighbouring stripes of this profile, summed and clamped at 1 as g is, cover
// every angle fully: one tone. Box stripes 2w wide do at d <= 2w; gaussians of sigma w sum
// above 1 everywhere at d <= 2w; two hats sum to 2 - d/w at their midpoint, 1 at d = w;
// ramps w long leave 1 - d/w + 1 - 2d/w + ... before the next, 1 at d = w/3.
bool stripes_leave_no_gap(const MappingFunction& g) {
  const double w = g.profile.width * (1 + 1e-9), d = g.spacing;  // (a spacing given as w/3 in degrees rounds)
  switch (g.profile.kind) {
    case ProfileKind::Box:
    case ProfileKind::Gauss: return d <= 2 * w;
    case ProfileKind::Hat: return d <= w;
    case ProfileKind::Ramp: return d <= w / 3;
  }
  return false;
}

// The spacing above which the stripes leave a gap (what the warning asks for).
const char* gap_spacing(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::Hat: return "a spacing above the width";
    case ProfileKind::Ramp: return "a spacing above a third of the width";
    case ProfileKind::Box:
    case ProfileKind::Gauss: break;
  }
  return "a spacing above twice the width";
}

std::string no_gap_warning(const char* which, const MappingFunction& g) {
  std::ostringstream s;
  s << which << ": a spacing of " << degrees(g.spacing) << " degrees leaves no gap between " << to_string(g.profile.kind)
    << " stripes " << degrees(g.profile.width) << " degrees wide, so they fill the surface with one tone (give "
    << gap_spacing(g.profile.kind) << ", or a narrower width)";
  return s.str();
}

}  // namespace

std::vector<std::string> shading_warnings(const ShadingParams& p) {
  std::vector<std::string> out;
  if (p.pattern == Pattern::None) return out;
  if (p.cycle.strength > 0 && stripes_leave_no_gap(p.cycle.g)) out.push_back(no_gap_warning("stripes", p.cycle.g));
  if (p.pattern == Pattern::Hatched && p.hatch.strength > 0 && stripes_leave_no_gap(p.hatch.g))
    out.push_back(no_gap_warning("hatching", p.hatch.g));
  return out;
}

}  // namespace cs::core
