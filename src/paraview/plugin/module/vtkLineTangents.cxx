#include "vtkLineTangents.h"

#include <vector>

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cs/geom/polyline_tangents.h>

vtkStandardNewMacro(vtkLineTangents);

int vtkLineTangents::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(n);
  tangents->Fill(0.0);
  vtkCellArray* lines = input->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0) vtkWarningMacro(<< "Line Tangents: the input has no lines");
  if (lines) {
    auto it = vtk::TakeSmartPointer(lines->NewIterator());
    std::vector<cs::geom::Vec3> points;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
      vtkIdType count = 0;
      const vtkIdType* ids = nullptr;
      it->GetCurrentCell(count, ids);
      points.resize(static_cast<std::size_t>(count));
      for (vtkIdType i = 0; i < count; ++i) {
        double p[3];
        input->GetPoint(ids[i], p);
        points[static_cast<std::size_t>(i)] = {p[0], p[1], p[2]};
      }
      std::vector<cs::geom::Vec3> t = cs::geom::polyline_tangents(points);
      // Where points repeat the tangent is zero: take the last non-zero one before, or
      // the first after, so that every point of a line that moves has a direction.
      const cs::geom::Vec3 zero{0, 0, 0};
      for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i] == zero) t[i] = t[i - 1];
      for (std::size_t i = t.size(); i-- > 1;)
        if (t[i - 1] == zero) t[i - 1] = t[i];
      for (vtkIdType i = 0; i < count; ++i) {
        const cs::geom::Vec3& v = t[static_cast<std::size_t>(i)];
        tangents->SetTuple3(ids[i], v.x, v.y, v.z);
      }
    }
  }
  output->GetPointData()->SetNormals(tangents);
  return 1;
}
