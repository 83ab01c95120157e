#include "cs/scene/volume_request.h"


#include <cs/geom/iso_surface.h>
#include <cs/geom/scalar_volume.h>
#include <cs/io/file_extension.h>
#include <cs/io/transfer_function_file.h>
#include <cs/io/volume_file.h>

#include "cs/scene/values.h"

namespace cs::scene {

void VolumeRequest::check_samples(int samples) {
  // "2 to 1024" as before (scripts match it), both accepted.
  if (samples < 2 || samples > 1024)
    throw std::invalid_argument("--volume-samples: 2 to 1024 samples an axis, got " + std::to_string(samples));
}

geom::GradientFilter VolumeRequest::gradient_filter() const {
  const auto f = geom::parse_gradient_filter(gradient);
  if (!f) throw std::invalid_argument("--gradient: expected central, central-precomputed or sobel, got '" + gradient + "'");
  return *f;
}

std::shared_ptr<geom::ScalarVolume> VolumeRequest::load(const std::string& file, Reporter& reporter,
                                                      const io::ReadPolicy& policy) const {
  if (raw_dims.empty())
    return std::make_shared<geom::ScalarVolume>(io::read_volume(file, [&](const std::string& n) {
      reporter.message(Level::Note, file + ": " + n);
    }, policy));
  io::RawLayout l;
  const auto d = parse_dims("--raw-dims", raw_dims);
  l.dims = {d[0], d[1], d[2]};
  l.type = raw_type;
  if (!raw_spacing.empty()) l.spacing = parse_vec3("--raw-spacing", raw_spacing);
  if (!(l.spacing.x > 0 && l.spacing.y > 0 && l.spacing.z > 0)) throw std::invalid_argument("--raw-spacing: each of x,y,z must be above 0 (model units), got '" + raw_spacing + "'");
  if (!raw_origin.empty()) l.origin = parse_vec3("--raw-origin", raw_origin);
  if (raw_endian != "little" && raw_endian != "big")
    throw std::invalid_argument("--raw-endian: expected little or big, got '" + raw_endian + "'");
  l.big_endian = raw_endian == "big";
  l.offset = raw_offset;
  return std::make_shared<geom::ScalarVolume>(io::read_raw_volume(file, l, policy));
}

void VolumeRequest::add_to_scene(geom::Scene& scene, std::shared_ptr<geom::ScalarVolume> volume,
                                 Reporter& reporter) const {
  if (mode != "iso" && mode != "dvr" && mode != "mip")
    throw std::invalid_argument("--volume-mode: expected iso, dvr or mip, got '" + mode + "'");
  check_samples(samples);
  volume->set_gradient_filter(gradient_filter());
  const auto [lo, hi] = volume->range();
  const std::string& name = volume->name();
  if (mode == "iso") {
    double value = 0.5 * (lo + hi);
    if (iso) {
      value = *iso;
      // The value first, as before (scripts match "--iso 5: outside the volume's range").
      if (!exclusive(lo, hi).contains(value))
        throw std::invalid_argument("--iso " + exact_number(value) + ": outside the volume's range " + format_number(lo) +
                                    " to " + format_number(hi) + ", so there is no surface: it must be " +
                                    exclusive(lo, hi).text());
    } else {
      reporter.message(Level::Note, name + ": isosurface at " + format_number(value) + ", the middle of its range " +
                                        format_number(lo) + " to " + format_number(hi) + " (--iso)");
    }
    scene.surfaces.push_back(std::make_shared<geom::IsoSurface>(std::move(volume), value));
    return;
  }
  if (iso) throw std::invalid_argument("--iso is for --volume-mode iso");
  auto [wlo, whi] = std::pair<double, double>(lo, hi);
  if (!tf_window.empty()) std::tie(wlo, whi) = parse_pair("--tf-window", tf_window);
  if (!(whi > wlo)) throw std::invalid_argument("--tf-window: expected lo,hi with lo < hi (the volume is constant?)");
  auto transfer = geom::TransferFunction::preset(tf, wlo, whi);
  if (!transfer && io::lower_extension(tf) == ".json") transfer = io::read_transfer_function(tf, wlo, whi);
  if (!transfer)
    throw std::invalid_argument("--tf: expected " + join(geom::TransferFunction::preset_names()) + " or a .json file, got '" +
                                tf + "'");
  check_number("--volume-step", step, inclusive(0.05, 4, "voxels"));
  geom::VolumeObject v;
  v.volume = std::move(volume);
  v.mode = mode == "mip" ? geom::VolumeMode::Mip : geom::VolumeMode::Dvr;
  v.transfer = std::make_shared<geom::TransferFunction>(std::move(*transfer));
  v.step = step;
  if (!gradient_ramp.empty()) {
    std::tie(v.gradient_lo, v.gradient_hi) = parse_pair("--gradient-ramp", gradient_ramp);
    if (!(v.gradient_lo >= 0 && v.gradient_hi > v.gradient_lo))
      throw std::invalid_argument("--gradient-ramp: expected lo,hi with 0 <= lo < hi, got '" + gradient_ramp + "'");
  }
  scene.volumes.push_back(std::move(v));
}

}  // namespace cs::scene
