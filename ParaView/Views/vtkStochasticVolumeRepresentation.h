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
 * ParallelCompositing chooses how the ranks of a parallel run are combined.
 * Ordered (the default) is ParaView's: cells are redistributed into convex
 * k-d tree boxes unless UseDataPartitions is on, and IceT blends the ranks'
 * images in visibility order, which needs partitions separable in depth.
 * Depth keeps every rank's cells where they are (no redistribution, any
 * decomposition) and combines the ranks' particles by depth in every
 * repetition (the mapper's PerRepetition or AllAtOnce compositing): the image
 * is then the serial estimator, drawn by one rank; the others draw no volume,
 * and IceT's blend of one image over empty ones returns it unchanged
 * (docs/depth-compositing.md).
 *
 * TranslucentSurfaces (on by default): the view's visible surface
 * representations of opacity below 1 are drawn in this volume's stochastic
 * buffer, as particles in depth order with the medium, and not by ParaView's
 * translucent pass (the first visible volume of the view that has it on
 * takes them; vtkTetrahedraVolumeRepresentation, spt::ViewTranslucentSurfaces,
 * ParaView/docs/translucent-surfaces.md).
 *
 * @sa vtkStochasticTetrahedraMapper vtkUnstructuredGridVolumeRepresentation
 * vtkTetrahedraVolumeRepresentation
 */
#ifndef vtkStochasticVolumeRepresentation_h
#define vtkStochasticVolumeRepresentation_h

#include "sptRemotingStochasticViewsModule.h" // For export macro
#include "vtkSmartPointer.h"                  // For the mapper
#include "vtkTetrahedraVolumeRepresentation.h"

#include <vector> // For the ranks that render

class vtkMultiProcessController;
class vtkStochasticTetrahedraMapper;

class SPTREMOTINGSTOCHASTICVIEWS_EXPORT vtkStochasticVolumeRepresentation
  : public vtkTetrahedraVolumeRepresentation
{
public:
  static vtkStochasticVolumeRepresentation* New();
  vtkTypeMacro(vtkStochasticVolumeRepresentation, vtkTetrahedraVolumeRepresentation);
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

  /// How the ranks' images are combined in a parallel run.
  enum ParallelCompositingModes
  {
    Ordered = 0,           ///< ParaView's ordered compositing (redistributes unless UseDataPartitions)
    DepthPerRepetition,    ///< depth compositing, one repetition at a time
    DepthAllAtOnce         ///< depth compositing, all repetitions of a frame together
  };

  ///@{
  /// Ordered (default), DepthPerRepetition or DepthAllAtOnce.
  vtkSetClampMacro(ParallelCompositing, int, Ordered, DepthAllAtOnce);
  vtkGetMacro(ParallelCompositing, int);
  ///@}

  /// Depth mode: keeps the data partitions as they are (no redistribution).
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkStochasticVolumeRepresentation();
  ~vtkStochasticVolumeRepresentation() override;

  /// The superclass's settings; Ordered compositing clears the mapper's own.
  void UpdateMapperParameters() override;

  vtkTetrahedraVolumeMapper* GetTetrahedraMapper() override;
  void GiveTranslucentActors(const std::vector<vtkActor*>& actors) override;

  vtkSmartPointer<vtkStochasticTetrahedraMapper> StochasticMapper;
  int ParallelCompositing = Ordered;

  /**
   * Depth mode, before every render (collective on every rank): the ranks
   * whose volume will render get a controller of their own for the mapper,
   * and a rank that holds cells but cannot render them (no such array) stops
   * the frame on every rank with an error instead of a hang.
   */
  void PrepareDepthCompositing();

  vtkSmartPointer<vtkMultiProcessController> RenderingController; // the ranks that render
  std::vector<int> RenderingRanks; // which ranks RenderingController holds (1: renders)
  bool PartitionsOverlap = false;  // Ordered, UseDataPartitions: the ranks' bounds overlap

private:
  vtkStochasticVolumeRepresentation(const vtkStochasticVolumeRepresentation&) = delete;
  void operator=(const vtkStochasticVolumeRepresentation&) = delete;
};

#endif
