/**
 * @file sptTestSupport.h
 * @brief What every test of this project needs: datasets found through
 *        SPT_DATA_DIR (passed as -D), and the project's offscreen window.
 */
#ifndef sptTestSupport_h
#define sptTestSupport_h

#include "vtkOffscreenRenderWindowFactory.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkVolumeProperty.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtksys/SystemTools.hxx"

#include <iostream>
#include <string>

namespace spt
{
namespace test
{
/// Reads DATA_DIR/name (DATA_DIR from -D, i.e. the SPT_DATA_DIR cache variable).
/// A missing file is an error naming the path, so a test can never pass on no data.
inline vtkSmartPointer<vtkUnstructuredGrid> ReadDataset(int argc, char* argv[], const char* name)
{
  char* expanded = vtkTestUtilities::ExpandDataFileName(argc, argv, name);
  const std::string path = expanded;
  delete[] expanded;
  if (!vtksys::SystemTools::FileExists(path, /*isFile=*/true))
  {
    std::cerr << "ERROR: dataset not found: " << path
              << " (configure with -DSPT_DATA_DIR=<folder holding the datasets>)\n";
    return nullptr;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    std::cerr << "ERROR: dataset has no cells: " << path << "\n";
    return nullptr;
  }
  return grid;
}

/// A renderer showing one point array of the grid through VTK's
/// vtkProjectedTetrahedraMapper: blue-green-red over the array's range,
/// opacity rising to 0.8 per 1 % of the grid's diagonal, black background,
/// camera reset then turned 30 degrees in azimuth and 20 in elevation.
inline vtkSmartPointer<vtkRenderer> NewProjectedTetrahedraScene(
  vtkUnstructuredGrid* grid, const char* arrayName)
{
  // The array as point data, or else as cell data.
  vtkDataArray* array = grid->GetPointData()->GetArray(arrayName);
  if (array)
  {
    grid->GetPointData()->SetActiveScalars(arrayName);
  }
  else
  {
    array = grid->GetCellData()->GetArray(arrayName);
    grid->GetCellData()->SetActiveScalars(arrayName);
  }
  double range[2] = { 0.0, 1.0 };
  if (array)
  {
    array->GetRange(range);
  }

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.1, 0.2, 1.0);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.2, 1.0, 0.3);
  color->AddRGBPoint(range[1], 1.0, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.01 * grid->GetLength());

  vtkNew<vtkProjectedTetrahedraMapper> mapper;
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddVolume(volume);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();
  return renderer;
}

/// Counts and reports failed expectations of a test (with FAIL_REGULAR_EXPRESSION "ERROR: ").
struct Expectations
{
  int Failures = 0;
  void operator()(bool condition, const char* what)
  {
    if (!condition)
    {
      std::cerr << "ERROR: expected " << what << "\n";
      ++this->Failures;
    }
  }
};

/// The offscreen window SPT_RENDER_WINDOW selects (osmesa by default).
inline vtkSmartPointer<vtkRenderWindow> NewRenderWindow()
{
  return vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
}
}
}

#endif
