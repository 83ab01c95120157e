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
  // The XML's order: 1 cycle, 2 hatched, 3 zebra, 4 Phong, 5 cool/warm, 6 isophotes, 7 highlight lines.
  constexpr cs::core::Mode modes[] = {cs::core::Mode::Cycle,     cs::core::Mode::Hatched, cs::core::Mode::Zebra,
                                      cs::core::Mode::Phong,     cs::core::Mode::CoolWarm, cs::core::Mode::Isophotes,
                                      cs::core::Mode::HighlightLines};
  if (mode < 0 || mode > 7) throw std::invalid_argument("mode: 0 to 7, got " + std::to_string(mode));
  if (mode > 0) cs::core::apply_mode(p, modes[mode - 1]);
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
    const auto shaders = vtkCycleShadingMapper::MakeShaders(s, this->LightFixedTo == 1);
    for (vtkMapper* m : {this->Mapper, this->LODMapper}) static_cast<vtkCycleShadingMapper*>(m)->SetShaders(shaders);
  } catch (const std::exception& e) {
    vtkErrorMacro(<< "Cycle Shading: " << e.what() << " (the last good parameters stay)");
  }
  this->Modified();
}

// Each property: the value, then the shading made anew from all of them.
void vtkCycleShadingRepresentation::SetCycleShadingPreset(const char* name) { this->Set(this->Preset, std::string(name ? name : "")); }
void vtkCycleShadingRepresentation::SetCycleShadingMode(int mode) { this->Set(this->Mode, mode); }
void vtkCycleShadingRepresentation::SetCycleSpacing(double degrees) { this->Set(this->Spacing, degrees); }
void vtkCycleShadingRepresentation::SetCycleWidth(double degrees) { this->Set(this->Width, degrees); }
void vtkCycleShadingRepresentation::SetHatchSpacing(double degrees) { this->Set(this->HatchSpacingDegrees, degrees); }
void vtkCycleShadingRepresentation::SetHatchWidth(double degrees) { this->Set(this->HatchWidthDegrees, degrees); }
void vtkCycleShadingRepresentation::SetCycleProfile(int profile) { this->Set(this->Profile, profile); }
void vtkCycleShadingRepresentation::SetCycleLightDirection(double x, double y, double z) {
  this->Set(this->Light, std::array<double, 3>{x, y, z});
}
void vtkCycleShadingRepresentation::SetCycleLightFixedTo(int frame) { this->Set(this->LightFixedTo, frame); }
void vtkCycleShadingRepresentation::SetCyclePatternAntiAliasing(int on) { this->Set(this->AntiAliasing, on); }
void vtkCycleShadingRepresentation::SetCycleAntiAliasingSpacing(double pixels) { this->Set(this->AntiAliasingSpacing, pixels); }

void vtkCycleShadingRepresentation::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << this->Preset << ", mode " << this->Mode << ", spacing " << this->Spacing << "\n";
}
