#ifndef sptSceneCamera_h
#define sptSceneCamera_h
/**
 * The scene's camera as every renderer of it builds it (docs/scene-format.md,
 * `camera`): the explicit form, or VTK's own reset of a default camera on
 * the volumes' bounds followed by azimuth, elevation and zoom; then the
 * clipping range given or reset to the bounds. One function, so that the
 * images of different methods align pixel for pixel.
 */
#include "sptSceneDescription.h"

class vtkCamera;

namespace spt
{
void ConfigureSceneCamera(const SceneCamera& description, const double bounds[6], vtkCamera* camera);
}

#endif
