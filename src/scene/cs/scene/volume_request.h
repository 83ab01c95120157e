#pragma once
// How volumes are read and drawn: the mode (iso, dvr, mip) and its parameters, raw layouts, and
// the analytic volumes' sampling.
#include <memory>
#include <optional>
#include <string>

#include <cs/geom/scene.h>
#include <cs/io/read_policy.h>

#include "cs/scene/reporter.h"

namespace cs::scene {

struct VolumeRequest {
  std::string mode = "iso", tf = "grey", tf_window;
  std::optional<double> iso;
  int samples = 64;  // analytic volumes
  double step = 0.5;
  std::string gradient_ramp;  // dvr: lo,hi of the shading's fade-in (default 0.002,0.02)
  std::string gradient = "central";  // geom::parse_gradient_filter
  std::string raw_dims, raw_type = "uint8", raw_spacing, raw_origin, raw_endian = "little";
  std::size_t raw_offset = 0;

  // The volume in `file` (raw with --raw-dims, else by its format).
  [[nodiscard]] std::shared_ptr<geom::ScalarVolume> load(const std::string& file, Reporter& reporter,
                                                         const io::ReadPolicy& policy = {}) const;
  // Samples an axis of the analytic volumes (and bench's): std::invalid_argument unless 2 to 1024.
  static void check_samples(int samples);
  // --gradient (std::invalid_argument naming it if unknown).
  [[nodiscard]] geom::GradientFilter gradient_filter() const;
  // The volume into `scene` with its gradients by --gradient: its isosurface as a surface,
  // or a volume object for dvr/mip. Notes to `reporter` say which iso value was chosen
  // when not given.
  void add_to_scene(geom::Scene& scene, std::shared_ptr<geom::ScalarVolume> volume, Reporter& reporter) const;
};

}  // namespace cs::scene
