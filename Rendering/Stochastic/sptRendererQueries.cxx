#include "sptRendererQueries.h"

#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

namespace spt
{
//------------------------------------------------------------------------------
bool HasOpaqueGeometry(vtkRenderer* renderer)
{
  if (renderer->GetPreserveDepthBuffer() || !renderer->GetErase())
  {
    return true; // depth we did not see drawn
  }
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop->GetVisibility() && !vtkVolume::SafeDownCast(prop) && prop->HasOpaqueGeometry())
    {
      return true;
    }
  }
  return false;
}
}
