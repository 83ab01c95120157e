/**
 * @class vtkCycleShadingRepresentation
 * @brief A surface representation shaded by cycleshade's cycle shading.
 *
 * ParaView's "Cycle Shading" representation type (CycleShading.xml): the surface
 * representation with vtkCycleShadingMapper in place of its mappers. Its properties are
 * cycleshade's parameters: a built-in preset, and what `cycleshade render` lets one change
 * on it (mode, spacing, width, profile, the hatching's spacing and width; 0 or "preset"
 * keeps the preset's), the light (fixed to the camera or the world) and the pattern's
 * anti-aliasing. A bad value is reported and the shading keeps its last good parameters.
 */
#ifndef vtkCycleShadingRepresentation_h
#define vtkCycleShadingRepresentation_h

#include <array>
#include <string>

#include "CycleShadingRepresentationsModule.h"  // for the export macro
#include "vtkGeometryRepresentationWithFaces.h"

class CYCLESHADINGREPRESENTATIONS_EXPORT vtkCycleShadingRepresentation : public vtkGeometryRepresentationWithFaces {
 public:
  static vtkCycleShadingRepresentation* New();
  vtkTypeMacro(vtkCycleShadingRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // A built-in preset of cycleshade (core::preset_names()): "default", "hatched", ...
  void SetCycleShadingPreset(const char* name);
  // 0: the preset's, 1 cycle, 2 hatched, 3 zebra, 4 phong, 5 coolwarm, 6 isophotes, 7 highlight lines (as --mode).
  void SetCycleShadingMode(int mode);
  // Degrees; 0: the preset's.
  void SetCycleSpacing(double degrees);
  void SetCycleWidth(double degrees);
  void SetHatchSpacing(double degrees);
  void SetHatchWidth(double degrees);
  // 0: the preset's, 1 hat, 2 box, 3 gauss, 4 ramp (core::ProfileKind + 1).
  void SetCycleProfile(int profile);
  // Towards the light: camera coordinates (x right, y up, z to the viewer) or world ones.
  void SetCycleLightDirection(double x, double y, double z);
  // 0: fixed to the camera, 1: to the world.
  void SetCycleLightFixedTo(int frame);
  void SetCyclePatternAntiAliasing(int on);
  // With anti-aliasing: maxima at least this many pixels apart.
  void SetCycleAntiAliasingSpacing(double pixels);

 protected:
  vtkCycleShadingRepresentation();
  ~vtkCycleShadingRepresentation() override = default;

 private:
  vtkCycleShadingRepresentation(const vtkCycleShadingRepresentation&) = delete;
  void operator=(const vtkCycleShadingRepresentation&) = delete;
  // Hands the parameters to both mappers; on a bad value reports it and keeps the last.
  void UpdateShading();
  template <class T>
  void Set(T& property, const T& value) {
    property = value;
    this->UpdateShading();
  }

  std::string Preset = "default";
  int Mode = 0, Profile = 0, LightFixedTo = 0, AntiAliasing = 1;
  double Spacing = 0, Width = 0, HatchSpacingDegrees = 0, HatchWidthDegrees = 0;
  std::array<double, 3> Light = {0.5, 0.7, 1.0};
  double AntiAliasingSpacing = 8.0;
};

#endif
