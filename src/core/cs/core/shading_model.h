#pragma once
// Shading one point of a surface: all terms of the model from N, L, V and the image axes.
#include <memory>

#include "cs/core/mapping_table.h"
#include "cs/core/shading_params.h"

namespace cs::core {

// How the mapping functions are evaluated: summed on the fly, or looked up in tables.
enum class Eval { Direct, Lut };

// Everything known at a surface point, as unit vectors in world space.
struct SurfacePoint {
  Vec3 normal;     // N, turned to face the viewer (N.V >= 0)
  Vec3 to_light;   // L
  Vec3 to_viewer;  // V
  Vec3 up;         // U, the image's up vector
};

// Everything known at a point of a curve (a streamline drawn as a line or ribbon).
struct CurvePoint {
  Vec3 tangent;    // T, unit (either sign)
  Vec3 to_light;   // L
  Vec3 to_viewer;  // V
  Vec3 up;         // U, the image's up vector
};

// The arguments of g_c and g_h at a point, before any table or level.
struct PatternArguments {
  double r_dot_v = 1;  // R.V
  double cycle = 0;    // argument of g_c: arccos(R.V), or (1 - R.V) pi/2 with arccos off
  double hatch = 0;    // argument of g_h, from Eq. 5 likewise; 0 where undefined
  bool hatch_defined = false;  // false at perfect and opposite reflection
};

// Anti-aliasing levels (spec section 4); 0 is the unfiltered function.
struct Levels {
  double cycle = 0;
  double hatch = 0;
};

// The shaded colour and the intermediate terms (the renderer's AOVs).
struct ShadingTerms {
  Rgb colour{0};    // final colour, clamped to [0, 1]
  double s_c = 0;   // g_c at the cycle argument: raw sum (filtered when a level is given)
  double s_h = 0;   // g_h at the hatch argument, before fading (filtered likewise)
  double fade = 0;  // hatch fading weight, 0 at perfect and opposite reflection
  double alpha = 0; // arccos(R.V), radians
  double n_dot_l = 0;
};

class ShadingModel {
 public:
  // `params` must pass validate(). With Eval::Lut the 1D and 2D tables are built here.
  ShadingModel(ShadingParams params, Eval eval);
  ~ShadingModel();
  ShadingModel(ShadingModel&&) noexcept;
  ShadingModel& operator=(ShadingModel&&) noexcept;

  [[nodiscard]] PatternArguments arguments(const SurfacePoint& p) const;
  // Only the arguments the colour of this model's pattern reads (R.V always; the cycle
  // argument unless the pattern is none; the hatching's only when hatched), the rest left
  // at their defaults: for frames without AOVs (an arccos each costs more than a table lookup).
  [[nodiscard]] PatternArguments colour_arguments(const SurfacePoint& p) const;
  // With `all_terms` false only what the colour needs is evaluated: s_c and s_h stay 0
  // where the pattern does not use them, and alpha 0 (faster, for frames without AOVs).
  // `tint` as for shade_curve (volume samples coloured by a transfer function).
  [[nodiscard]] ShadingTerms shade(const SurfacePoint& p, const Levels& levels = {}, bool all_terms = true,
                                   const Rgb& tint = Rgb{1.0}) const;
  // shade() with the point's arguments already taken (arguments(p), by this model or one of
  // the same pattern: a renderer that needed them for the levels does not take them twice;
  // colour_arguments(p) where `all_terms` is false).
  [[nodiscard]] ShadingTerms shade_at(const SurfacePoint& p, const PatternArguments& a, const Levels& levels = {},
                                      bool all_terms = true) const;

  // Curves in R^3 (spec section 3): R.V from Eq. 7, the hatching angle from Eq. 8, and the
  // diffuse cosine of illuminated lines (Zoeckler et al. 1996), sqrt(1 - (L.T)^2), in place
  // of N.L (it is N.L for the normal in the plane of L and T). No silhouettes.
  [[nodiscard]] PatternArguments curve_arguments(const CurvePoint& p) const;
  // `tint` multiplies the base colour (Phong's, cool/warm's object) as tinted() does:
  // curves coloured by a scalar.
  [[nodiscard]] ShadingTerms shade_curve(const CurvePoint& p, const Levels& levels = {}, bool all_terms = true,
                                         const Rgb& tint = Rgb{1.0}) const;

  // g_c and g_h at an argument and level, by the chosen evaluation.
  [[nodiscard]] MappingValue cycle_value(double argument, double level) const;
  [[nodiscard]] MappingValue hatch_value(double argument, double level) const;

  [[nodiscard]] const ShadingParams& params() const { return params_; }
  [[nodiscard]] Eval eval() const { return eval_; }

 private:
  // The terms from the pattern arguments and the diffuse cosine (surfaces and curves alike).
  [[nodiscard]] ShadingTerms terms(const PatternArguments& a, double diffuse_cosine, const Levels& levels,
                                   bool all_terms, const Rgb& tint = Rgb{1.0}) const;

  struct Tables;
  ShadingParams params_;
  Eval eval_;
  std::unique_ptr<Tables> tables_;
};

// The argument of a mapping function for a cosine d: arccos(d), or (1 - d) pi / 2.
[[nodiscard]] double pattern_argument(double cosine, bool arccos);

}  // namespace cs::core
