#pragma once
// What a renderer draws: analytic surfaces and triangle meshes, plus the view that shows
// them well. Scenes own their geometry; renderers only read it.
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "cs/geom/analytic_surface.h"
#include "cs/geom/camera.h"
#include "cs/geom/exact_normals.h"
#include "cs/geom/scalar_volume.h"
#include "cs/geom/transfer_function.h"
#include "cs/geom/triangle_mesh.h"

namespace cs::geom {

// A line drawn over the shaded surfaces (CAD edges coloured by their continuity).
struct Polyline {
  std::vector<Vec3> points;
  core::Rgb colour{1.0};
};

// A short text over the image at a point (a CAD edge's number at its midpoint, render
// --edge-labels). The renderers ignore it; the program draws it into the frame after them.
struct Label {
  Vec3 point;
  std::string text;
  core::Rgb colour{1.0};
};

enum class VolumeMode { Dvr, Mip };

struct VolumeObject {
  std::shared_ptr<const ScalarVolume> volume;
  VolumeMode mode = VolumeMode::Dvr;
  std::shared_ptr<const TransferFunction> transfer;  // colour and opacity by value
  double step = 0.5;  // voxels between samples along a ray
  // DVR: below this gradient magnitude (per voxel, as a share of the transfer window) a
  // sample is not shaded (its normal is noise); shading fades in up to the second value.
  double gradient_lo = 0.002, gradient_hi = 0.02;
};

struct Scene {
  std::string name;
  std::vector<std::shared_ptr<const AnalyticSurface>> surfaces;
  std::vector<TriangleMesh> meshes;
  // Where the meshes tessellate parametric surfaces: their exact normals (may be null).
  std::shared_ptr<const ExactNormals> exact_normals;
  std::vector<Polyline> lines;
  // The camera was composed for the scene (a built-in scene, the paper's figures), not framed
  // from its bounds: it is kept as it is for any image size.
  bool composed_camera = false;
  // What the lines' colours mean, one row per colour (CAD edges: the continuity classes
  // present), for a legend; empty where they mean nothing.
  std::vector<std::pair<std::string, core::Rgb>> line_key;
  std::vector<Label> labels;
  // Curves shaded by the model (spec section 3): field lines drawn as screen-aligned
  // ribbons (RenderSettings::curve_width_px wide), each a polyline of at least 2 points.
  std::vector<std::vector<Vec3>> curves;
  // What the curves' colours (curve_colours) show, for a colour bar; unset when uncoloured.
  struct CurveColourKey {
    std::string quantity, units;  // "speed", "|v| in the field's units"
    std::string colour_map;       // core::ColourMap::named
    double lo = 0, hi = 1;        // the values at the map's ends
  };
  std::optional<CurveColourKey> curve_key;
  // Colours of the curves' points (curves coloured by a scalar through a colour map): empty,
  // or one list per curve with one colour per point, multiplying the model's base colour.
  std::vector<std::vector<core::Rgb>> curve_colours;
  // Volumes drawn by direct volume rendering or maximum intensity projection (their
  // isosurfaces are surfaces: geom::IsoSurface). Composited with the surfaces, depth-correct.
  std::vector<VolumeObject> volumes;
  Camera camera;  // a view that frames the scene

  [[nodiscard]] Bounds bounds() const;
};

// A camera looking at `bounds` from direction `from` (world), framing it with a margin.
[[nodiscard]] Camera framing_camera(const Bounds& bounds, const Vec3& from, double fov_y);
// The first view of a loaded model, field or volume (every loader frames through this):
// from the front-right-above with respect to `up` (z up: from (1.2, -1.6, 1); else from
// (1.2, 1, 1.6)), a 40 degree field of view, `up` as the camera's up.
[[nodiscard]] Camera model_camera(const Bounds& bounds, const Vec3& up);

}  // namespace cs::geom
