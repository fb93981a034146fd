/**
 * @file sptExactMapperInputs.h
 * @brief What vtkExactTetrahedraMapper reads from its inputs and renderer the
 *        way vtkStochasticTetrahedraMapper reads them: the array each port
 *        shows, and whether the renderer has opaque geometry (then the depth
 *        is read back).
 */
#ifndef sptExactMapperInputs_h
#define sptExactMapperInputs_h

#include "sptTetrahedralMesh.h"

class vtkAbstractVolumeMapper;
class vtkDataObject;
class vtkInformation;
class vtkRenderer;

namespace spt
{
/**
 * Whether anything but volumes may have written depth in this renderer (as
 * the stochastic mapper decides it): then the depth buffer ends the rays.
 * (Its own name: the plugin links both mappers statically.)
 */
bool RendererHasOpaqueGeometry(vtkRenderer* renderer);

/**
 * The array port shows: the port's own selection (portArray, from
 * GetInputArrayInformation(port), with portComponent) if any, else the
 * mapper's ScalarMode and array with mapperComponent; an array chosen by id
 * is looked up on the input's first dataset.
 */
ScalarSelection ReadSelection(vtkAbstractVolumeMapper* mapper, vtkInformation* portArray,
  int port, int portComponent, int mapperComponent, vtkDataObject* inputObject);
}

#endif
