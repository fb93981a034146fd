// Several volumes through one mapper, as a VTK user meets them: grids on the
// mapper's input ports, a vtkStochasticMultiVolume giving each port's
// property and matrix (as with vtkGPUVolumeRayCastMapper), per-port arrays,
// bounds for the renderer, clear errors for a port without a volume or with a
// bad array (the other volumes still drawn), a warning when a plain vtkVolume
// is given more than port 0, restarts when one volume moves, and a fresh
// start after ReleaseGraphicsResources.
#include "sptTestSupport.h"

#include "vtkDoubleArray.h"
#include "vtkMatrix4x4.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"

#include <cmath>
#include <string>

namespace
{
/// A volume property: the test scene's, over the grid's density range.
vtkSmartPointer<vtkVolumeProperty> DensityProperty(vtkUnstructuredGrid* grid)
{
  vtkSmartPointer<vtkRenderer> renderer = spt::test::NewProjectedTetrahedraScene(grid, "density");
  vtkVolumeCollection* volumes = renderer->GetVolumes(); // rebuilt by every call
  volumes->InitTraversal();
  return volumes->GetNextVolume()->GetProperty();
}
}

int TestStochasticMultiVolumeAPI(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  spt::test::Expectations expect;
  // A second field on a copy of the grid: twice the density, under another name.
  vtkNew<vtkUnstructuredGrid> other;
  other->DeepCopy(grid);
  vtkNew<vtkDoubleArray> twice;
  twice->SetName("twice");
  vtkDataArray* density = other->GetPointData()->GetArray("density");
  for (vtkIdType p = 0; p < density->GetNumberOfTuples(); ++p)
  {
    twice->InsertNextValue(2.0 * density->GetTuple1(p));
  }
  other->GetPointData()->AddArray(twice);

  auto mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  mapper->SetRepetitionCount(4);
  mapper->SetInputDataObject(0, grid);
  mapper->SetInputDataObject(1, other);
  mapper->SelectInputScalarArray(0, "density", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  mapper->SelectInputScalarArray(1, "twice", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  vtkNew<vtkTest::ErrorObserver> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  mapper->AddObserver(vtkCommand::WarningEvent, messages);

  vtkNew<vtkVolume> first, second;
  first->SetProperty(DensityProperty(grid));
  second->SetProperty(DensityProperty(grid));
  second->SetPosition(100.0, 0.0, 0.0); // far to the side: bounds must follow
  vtkNew<vtkStochasticMultiVolume> both;
  both->SetMapper(mapper);
  both->SetVolume(first, 0);
  both->SetVolume(second, 1);

  // Bounds: the union of both volumes after their matrices.
  const double* bounds = both->GetBounds();
  double gridBounds[6];
  grid->GetBounds(gridBounds);
  expect(std::abs(bounds[0] - gridBounds[0]) < 1e-9 &&
      std::abs(bounds[1] - (gridBounds[1] + 100.0)) < 1e-9 &&
      std::abs(bounds[5] - gridBounds[5]) < 1e-9,
    "the multi-volume's bounds to span both volumes after their matrices");

  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(64, 64);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(both);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  expect(!messages->GetError() && !messages->GetWarning(), "no error or warning for two volumes");
  const vtkIdType cells = grid->GetNumberOfCells();
  expect(mapper->GetNumberOfDrawnCells() > cells,
    "cells of both volumes drawn (more than one grid's)");
  const vtkIdType bothCells = mapper->GetNumberOfDrawnCells();
  expect(mapper->GetAccumulatedRepetitionCount() == 4, "4 repetitions accumulated");

  // Progressive refinement keeps going while nothing moves, restarts when one volume does.
  window->Render();
  expect(mapper->GetAccumulatedRepetitionCount() == 8, "8 repetitions after a second still frame");
  second->SetPosition(90.0, 0.0, 0.0);
  window->Render();
  expect(mapper->GetAccumulatedRepetitionCount() == 4, "a restart when the second volume moves");
  second->GetProperty()->GetScalarOpacity()->AddPoint(0.5, 0.3);
  window->Render();
  expect(mapper->GetAccumulatedRepetitionCount() == 4,
    "a restart when the second volume's transfer function changes");

  // A bad array on port 1: an error naming the port; port 0 still drawn.
  mapper->SelectInputScalarArray(1, "no-such-array", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  window->Render();
  expect(messages->GetError() &&
      messages->GetErrorMessage().find("port 1") != std::string::npos &&
      messages->GetErrorMessage().find("no-such-array") != std::string::npos,
    "an error naming port 1 and the missing array");
  const std::string said = messages->GetErrorMessage();
  std::cout << "bad array on port 1, the mapper says: " << said.substr(said.find("): ") + 3);
  expect(mapper->GetNumberOfDrawnCells() > 0 && mapper->GetNumberOfDrawnCells() < bothCells,
    "port 0 still drawn, port 1 not");
  messages->Clear();

  // A connected port with no vtkVolume for it.
  mapper->SelectInputScalarArray(1, "twice", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  mapper->SetInputDataObject(2, grid);
  window->Render();
  expect(messages->GetError() &&
      messages->GetErrorMessage().find("Input port 2 has no vtkVolume") != std::string::npos,
    "an error for port 2, which has no vtkVolume");
  expect(mapper->GetNumberOfDrawnCells() == bothCells, "ports 0 and 1 drawn again");
  messages->Clear();
  mapper->RemoveAllInputConnections(2);

  // ReleaseGraphicsResources, then the same image again from scratch.
  mapper->ReleaseGraphicsResources(window);
  window->Render();
  expect(!messages->GetError() && mapper->GetAccumulatedRepetitionCount() == 4 &&
      mapper->GetNumberOfDrawnCells() == bothCells,
    "a fresh start after ReleaseGraphicsResources");

  // A plain vtkVolume shows port 0 only, and says so once.
  auto single =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  single->SetInputDataObject(0, grid);
  single->SetInputDataObject(1, other);
  single->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<vtkVolume> plain;
  plain->SetMapper(single);
  plain->SetProperty(DensityProperty(grid));
  renderer->RemoveAllViewProps();
  renderer->AddVolume(plain);
  window->Render();
  expect(messages->GetWarning() &&
      messages->GetWarningMessage().find("vtkStochasticMultiVolume") != std::string::npos,
    "a warning that a plain vtkVolume shows port 0 only");
  expect(single->GetNumberOfDrawnCells() > 0 && single->GetNumberOfDrawnCells() <= cells,
    "one grid's cells drawn by a plain vtkVolume");
  messages->Clear();
  window->Render();
  expect(!messages->GetWarning(), "the warning only once");
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
