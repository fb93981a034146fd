#include "sptBenchExact.h"

#include "vtkCamera.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticScene.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"

#include <cstdio>

namespace spt
{
//------------------------------------------------------------------------------
bool AddExactVolumes(const BenchInput& input,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& parts,
  vtkExactTetrahedraMapper* mapper, vtkRenderer* renderer, std::string& error)
{
  vtkStochasticScene* scene = input.Scene;
  vtkSmartPointer<vtkVolume> volume;
  if (input.Split > 1)
  {
    auto multi = vtkSmartPointer<vtkStochasticMultiVolume>::New();
    for (int part = 0; part < input.Split; ++part)
    {
      vtkNew<vtkVolume> shown;
      shown->SetProperty(scene->GetVolumeProperty(0));
      if (scene->GetVolumeMatrix(0))
      {
        shown->SetUserMatrix(scene->GetVolumeMatrix(0));
      }
      mapper->SetInputDataObject(part, parts[part]);
      mapper->SelectInputScalarArray(part, scene->GetVolumeArrayName(0),
        scene->GetVolumeAssociation(0) == 1 ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                            : vtkDataObject::FIELD_ASSOCIATION_POINTS,
        scene->GetVolumeComponent(0));
      multi->SetVolume(shown, part);
    }
    multi->SetMapper(mapper);
    volume = multi;
  }
  else
  {
    const bool several = scene->GetNumberOfVolumes() > 1;
    volume = vtkSmartPointer<vtkVolume>::Take(
      several ? scene->NewMultiVolume(mapper) : scene->NewVolume(0, mapper));
    if (!volume)
    {
      error = "the scene's volumes cannot share one mapper";
      return false;
    }
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      mapper->SetInputDataObject(v, input.Grids[v]);
    }
  }
  renderer->AddVolume(volume);
  return true;
}

//------------------------------------------------------------------------------
OneThreadScope::OneThreadScope(bool one)
  : Before(vtkSMPTools::GetEstimatedNumberOfThreads())
  , Limited(one)
{
  if (one)
  {
    vtkSMPTools::Initialize(1);
  }
}

//------------------------------------------------------------------------------
OneThreadScope::~OneThreadScope()
{
  if (this->Limited)
  {
    vtkSMPTools::Initialize(this->Before);
  }
}

//------------------------------------------------------------------------------
std::string TimeExactCameraMoves(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkExactTetrahedraMapper* mapper, double first)
{
  vtkNew<vtkTimerLog> timer;
  auto timedRender = [&]() {
    timer->StartTimer();
    window->Render();
    window->WaitForCompletion();
    timer->StopTimer();
    return 1000.0 * timer->GetElapsedTime();
  };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(5.0);
  const double moved = timedRender();
  // The same move back while interacting: the window asks for a frame in
  // half the first one's time (VTK allots it to the volume), and the mapper
  // fits coarser pixels to it.
  const double stillRate = window->GetDesiredUpdateRate();
  window->SetDesiredUpdateRate(1000.0 / (0.5 * first));
  camera->Azimuth(-5.0);
  const double interactive = timedRender();
  const int pixelSize = mapper->GetLastPixelSize();
  window->SetDesiredUpdateRate(stillRate);
  char note[256];
  std::snprintf(note, sizeof(note),
    "threads %d; first frame %.0f ms (cells built), after a camera move %.0f ms (%.2fx), "
    "interactive move %.0f ms (%.2fx, %dx%d pixels)",
    vtkSMPTools::GetEstimatedNumberOfThreads(), first, moved, moved / first, interactive,
    interactive / first, pixelSize, pixelSize);
  return note;
}
}
