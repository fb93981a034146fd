#include "sptBenchExact.h"

#include "vtkCamera.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <cstdio>

namespace spt
{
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
