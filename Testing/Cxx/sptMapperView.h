/**
 * @file sptMapperView.h
 * @brief The stochastic mapper in a small window of its own, showing spx the
 *        way the harness's first test does, and its ensemble as floats: what
 *        the mapper's behaviour tests share.
 */
#ifndef sptMapperView_h
#define sptMapperView_h

#include "sptTestSupport.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkStochasticTetrahedraMapper.h"

#include <vector>

namespace spt
{
namespace test
{
/// The harness's projected-tetrahedra scene of grid, drawn by mapper instead.
inline vtkSmartPointer<vtkRenderer> NewStochasticScene(
  vtkUnstructuredGrid* grid, vtkStochasticTetrahedraMapper* mapper)
{
  vtkSmartPointer<vtkRenderer> renderer = NewProjectedTetrahedraScene(grid, "density");
  vtkVolumeCollection* volumes = renderer->GetVolumes();
  volumes->InitTraversal();
  vtkVolume* volume = volumes->GetNextVolume();
  mapper->SetInputData(grid);
  volume->SetMapper(mapper);
  return renderer;
}

/// A stochastic mapper showing grid in its own 64 x 64 window.
struct MapperView
{
  vtkSmartPointer<vtkStochasticTetrahedraMapper> Mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  vtkSmartPointer<vtkRenderWindow> Window = NewRenderWindow();
  vtkSmartPointer<vtkRenderer> Renderer;

  MapperView(vtkUnstructuredGrid* grid, int repetitions, unsigned int seed = 0)
  {
    this->Mapper->SetRepetitionCount(repetitions);
    this->Mapper->SetSeed(seed);
    // Named, never the mapper's default: a change of the default must not
    // change what the behaviour tests check (a test names another one).
    this->Mapper->SetEstimatorToStratifiedCoverage();
    this->Window->SetSize(64, 64);
    this->Renderer = NewStochasticScene(grid, this->Mapper);
    this->Window->AddRenderer(this->Renderer);
  }

  vtkVolume* Volume()
  {
    vtkVolumeCollection* volumes = this->Renderer->GetVolumes();
    volumes->InitTraversal();
    return volumes->GetNextVolume();
  }

  vtkVolumeProperty* Property() { return this->Volume()->GetProperty(); }
};

/**
 * Two 64 x 64 viewports side by side in one 128 x 64 window, each with its
 * own stochastic mapper (same seed, 4 repetitions) showing grid: the two
 * must draw the same picture wherever their viewport lies.
 */
struct SideBySideViews
{
  vtkSmartPointer<vtkRenderWindow> Window = NewRenderWindow();
  vtkSmartPointer<vtkStochasticTetrahedraMapper> Mappers[2];
  vtkSmartPointer<vtkRenderer> Renderers[2];

  explicit SideBySideViews(vtkUnstructuredGrid* grid)
  {
    this->Window->SetSize(128, 64);
    for (int h = 0; h < 2; ++h)
    {
      this->Mappers[h] =
        vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
      this->Mappers[h]->SetSeed(5);
      this->Mappers[h]->SetRepetitionCount(4);
      this->Mappers[h]->SetEstimatorToStratifiedCoverage(); // named, as MapperView's
      this->Renderers[h] = NewStochasticScene(grid, this->Mappers[h]);
      this->Renderers[h]->SetViewport(0.5 * h, 0.0, 0.5 * (h + 1), 1.0);
      this->Window->AddRenderer(this->Renderers[h]);
    }
  }
};

/// The mapper's last ensemble mean (premultiplied RGBA floats); empty if none.
inline std::vector<float> EnsembleOf(vtkStochasticTetrahedraMapper* mapper)
{
  vtkNew<vtkImageData> image;
  if (!mapper->GetLastImage(image))
  {
    return {};
  }
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}
}
}

#endif
