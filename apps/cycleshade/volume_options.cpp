#include "volume_options.h"

#include <cstdio>

#include <cs/geom/iso_surface.h>
#include <cs/geom/scalar_volume.h>
#include <cs/io/file_extension.h>
#include <cs/io/transfer_function_file.h>
#include <cs/io/volume_file.h>

#include "cli_values.h"

namespace cs::app {

void VolumeOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--volume-mode", mode,
                 "Volumes: iso (the isosurface) | dvr (direct volume rendering) | mip (maximum intensity projection)")
      ->capture_default_str();
  cmd.add_option("--iso", iso,
                 "Volumes: the isosurface's value (default: the middle of a file's range; 0.5 for marschner-lobb, 0 "
                 "for the SDFs)");
  cmd.add_option("--volume-samples", samples, "Analytic volumes: samples an axis")->capture_default_str();
  cmd.add_option("--tf", tf,
                 "dvr, mip: transfer function: " + join(geom::TransferFunction::preset_names()) +
                     ", or a JSON file (ours, or a ParaView colour map)")
      ->capture_default_str();
  cmd.add_option("--tf-window", tf_window, "dvr, mip: lo,hi the transfer function spans (default: the volume's range)");
  cmd.add_option("--volume-step", step, "dvr, mip: voxels between samples along a ray")->capture_default_str();
  cmd.add_option("--gradient-ramp", gradient_ramp,
                 "dvr: samples are shaded from gradient lo to full at hi (per voxel, as a share of the transfer "
                 "window; default 0.002,0.02); below lo they show the transfer colour unshaded, so noise does not sparkle");
  cmd.add_option("--gradient", gradient,
                 "Volumes: the shading normal's gradient: central (differences on the fly) | central-precomputed "
                 "(stored, 12 bytes a sample) | sobel (3x3x3 Sobel, stored: smoother on noisy scans)")
      ->capture_default_str();
  cmd.add_option("--raw-dims", raw_dims, "MODEL is raw samples: NXxNYxNZ (then --raw-type, --raw-spacing, ...)");
  cmd.add_option("--raw-type", raw_type, "Raw: int8 uint8 int16 uint16 int32 uint32 float32 float64")->capture_default_str();
  cmd.add_option("--raw-spacing", raw_spacing, "Raw: voxel size x,y,z (default 1,1,1)");
  cmd.add_option("--raw-origin", raw_origin, "Raw: the first voxel's position x,y,z (default 0,0,0)");
  cmd.add_option("--raw-endian", raw_endian, "Raw: little | big")->capture_default_str();
  cmd.add_option("--raw-offset", raw_offset, "Raw: header bytes to skip")->capture_default_str();
}

geom::GradientFilter VolumeOptions::gradient_filter() const {
  const auto f = geom::parse_gradient_filter(gradient);
  if (!f) throw std::invalid_argument("--gradient: expected central, central-precomputed or sobel, got '" + gradient + "'");
  return *f;
}

std::shared_ptr<geom::ScalarVolume> VolumeOptions::load(const std::string& file) const {
  if (raw_dims.empty())
    return std::make_shared<geom::ScalarVolume>(io::read_volume(file, [&](const std::string& n) {
      std::fprintf(stderr, "cycleshade: note: %s: %s\n", file.c_str(), n.c_str());
    }));
  io::RawLayout l;
  const auto d = parse_dims("--raw-dims", raw_dims);
  l.dims = {d[0], d[1], d[2]};
  l.type = raw_type;
  if (!raw_spacing.empty()) l.spacing = parse_vec3("--raw-spacing", raw_spacing);
  if (!(l.spacing.x > 0 && l.spacing.y > 0 && l.spacing.z > 0)) throw std::invalid_argument("--raw-spacing: must be positive");
  if (!raw_origin.empty()) l.origin = parse_vec3("--raw-origin", raw_origin);
  if (raw_endian != "little" && raw_endian != "big")
    throw std::invalid_argument("--raw-endian: expected little or big, got '" + raw_endian + "'");
  l.big_endian = raw_endian == "big";
  l.offset = raw_offset;
  return std::make_shared<geom::ScalarVolume>(io::read_raw_volume(file, l));
}

void VolumeOptions::add_to_scene(geom::Scene& scene, std::shared_ptr<geom::ScalarVolume> volume) const {
  if (mode != "iso" && mode != "dvr" && mode != "mip")
    throw std::invalid_argument("--volume-mode: expected iso, dvr or mip, got '" + mode + "'");
  if (samples < 2 || samples > 1024) throw std::invalid_argument("--volume-samples: 2 to 1024");
  volume->set_gradient_filter(gradient_filter());
  const auto [lo, hi] = volume->range();
  const std::string& name = volume->name();
  if (mode == "iso") {
    double value = 0.5 * (lo + hi);
    if (iso) {
      value = *iso;
      if (!(value > lo && value < hi))
        throw std::invalid_argument("--iso " + format_number(value) + ": outside the volume's range " + format_number(lo) +
                                    " to " + format_number(hi) + ", so there is no surface");
    } else {
      std::fprintf(stderr, "cycleshade: note: %s: isosurface at %s, the middle of its range %s to %s (--iso)\n", name.c_str(),
                   format_number(value).c_str(), format_number(lo).c_str(), format_number(hi).c_str());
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
  if (!(step >= 0.05 && step <= 4)) throw std::invalid_argument("--volume-step: 0.05 to 4 voxels");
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

}  // namespace cs::app
