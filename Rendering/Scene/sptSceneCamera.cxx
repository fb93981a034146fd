#include "sptSceneCamera.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include <algorithm>

namespace spt
{
//------------------------------------------------------------------------------
void ConfigureSceneCamera(const SceneCamera& description, const double bounds[6], vtkCamera* camera)
{
  double box[6];
  std::copy(bounds, bounds + 6, box); // vtkRenderer's resets take a non-const array
  // A renderer of the scene's size does VTK's own reset arithmetic.
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCamera> fresh;
  renderer->SetActiveCamera(fresh);
  if (description.Reset)
  {
    renderer->ResetCamera(box);
    fresh->Azimuth(description.Azimuth);
    fresh->Elevation(description.Elevation);
    fresh->OrthogonalizeViewUp();
    fresh->Zoom(description.Zoom);
  }
  else
  {
    fresh->SetPosition(description.Position.data());
    fresh->SetFocalPoint(description.FocalPoint.data());
    fresh->SetViewUp(description.ViewUp.data());
    if (description.Parallel)
    {
      fresh->ParallelProjectionOn();
      fresh->SetParallelScale(description.ParallelScale);
    }
    else
    {
      fresh->SetViewAngle(description.ViewAngle);
    }
  }
  if (description.HasClippingRange)
  {
    fresh->SetClippingRange(description.ClippingRange[0], description.ClippingRange[1]);
  }
  else
  {
    renderer->ResetCameraClippingRange(box);
  }
  camera->DeepCopy(fresh);
}
}
