/**
 * @file sptExactMapperInputs.h
 * @brief What vtkExactTetrahedraMapper reads from its inputs and renderer the
 *        way vtkStochasticTetrahedraMapper reads them: the array each port
 *        shows (whether the renderer has opaque geometry is
 *        spt::HasOpaqueGeometry, sptRendererQueries.h, shared by both).
 */
#ifndef sptExactMapperInputs_h
#define sptExactMapperInputs_h

#include "sptTetrahedralMesh.h"

class vtkAbstractVolumeMapper;
class vtkDataObject;
class vtkInformation;

namespace spt
{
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
