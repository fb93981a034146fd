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
 * active mapper. TranslucentSurfaces (on by default): the view's translucent
 * surface representations are integrated exactly with the volume, as for
 * vtkStochasticVolumeRepresentation (spt::ViewTranslucentSurfaces).
 *
 * @sa vtkExactTetrahedraMapper vtkStochasticVolumeRepresentation
 */
#ifndef vtkExactVolumeRepresentation_h
#define vtkExactVolumeRepresentation_h

#include "sptRemotingStochasticViewsModule.h" // For export macro
#include "vtkSmartPointer.h"                  // For the mapper
#include "vtkUnstructuredGridVolumeRepresentation.h"

#include <memory> // For the translucent surfaces

class vtkExactTetrahedraMapper;
namespace spt
{
class ViewTranslucentSurfaces;
}

class SPTREMOTINGSTOCHASTICVIEWS_EXPORT vtkExactVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkExactVolumeRepresentation* New();
  vtkTypeMacro(vtkExactVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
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

  ///@{
  /// On (default): the view's translucent surfaces are integrated with this
  /// volume (when it is the first visible volume of the view with this on).
  void SetTranslucentSurfaces(int enabled);
  int GetTranslucentSurfaces();
  ///@}

  /// Surface representations the last render integrated with this volume.
  int GetNumberOfTranslucentSurfaces();

  ///@{
  /**
   * vtkVolumeProperty's lighting, as ParaView's Volume representation of image
   * data sets it: Shade (off by default) and the coefficients (component 0
   * and every other), forwarded to the property the mapper reads. The
   * mapper shades with the cell's scalar gradient under one headlight at the
   * camera (docs/model.md, section 8).
   */
  void SetShade(bool shade);
  void SetAmbient(double ambient);
  void SetDiffuse(double diffuse);
  void SetSpecular(double specular);
  void SetSpecularPower(double power);
  ///@}

protected:
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkExactVolumeRepresentation();
  ~vtkExactVolumeRepresentation() override;

  void UpdateMapperParameters() override;

  vtkSmartPointer<vtkExactTetrahedraMapper> ExactMapper;
  /// The view's translucent surfaces, handed to the mapper per frame (last: goes first).
  std::unique_ptr<spt::ViewTranslucentSurfaces> Surfaces;

private:
  vtkExactVolumeRepresentation(const vtkExactVolumeRepresentation&) = delete;
  void operator=(const vtkExactVolumeRepresentation&) = delete;
};

#endif
