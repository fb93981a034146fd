/**
 * @class   vtkStochasticVolumeRepresentation
 * @brief   ParaView's unstructured-grid volume representation, drawn with
 *          stochastic projected tetrahedra.
 *
 * Everything but the mapper is ParaView's vtkUnstructuredGridVolumeRepresentation:
 * the colour and opacity transfer functions, the scalar array chosen with
 * ColorArrayName, the LOD geometry, and the data movement of parallel runs
 * (each rank keeps a spatial partition of the cells, each cell on exactly one
 * rank, and ordered compositing blends the ranks' images in visibility order).
 *
 * Composite inputs are merged into one unstructured grid by the superclass's
 * vtkVolumeRepresentationPreprocessor before they reach the mapper, so all
 * blocks share one stochastic buffer: blocks that interpenetrate are drawn
 * correctly, with no visibility order among them.
 *
 * The mapper is registered under the name "Stochastic tetra" and made the
 * active one. Its settings (repetitions, depth mode, seed, progressive
 * refinement) are properties of its own proxy, exposed by this
 * representation's proxy (StochasticTetra.xml). The component of a vector
 * array follows the colour map's vector mode, as in ParaView's other volume
 * representations.
 *
 * @sa vtkStochasticTetrahedraMapper vtkUnstructuredGridVolumeRepresentation
 */
#ifndef vtkStochasticVolumeRepresentation_h
#define vtkStochasticVolumeRepresentation_h

#include "sptRemotingStochasticViewsModule.h" // For export macro
#include "vtkSmartPointer.h"                  // For the mapper
#include "vtkUnstructuredGridVolumeRepresentation.h"

class vtkStochasticTetrahedraMapper;

class SPTREMOTINGSTOCHASTICVIEWS_EXPORT vtkStochasticVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkStochasticVolumeRepresentation* New();
  vtkTypeMacro(vtkStochasticVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name under which the stochastic mapper is registered with AddVolumeMapper.
  static const char* GetStochasticMapperName() { return "Stochastic tetra"; }

  ///@{
  /**
   * The stochastic mapper: registered as GetStochasticMapperName() and made
   * the active mapper. The proxy passes its mapper subproxy's object here; a
   * representation made without a proxy creates its own.
   */
  void SetStochasticMapper(vtkStochasticTetrahedraMapper* mapper);
  vtkStochasticTetrahedraMapper* GetStochasticMapper();
  ///@}

protected:
  vtkStochasticVolumeRepresentation();
  ~vtkStochasticVolumeRepresentation() override;

  /// The superclass's settings, then the array component from the colour map.
  void UpdateMapperParameters() override;

  vtkSmartPointer<vtkStochasticTetrahedraMapper> StochasticMapper;

private:
  vtkStochasticVolumeRepresentation(const vtkStochasticVolumeRepresentation&) = delete;
  void operator=(const vtkStochasticVolumeRepresentation&) = delete;
};

#endif
