/**
 * @class vtkLineTangents
 * @brief Gives the points of polylines their unit tangents, as float point normals.
 *
 * The Cycle Shading representation shades lines by Eq. 7 and 8 of the model, which need
 * the line's unit tangent T at each fragment; VTK hands the fragment shader interpolated
 * point normals (and lights lines only if they have them), so this filter makes the
 * tangents the point normals: a Float32 array "Tangents", central differences inside a
 * line and one-sided at its ends (cs::geom::polyline_tangents, as cycleshade's renderers
 * draw curves). A point where the line stops (repeated points) takes its neighbour's
 * tangent. Other cells pass through; their points keep a zero tangent.
 */
#ifndef vtkLineTangents_h
#define vtkLineTangents_h

#include "CycleShadingRepresentationsModule.h"  // for the export macro
#include "vtkPolyDataAlgorithm.h"

class CYCLESHADINGREPRESENTATIONS_EXPORT vtkLineTangents : public vtkPolyDataAlgorithm {
 public:
  static vtkLineTangents* New();
  vtkTypeMacro(vtkLineTangents, vtkPolyDataAlgorithm);

 protected:
  vtkLineTangents() = default;
  ~vtkLineTangents() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

 private:
  vtkLineTangents(const vtkLineTangents&) = delete;
  void operator=(const vtkLineTangents&) = delete;
};

#endif
