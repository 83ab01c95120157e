#include "vtkCycleShadingRepresentation.h"

#include <stdexcept>

#include "vtkCycleShadingMapper.h"
#include "vtkObjectFactory.h"

#include <cs/core/presets.h>
#include <cs/core/profile.h>

vtkStandardNewMacro(vtkCycleShadingRepresentation);

vtkCycleShadingRepresentation::vtkCycleShadingRepresentation() {
  // Our mapper in place of the superclass's; SetupDefaults connects the new ones.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkCycleShadingMapper::New();
  this->LODMapper = vtkCycleShadingMapper::New();
  this->SetupDefaults();
  this->UpdateShading();
}

namespace {

// The representation's properties on a preset, as `cycleshade render`'s options are.
cs::core::ShadingParams apply(cs::core::ShadingParams p, int mode, int profile, double spacing, double width,
                              double hatch_spacing, double hatch_width) {
  switch (mode) {
    case 0: break;
    case 1: p.pattern = cs::core::Pattern::Cycle; break;
    case 2: p.pattern = cs::core::Pattern::Hatched; break;
    case 3: p.pattern = cs::core::Pattern::Zebra; break;
    case 4:
    case 5:
      p.pattern = cs::core::Pattern::None;
      p.base = mode == 4 ? cs::core::Base::Phong : cs::core::Base::CoolWarm;
      p.highlights = true;
      break;
    default: throw std::invalid_argument("mode: 0 to 5, got " + std::to_string(mode));
  }
  if (profile < 0 || profile > 4) throw std::invalid_argument("profile: 0 to 4, got " + std::to_string(profile));
  if (profile > 0) p.cycle.g.profile.kind = static_cast<cs::core::ProfileKind>(profile - 1);
  if (spacing != 0) p.cycle.g.spacing = cs::core::radians(spacing);
  if (width != 0) p.cycle.g.profile.width = cs::core::radians(width);
  if (hatch_spacing != 0) p.hatch.g.spacing = cs::core::radians(hatch_spacing);
  if (hatch_width != 0) p.hatch.g.profile.width = cs::core::radians(hatch_width);
  return p;
}

}  // namespace

void vtkCycleShadingRepresentation::UpdateShading() {
  try {
    const auto preset = cs::core::preset(this->Preset);
    if (!preset) throw std::invalid_argument("unknown preset '" + this->Preset + "'");
    cs::render::ParaViewShading s;
    s.params = apply(*preset, this->Mode, this->Profile, this->Spacing, this->Width, this->HatchSpacingDegrees,
                     this->HatchWidthDegrees);
    s.light = {this->Light[0], this->Light[1], this->Light[2]};
    if (!(this->AntiAliasingSpacing > 0)) throw std::invalid_argument("anti-aliasing spacing must be positive");
    s.aa_spacing_px = this->AntiAliasing ? this->AntiAliasingSpacing : 0.0;
    for (vtkMapper* m : {this->Mapper, this->LODMapper})
      static_cast<vtkCycleShadingMapper*>(m)->SetShading(s, this->LightFixedTo == 1);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< "Cycle Shading: " << e.what() << " (the last good parameters stay)");
  }
  this->Modified();
}

void vtkCycleShadingRepresentation::SetCycleShadingPreset(const char* name) {
  this->Preset = name ? name : "";
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleShadingMode(int mode) {
  this->Mode = mode;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleSpacing(double degrees) {
  this->Spacing = degrees;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleWidth(double degrees) {
  this->Width = degrees;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetHatchSpacing(double degrees) {
  this->HatchSpacingDegrees = degrees;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetHatchWidth(double degrees) {
  this->HatchWidthDegrees = degrees;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleProfile(int profile) {
  this->Profile = profile;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleLightDirection(double x, double y, double z) {
  this->Light[0] = x, this->Light[1] = y, this->Light[2] = z;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleLightFixedTo(int frame) {
  this->LightFixedTo = frame;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCyclePatternAntiAliasing(int on) {
  this->AntiAliasing = on;
  this->UpdateShading();
}
void vtkCycleShadingRepresentation::SetCycleAntiAliasingSpacing(double pixels) {
  this->AntiAliasingSpacing = pixels;
  this->UpdateShading();
}

void vtkCycleShadingRepresentation::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << this->Preset << ", mode " << this->Mode << ", spacing " << this->Spacing << "\n";
}
