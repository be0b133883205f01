// Light the Cornell box with shaft-culled radiosity and write it as a .vtp file.
//
//   cornell_box [OUTPUT.vtp [SUBDIVISIONS]]      (defaults: cornell_box.vtp, 8)
//
// The output holds the mesh with cell data Emission, Reflectance, Radiosity,
// Irradiance and RadiosityError, point data Radiosity and the solve's statistics as
// field data; ParaView opens it directly.
#include <vtkCornellBoxSource.h>
#include <vtkShaftRadiosityFilter.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>

namespace
{
double fieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1.0;
}
}

int main(int argc, char* argv[])
{
  const char* fileName = argc > 1 ? argv[1] : "cornell_box.vtp";
  const int subdivisions = argc > 2 ? std::atoi(argv[2]) : 8;

  vtkNew<vtkCornellBoxSource> box; // the Cornell box data, walls meshed into quads
  box->SetSubdivisions(subdivisions);

  vtkNew<vtkShaftRadiosityFilter> radiosity; // defaults: shaft culling, exact visibility
  radiosity->SetInputConnection(box->GetOutputPort());
  radiosity->Update();

  // Bad input or an abort is reported as a VTK error and leaves the output empty.
  vtkPolyData* lit = radiosity->GetOutput();
  if (lit->GetNumberOfCells() == 0)
  {
    std::cerr << "cornell_box: the radiosity solve gave no output\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(lit);
  writer->SetFileName(fileName);
  if (writer->Write() != 1)
  {
    std::cerr << "cornell_box: could not write " << fileName << "\n";
    return EXIT_FAILURE;
  }

  std::cout << "wrote " << fileName << ": " << lit->GetNumberOfCells() << " cells, "
            << fieldValue(lit, "Patches") << " patches, " << fieldValue(lit, "RaysCast")
            << " rays, " << fieldValue(lit, "SolveSeconds") << " s\n";
  return EXIT_SUCCESS;
}
