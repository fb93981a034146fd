// The mapper's ensemble as a VTK user meets it: a fixed seed gives the same
// image run after run (and another seed another one), progressive refinement
// accumulates while nothing changes and restarts when the camera moves, up to
// MaximumRepetitionCount, two viewports of one window render what one would,
// and ReleaseGraphicsResources leaves the mapper ready to render again.
#include "sptMapperView.h"

#include "sptImageMetrics.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointDataToCellData.h"
#include "vtkPoints.h"
#include "vtkVolumeProperty.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkImageData.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstring>

namespace
{
spt::test::Expectations Expect;

vtkSmartPointer<vtkRenderer> Scene(vtkUnstructuredGrid* grid, vtkStochasticTetrahedraMapper* mapper)
{
  return spt::test::NewStochasticScene(grid, mapper);
}
using View = spt::test::MapperView;

std::vector<float> Ensemble(vtkStochasticTetrahedraMapper* mapper)
{
  return spt::test::EnsembleOf(mapper);
}

std::vector<float> RenderOnce(vtkUnstructuredGrid* grid, unsigned int seed)
{
  View view(grid, 4, seed);
  view.Window->Render();
  return Ensemble(view.Mapper);
}
}

int TestStochasticMapperBehaviour(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }

  // Determinism.
  const std::vector<float> first = RenderOnce(grid, 11), again = RenderOnce(grid, 11),
                           other = RenderOnce(grid, 12);
  Expect(!first.empty() && first == again, "the same image for the same seed");
  Expect(!first.empty() && first != other, "another image for another seed");

  // Progressive refinement.
  View progressive(grid, 8);
  vtkStochasticTetrahedraMapper* mapper = progressive.Mapper;
  vtkRenderWindow* window = progressive.Window;
  mapper->SetMaximumRepetitionCount(20);
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 8, "8 repetitions after one render");
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 16, "16 after a second, unchanged render");
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 20, "MaximumRepetitionCount (20) to cap it");
  progressive.Renderer->GetActiveCamera()->Azimuth(5.0);
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 8, "a camera move to restart the ensemble");
  mapper->ProgressiveRefinementOff();
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 8, "no accumulation when switched off");

  // Release and render again.
  mapper->ReleaseGraphicsResources(window);
  window->Render();
  Expect(mapper->GetAccumulatedRepetitionCount() == 8 && !Ensemble(mapper).empty(),
    "a render after ReleaseGraphicsResources");

  // Two viewports side by side show the same picture as each other.
  spt::test::SideBySideViews views(grid);
  views.Window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(views.Window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // the frame above, not one more
  capture->Update();
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(capture->GetOutput()->GetPointData()->GetScalars());
  const int components = pixels->GetNumberOfComponents();
  bool same = true, lit = false;
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int left = pixels->GetValue(components * (128 * y + x) + c);
        const int right = pixels->GetValue(components * (128 * y + x + 64) + c);
        same &= left == right;
        lit |= left > 0;
      }
    }
  }
  Expect(lit && same, "the two viewports to show the same, non-empty picture");

  // Cell data, chosen the way VTK's mappers choose (the default scalar mode
  // takes cell scalars when there are no point scalars), agrees with the
  // reference on the same cells: colour RMSE at LR = 256 within 4 noise-levels.
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(grid);
  toCells->Update();
  auto cellGrid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  cellGrid->ShallowCopy(toCells->GetOutput());
  cellGrid->GetPointData()->Initialize();
  cellGrid->GetCellData()->SetActiveScalars("density");
  View cells(cellGrid, 256);
  cells.Window->Render();
  const std::vector<float> cellImage = Ensemble(cells.Mapper);
  vtkNew<vtkStochasticReferenceRenderer> reference;
  reference->AddVolume(cellGrid, "density", vtkStochasticReferenceRenderer::CellData, -1,
    cells.Property(), nullptr);
  reference->SetCamera(cells.Renderer->GetActiveCamera());
  reference->SetSize(64, 64);
  reference->Update();
  auto* exact = vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
  Expect(!cellImage.empty() && exact, "an ensemble and a reference of the cell-data grid");
  if (!cellImage.empty() && exact)
  {
    // Background is black: the premultiplied mean is the final colour.
    const double rmse =
      spt::CompareImages(cellImage.data(), exact->GetPointer(0), 64 * 64).ColorRMSE();
    std::cout << "cell data: colour RMSE at LR=256 " << rmse << "\n";
    Expect(rmse < 0.012, "cell scalars to match the reference (RMSE < 0.012 at LR = 256)");
  }

  // Cells whose scalars all map to zero opacity are not drawn, and the image
  // is still the reference's (transparent cells hold no particle anyway).
  View gapView(grid, 256);
  vtkStochasticTetrahedraMapper* culled = gapView.Mapper;
  vtkVolumeProperty* property = gapView.Property();
  vtkNew<vtkPiecewiseFunction> gap;
  gap->AddPoint(0.2, 0.0);
  gap->AddPoint(0.6, 0.0);
  gap->AddPoint(1.0, 0.8);
  property->SetScalarOpacity(gap);
  gapView.Window->Render();
  std::cout << "drawn cells: " << culled->GetNumberOfDrawnCells() << " of "
            << grid->GetNumberOfCells() << "\n";
  Expect(culled->GetNumberOfDrawnCells() > 0 &&
      culled->GetNumberOfDrawnCells() < grid->GetNumberOfCells() / 2,
    "fewer than half of spx's cells drawn when density < 0.6 is transparent");
  vtkNew<vtkStochasticReferenceRenderer> gapReference;
  gapReference->AddVolume(grid, "density", vtkStochasticReferenceRenderer::PointData, -1,
    property, nullptr);
  gapReference->SetCamera(gapView.Renderer->GetActiveCamera());
  gapReference->SetSize(64, 64);
  gapReference->Update();
  const std::vector<float> culledImage = Ensemble(culled);
  auto* gapExact =
    vtkFloatArray::SafeDownCast(gapReference->GetOutput()->GetPointData()->GetArray("RGBA"));
  Expect(!culledImage.empty() && gapExact, "an ensemble and a reference of the culled grid");
  if (!culledImage.empty() && gapExact)
  {
    const double rmse =
      spt::CompareImages(culledImage.data(), gapExact->GetPointer(0), 64 * 64).ColorRMSE();
    std::cout << "culled: colour RMSE at LR=256 " << rmse << "\n";
    Expect(rmse < 0.012, "the culled image to match the reference (RMSE < 0.012 at LR = 256)");
  }
  // A new transfer function redraws what it makes visible.
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0.2, 0.1);
  ramp->AddPoint(1.0, 0.8);
  property->SetScalarOpacity(ramp);
  gapView.Window->Render();
  Expect(culled->GetNumberOfDrawnCells() == grid->GetNumberOfCells() - 1 ||
      culled->GetNumberOfDrawnCells() == grid->GetNumberOfCells(),
    "every (non-degenerate) cell drawn once no scalar is transparent");

  // Far from the origin: spx moved by 1e6 (double points), with the camera
  // reset to it, renders what spx at home does. Coordinates reach the GPU relative to
  // the data's centre, and model-to-eye is composed in double.
  auto far = vtkSmartPointer<vtkUnstructuredGrid>::New();
  far->DeepCopy(grid);
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    moved->SetPoint(p, x[0] + 1e6, x[1] - 1e6, x[2] + 1e6);
  }
  far->SetPoints(moved);
  std::vector<float> images[2];
  for (int f = 0; f < 2; ++f)
  {
    // The scene resets its camera to the data: moved with it, in double.
    View placed(f ? far.GetPointer() : grid.GetPointer(), 16, 9);
    placed.Window->Render();
    images[f] = Ensemble(placed.Mapper);
  }
  if (!images[0].empty() && images[0].size() == images[1].size())
  {
    const double rmse =
      spt::CompareImages(images[1].data(), images[0].data(), 64 * 64).ColorRMSE();
    std::cout << "translated by 1e6: colour RMSE against home " << rmse << "\n";
    Expect(rmse < 2e-3, "spx moved by 1e6 to render as spx at home (RMSE < 2e-3)");
  }
  else
  {
    Expect(false, "ensemble images of spx at home and moved by 1e6");
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
