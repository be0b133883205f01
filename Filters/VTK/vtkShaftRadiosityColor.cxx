#include "vtkShaftRadiosityColor.h"

#include "vtkShaftRadiosityFieldData.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "Inputs.h"
#include "Output.h"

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

void addRadiosityColor(const std::vector<char>& emits, const std::vector<double>& radiosity,
  double exposure, vtkPolyData* output)
{
  vtkDataArray* cellRadiosity = output->GetCellData()->GetArray("Radiosity");
  const int channels = cellRadiosity ? cellRadiosity->GetNumberOfComponents() : 1;
  const double used = exposure > 0 ? exposure : sr::automaticExposure(emits, radiosity, channels);
  output->GetCellData()->AddArray(toneMapped(cellRadiosity, used));
  output->GetPointData()->SetScalars(toneMapped(output->GetPointData()->GetArray("Radiosity"), used));
  addFieldValue<vtkDoubleArray>(output->GetFieldData(), "Exposure", used);
}

std::shared_ptr<ColoredSolve> keepSolve(const sr::Scene& built,
  const std::vector<double>& radiosity, const vtkPolyData* input, vtkMTimeType filterMTime,
  vtkPolyData* output, vtkTable* history)
{
  auto kept = std::make_shared<ColoredSolve>();
  kept->output = vtkSmartPointer<vtkPolyData>::New();
  kept->output->ShallowCopy(output);
  kept->history = vtkSmartPointer<vtkTable>::New();
  kept->history->ShallowCopy(history);
  kept->radiosity = radiosity;
  kept->emits = sr::emittingPatches(built);
  kept->input = input;
  kept->inputMTime = const_cast<vtkPolyData*>(input)->GetMTime();
  kept->filterMTime = filterMTime;
  return kept;
}

bool recolorLastSolve(const ColoredSolve* last, const vtkPolyData* input,
  vtkMTimeType filterMTime, double exposure, vtkPolyData* output, vtkTable* history)
{
  if (!last || last->input != input ||
    last->inputMTime != const_cast<vtkPolyData*>(input)->GetMTime() ||
    last->filterMTime != filterMTime)
  {
    return false;
  }
  output->ShallowCopy(last->output);
  // Field data is shared by a shallow copy: a fresh one, so the kept solve's stays.
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(last->output->GetFieldData());
  output->SetFieldData(fd);
  history->ShallowCopy(last->history);
  addRadiosityColor(last->emits, last->radiosity, exposure, output);
  return true;
}

} // namespace shaftradiosity
