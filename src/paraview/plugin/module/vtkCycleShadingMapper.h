// A composite polydata mapper whose fragment shaders shade with cycleshade's GLSL: its
// helpers (one per block kind) splice cs::render's ParaView replacements into VTK's
// shader at build time and set the light each frame. Triangles take the surface terms
// (N-based), lines the curve terms (Eq. 7 and 8, with their point normals as tangents:
// vtkLineTangents makes them). Primitives without point normals keep VTK's shading, with
// a warning, since our terms need them and VTK declares no normal for them.
#ifndef vtkCycleShadingMapper_h
#define vtkCycleShadingMapper_h

#include <memory>
#include <string>
#include <vector>

#include "vtkCompositePolyDataMapper2.h"

#include <cs/render/paraview_shaders.h>

// What the helpers splice: made once per change of the parameters, shared by all.
struct vtkCycleShadingShaders {
  std::vector<cs::render::ShaderReplacement> surfaces, lines;
  cs::core::Vec3 light{0.5, 0.7, 1.0};  // unit, towards the light
  bool light_fixed_to_world = false;    // else to the camera
};

class vtkCycleShadingMapper : public vtkCompositePolyDataMapper2 {
 public:
  static vtkCycleShadingMapper* New();
  vtkTypeMacro(vtkCycleShadingMapper, vtkCompositePolyDataMapper2);

  // The replacements for `shading`, made once and shared by every mapper that draws with
  // it. Throws std::invalid_argument (core::validate's message) on bad parameters.
  static std::shared_ptr<const vtkCycleShadingShaders> MakeShaders(const cs::render::ParaViewShading& shading,
                                                                   bool light_fixed_to_world);
  void SetShaders(std::shared_ptr<const vtkCycleShadingShaders> shaders);

 protected:
  vtkCycleShadingMapper() = default;
  ~vtkCycleShadingMapper() override = default;
  vtkCompositeMapperHelper2* CreateHelper() override;
  void CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper) override;

 private:
  vtkCycleShadingMapper(const vtkCycleShadingMapper&) = delete;
  void operator=(const vtkCycleShadingMapper&) = delete;
  std::shared_ptr<const vtkCycleShadingShaders> Shaders;
};

#endif
