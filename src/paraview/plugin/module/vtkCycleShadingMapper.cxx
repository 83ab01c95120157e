#include "vtkCycleShadingMapper.h"

#include <cmath>
#include <stdexcept>

#include "vtkCamera.h"
#include "vtkCompositeMapperHelper2.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"

#include <glm/geometric.hpp>

namespace {

// One block kind's mapper: VTK's own, with our terms spliced into its fragment shader.
class vtkCycleShadingMapperHelper : public vtkCompositeMapperHelper2 {
 public:
  static vtkCycleShadingMapperHelper* New();
  vtkTypeMacro(vtkCycleShadingMapperHelper, vtkCompositeMapperHelper2);

  void SetShaders(const std::shared_ptr<const vtkCycleShadingShaders>& shaders) {
    if (shaders == this->Shaders) return;
    this->Shaders = shaders;
    this->Modified();  // VTK rebuilds the shaders of a mapper modified since it built them
  }

 protected:
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override {
    const auto* replacements = this->Replacements();
    if (!replacements) {
      this->Superclass::ReplaceShaderValues(shaders, ren, act);
      return;
    }
    std::map<vtkShader::Type, std::string> templates;
    for (const auto& [type, shader] : shaders)
      if (shader) templates[type] = shader->GetSource();
    // Ours go first, before VTK fills its tags: each replacement keeps the tag it is at.
    for (const cs::render::ShaderReplacement& r : *replacements)
      vtkShaderProgram::Substitute(shaders[vtkShader::Fragment], r.original, r.replacement, false);
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    if (DeclaresWhatWeUse(shaders[vtkShader::Fragment]->GetSource())) return;
    // VTK made a shader without what our terms read (lines drawn as tubes do): a GLSL error
    // would end the program (pvbatch, pvserver), so VTK's own shading stays.
    this->Warn("ParaView's shader here has no point normal or view position (Render Lines As Tubes?)");
    for (const auto& [type, source] : templates) shaders[type]->SetSource(source);
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override {
    this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
    if (!this->Shaders || !cellBO.Program->IsUniformUsed(cs::render::kParaViewLightUniform)) return;
    cs::core::Vec3 l = this->Shaders->light;
    if (this->Shaders->light_fixed_to_world) {
      // Into VTK's view coordinates, where the shader works: the camera's rotation.
      vtkMatrix4x4* view = ren->GetActiveCamera()->GetModelViewTransformMatrix();
      const cs::core::Vec3 w = l;
      for (int i = 0; i < 3; ++i) l[i] = view->GetElement(i, 0) * w.x + view->GetElement(i, 1) * w.y + view->GetElement(i, 2) * w.z;
      l = glm::normalize(l);
    }
    const float v[3] = {static_cast<float>(l.x), static_cast<float>(l.y), static_cast<float>(l.z)};
    cellBO.Program->SetUniform3f(cs::render::kParaViewLightUniform, v);
  }

 private:
  // The replacements for what this helper draws now (LastBoundBO: the primitive whose
  // shader is being built), or none where VTK's shading stays.
  const std::vector<cs::render::ShaderReplacement>* Replacements() {
    if (!this->Shaders || !this->LastBoundBO || this->DrawingVertices) return nullptr;
    const int primitive = this->LastBoundBO->PrimitiveType;
    const bool lines = primitive == PrimitiveLines;
    if (!lines && primitive != PrimitiveTris && primitive != PrimitiveTriStrips) return nullptr;
    if (this->VBOs->GetNumberOfComponents("normalMC") != 3) {
      this->Warn(std::string(lines ? "lines" : "surfaces") + " without point normals (apply " +
                 (lines ? "Line Tangents" : "Generate Surface Normals") + " first)");
      return nullptr;
    }
    return lines ? &this->Shaders->lines : &this->Shaders->surfaces;
  }

  // The fragment shader, VTK's tags filled, declares the normal (VS or, with a geometry
  // shader, GS output), the view position and the projection flag that paraview.glsl reads.
  static bool DeclaresWhatWeUse(const std::string& fs) {
    const auto has = [&fs](const char* s) { return fs.find(s) != std::string::npos; };
    return (has("vec3 normalVCVSOutput;") || has("vec3 normalVCGSOutput;")) &&
           (has("vec4 vertexVCVSOutput;") || has("vec4 vertexVCGSOutput;")) && has("uniform int cameraParallel;");
  }

  void Warn(const std::string& what) {
    if (this->Warned) return;  // once per helper, not every frame
    vtkWarningMacro(<< "Cycle Shading: " << what << ": ParaView's shading stays there");
    this->Warned = true;
  }

  std::shared_ptr<const vtkCycleShadingShaders> Shaders;
  bool Warned = false;
};

vtkStandardNewMacro(vtkCycleShadingMapperHelper);

}  // namespace

vtkStandardNewMacro(vtkCycleShadingMapper);

std::shared_ptr<const vtkCycleShadingShaders> vtkCycleShadingMapper::MakeShaders(
    const cs::render::ParaViewShading& shading, bool light_fixed_to_world) {
  const double length = glm::length(shading.light);
  if (!(length > 0) || !std::isfinite(length)) throw std::invalid_argument("the light direction must be a non-zero vector");
  auto shaders = std::make_shared<vtkCycleShadingShaders>();
  cs::render::ParaViewShading s = shading;
  s.light_uniform = true;  // set each frame by the helpers
  shaders->surfaces = cs::render::paraview_surface_replacements(s);  // throws core::validate's message
  shaders->lines = cs::render::paraview_line_replacements(s);
  shaders->light = shading.light / length;
  shaders->light_fixed_to_world = light_fixed_to_world;
  return shaders;
}

void vtkCycleShadingMapper::SetShaders(std::shared_ptr<const vtkCycleShadingShaders> shaders) {
  this->Shaders = std::move(shaders);
  this->Modified();
}

vtkCompositeMapperHelper2* vtkCycleShadingMapper::CreateHelper() { return vtkCycleShadingMapperHelper::New(); }

void vtkCycleShadingMapper::CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper) {
  this->Superclass::CopyMapperValuesToHelper(helper);
  static_cast<vtkCycleShadingMapperHelper*>(helper)->SetShaders(this->Shaders);
}
