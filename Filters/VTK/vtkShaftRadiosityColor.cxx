#include "vtkShaftRadiosityColor.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "Scene.h"
#include "ToneMap.h"

namespace
{

/// The tone-mapped copy of `radiosity` (1 or 3 components) as RGB bytes.
vtkSmartPointer<vtkUnsignedCharArray> toneMapped(vtkDataArray* radiosity, double exposure)
{
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName("RadiosityColor");
  rgb->SetNumberOfComponents(3);
  const vtkIdType n = radiosity ? radiosity->GetNumberOfTuples() : 0;
  rgb->SetNumberOfTuples(n);
  const int nc = radiosity ? radiosity->GetNumberOfComponents() : 1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb->SetTypedComponent(
        i, c, sr::toneMapChannel(radiosity->GetComponent(i, nc == 3 ? c : 0), exposure));
    }
  }
  return rgb;
}

} // namespace

namespace shaftradiosity
{

double addRadiosityColor(
  const sr::Scene& built, const std::vector<double>& radiosity, double exposure, vtkPolyData* output)
{
  vtkDataArray* cellRadiosity = output->GetCellData()->GetArray("Radiosity");
  const int channels = cellRadiosity ? cellRadiosity->GetNumberOfComponents() : 1;
  const double used = exposure > 0 ? exposure : sr::automaticExposure(built, radiosity, channels);
  output->GetCellData()->AddArray(toneMapped(cellRadiosity, used));
  auto pointColor = toneMapped(output->GetPointData()->GetArray("Radiosity"), used);
  output->GetPointData()->SetScalars(pointColor);
  return used;
}

} // namespace shaftradiosity
