#pragma once
// The one parameter struct of the shading model: core evaluates it, the renderers pass it
// on unchanged. Angles in radians. See docs/model.md for how the terms combine.
#include <optional>
#include <string>
#include <vector>

#include "cs/core/illumination.h"
#include "cs/core/mapping_function.h"

namespace cs::core {

// What replaces (or joins) the specular term.
enum class Pattern {
  None,     // plain illumination (Phong or cool/warm)
  Cycle,    // cycle shading, Eq. 2-3
  Hatched,  // cycle shading plus hatching, Eq. 4-5
  Zebra,    // classic reflection lines: g_c over the angle of a tube tunnel (reflection_lines.h)
  Isophotes,  // lines of constant N.L: g_c over arccos(N.L), the diffuse term's cycle shading
  HighlightLines,  // Beier and Chen's highlight lines of linear lights far away: g_c over the
                   // normal's angle about the tubes' axis (reflection_lines.h), view-independent
                   // but for the frame the tubes are fixed in
};

// Ordinary illumination underneath the pattern.
enum class Base { None, Phong, CoolWarm };

// How the hatched pattern joins the cycle pattern.
enum class HatchCombine {
  Modulate,  // P_c * lerp(1, P_h, kh * fade): one pattern as colour, the other as luminance (Fig. 10)
  Add,       // gap + (P_c - gap) + kh * fade * (P_h - gap): both around a grey gap (Fig. 9d)
};

struct CycleParams {
  MappingFunction g;           // g_c
  bool arccos = true;          // alpha = arccos(R.V) (Eq. 2); off: alpha = (1 - R.V) pi / 2 (Fig. 4)
  double strength = 0.6;       // kc: weight of the pattern added to the base
  double lambert_weight = 0.75;  // wt of w(d) = wt d + (1 - wt)

  bool operator==(const CycleParams&) const = default;
};

struct HatchParams {
  MappingFunction g;  // g_h, over the angle of Eq. 4/5 (same arccos setting as the cycle term)
  double strength = 0.6;  // kh
  HatchCombine combine = HatchCombine::Modulate;

  bool operator==(const HatchParams&) const = default;
};

// Reflection lines (Pattern::Zebra): g_c is evaluated over the angle of the reflected view
// ray about the tube axis instead of alpha; spacing, width, profile and colours as for cycles.
// Highlight lines (Pattern::HighlightLines) take the same tubes and the normal's angle.
struct ZebraParams {
  bool vertical = false;  // tubes along the image's up (vertical stripes); off: along its right

  bool operator==(const ZebraParams&) const = default;
};

// Silhouette lines: where the (viewer-facing) normal is nearly perpendicular to V.
struct SilhouetteParams {
  bool enabled = false;
  double threshold = 0.2;  // line where N.V < threshold
  Rgb colour{0.0};

  bool operator==(const SilhouetteParams&) const = default;
};

struct ShadingParams {
  Pattern pattern = Pattern::Cycle;
  Base base = Base::Phong;
  bool highlights = false;  // add the Phong specular term (ks) on top
  PhongParams phong;
  CoolWarmParams cool_warm;
  CycleParams cycle;
  HatchParams hatch;
  ZebraParams zebra;
  SilhouetteParams silhouette;

  // Every field, so that a round trip (JSON, the ParaView plugin) can be checked whole.
  bool operator==(const ShadingParams&) const = default;
};

// Names for the enums (CLI, JSON); nullopt for an unknown name.
[[nodiscard]] std::string to_string(Pattern p);
[[nodiscard]] std::string to_string(Base b);
[[nodiscard]] std::string to_string(HatchCombine c);
[[nodiscard]] std::optional<Pattern> pattern_from_string(const std::string& s);
[[nodiscard]] std::optional<Base> base_from_string(const std::string& s);
[[nodiscard]] std::optional<HatchCombine> hatch_combine_from_string(const std::string& s);

// The programs' --mode and the ParaView plugin's Mode, applied to a preset: a pattern over
// the preset's base illumination, or plain illumination (Phong or cool/warm, no pattern,
// with highlights); zebra is the zebra preset's tubes without a base, whatever the preset.
enum class Mode { Phong, CoolWarm, Cycle, Hatched, Zebra, Isophotes, HighlightLines };
// "phong" .. "zebra", "isophotes", "highlight-lines"
[[nodiscard]] std::optional<Mode> mode_from_string(const std::string& s);
void apply_mode(ShadingParams& p, Mode m);

// The parameters for an object of its own colour (a CAD file's colours): the surface
// colour of Phong and the object colour of cool/warm multiplied by `tint`, the rest kept.
[[nodiscard]] ShadingParams tinted(const ShadingParams& p, const Rgb& tint);

// Empty if the parameters can be evaluated, else one line naming the first bad value.
// Limits keep tables and sums bounded: spacing and widths in [0.01 deg, 180 deg].
[[nodiscard]] std::string validate(const ShadingParams& p);

// Valid parameters that will not show what the user wants, one line each (empty: none):
// stripes whose spacing leaves no gap between neighbours for their profile (a box or gauss
// at most twice its width apart, a hat at most its width, a ramp at most a third of it),
// which fill the surface with one tone.
[[nodiscard]] std::vector<std::string> shading_warnings(const ShadingParams& p);

}  // namespace cs::core
