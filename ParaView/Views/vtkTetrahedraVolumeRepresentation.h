/**
 * @class   vtkTetrahedraVolumeRepresentation
 * @brief   What ParaView's two tetrahedra volume representations share:
 *          the view's translucent surfaces, the lighting of the volume
 *          property, and the array component the colour map chooses.
 *
 * The base of vtkStochasticVolumeRepresentation and
 * vtkExactVolumeRepresentation; each subclass owns its mapper and says
 * which it is (GetTetrahedraMapper) and how it takes the view's surfaces
 * (GiveTranslucentActors).
 *
 * TranslucentSurfaces (on by default): the view's visible surface
 * representations of opacity below 1 are handed to this volume's mapper and
 * not drawn by ParaView's translucent pass (the first visible volume of the
 * view that has it on takes them; spt::ViewTranslucentSurfaces,
 * ParaView/docs/translucent-surfaces.md).
 *
 * @sa vtkStochasticVolumeRepresentation vtkExactVolumeRepresentation
 * vtkTetrahedraVolumeMapper
 */
#ifndef vtkTetrahedraVolumeRepresentation_h
#define vtkTetrahedraVolumeRepresentation_h

#include "sptRemotingStochasticViewsModule.h" // For export macro
#include "vtkUnstructuredGridVolumeRepresentation.h"

#include <memory> // For the translucent surfaces
#include <vector> // For GiveTranslucentActors

class vtkActor;
class vtkTetrahedraVolumeMapper;
namespace spt
{
class ViewTranslucentSurfaces;
}

class SPTREMOTINGSTOCHASTICVIEWS_EXPORT vtkTetrahedraVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  vtkAbstractTypeMacro(vtkTetrahedraVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * On (1, the default): the view's translucent surface representations are
   * handed to this volume's mapper (when it is the first visible volume of
   * the view with this on). Off: ParaView's translucent pass draws them.
   */
  void SetTranslucentSurfaces(int enabled);
  int GetTranslucentSurfaces();
  ///@}

  /// Surface representations the last render handed to this volume's mapper.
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
  vtkTetrahedraVolumeRepresentation();
  ~vtkTetrahedraVolumeRepresentation() override;

  /// The superclass's, and the view's translucent surfaces observed.
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  /// The superclass's settings, then the array component from the colour map.
  void UpdateMapperParameters() override;

  /// The subclass's mapper, made if it has none yet (nullptr if it cannot be made).
  virtual vtkTetrahedraVolumeMapper* GetTetrahedraMapper() = 0;

  /// Hands the subclass's mapper the stand-ins of this frame's surfaces (maybe none).
  virtual void GiveTranslucentActors(const std::vector<vtkActor*>& actors) = 0;

  /**
   * The view's translucent surfaces, handed to the mapper per frame. A
   * subclass's destructor resets it (it hands the mapper no surface, through
   * GiveTranslucentActors, as it goes).
   */
  std::unique_ptr<spt::ViewTranslucentSurfaces> Surfaces;

private:
  vtkTetrahedraVolumeRepresentation(const vtkTetrahedraVolumeRepresentation&) = delete;
  void operator=(const vtkTetrahedraVolumeRepresentation&) = delete;
};

#endif
