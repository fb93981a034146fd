/**
 * @class   vtkExactVolumeRepresentation
 * @brief   ParaView's unstructured-grid volume representation drawn by
 *          vtkExactTetrahedraMapper: the exact image on the CPU, for
 *          pvbatch and pvserver on machines without a GPU.
 *
 * Everything but the mapper is ParaView's vtkUnstructuredGridVolumeRepresentation,
 * as for vtkStochasticVolumeRepresentation: the array, colour map, opacity
 * function and transform are shared with the other representations, and in
 * parallel ParaView redistributes the cells into spatial partitions and
 * composites the ranks' images in visibility order. The integral factors
 * exactly over such consecutive pieces (C = C_1 + T_1 C_2 + ...), so the
 * composite of the ranks' exact images is the exact image
 * (ParaView/docs/parallel-rendering.md).
 *
 * The mapper is registered under the name "Exact tetra (CPU)" and made the
 * active mapper. TranslucentSurfaces (on by default, vtkTetrahedraVolumeRepresentation):
 * the view's translucent surface representations are integrated exactly with
 * the volume, as for vtkStochasticVolumeRepresentation
 * (spt::ViewTranslucentSurfaces).
 *
 * @sa vtkExactTetrahedraMapper vtkStochasticVolumeRepresentation
 * vtkTetrahedraVolumeRepresentation
 */
#ifndef vtkExactVolumeRepresentation_h
#define vtkExactVolumeRepresentation_h

#include "sptRemotingStochasticViewsModule.h" // For export macro
#include "vtkSmartPointer.h"                  // For the mapper
#include "vtkTetrahedraVolumeRepresentation.h"

class vtkExactTetrahedraMapper;

class SPTREMOTINGSTOCHASTICVIEWS_EXPORT vtkExactVolumeRepresentation
  : public vtkTetrahedraVolumeRepresentation
{
public:
  static vtkExactVolumeRepresentation* New();
  vtkTypeMacro(vtkExactVolumeRepresentation, vtkTetrahedraVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name under which the exact mapper is registered with AddVolumeMapper.
  static const char* GetExactMapperName() { return "Exact tetra (CPU)"; }

  /**
   * The exact mapper: registered as GetExactMapperName() and made the active
   * mapper. The proxy passes its mapper subproxy's object here; a
   * representation made without one makes its own.
   */
  void SetExactMapper(vtkExactTetrahedraMapper* mapper);
  vtkExactTetrahedraMapper* GetExactMapper();

protected:
  vtkExactVolumeRepresentation();
  ~vtkExactVolumeRepresentation() override;

  vtkTetrahedraVolumeMapper* GetTetrahedraMapper() override;
  void GiveTranslucentActors(const std::vector<vtkActor*>& actors) override;

  vtkSmartPointer<vtkExactTetrahedraMapper> ExactMapper;

private:
  vtkExactVolumeRepresentation(const vtkExactVolumeRepresentation&) = delete;
  void operator=(const vtkExactVolumeRepresentation&) = delete;
};

#endif
