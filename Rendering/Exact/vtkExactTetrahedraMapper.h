/**
 * @class   vtkExactTetrahedraMapper
 * @brief   Exact volume rendering of unstructured grids on the CPU, for
 *          machines without a GPU.
 *
 * Every pixel's ray is integrated exactly (the emission-absorption integral
 * of docs/model.md section 1, to Tolerance per channel) by the project's exact
 * integrator (spt::ExactScene, the reference renderer's per-ray work), on
 * every core (vtkSMPTools), and the image is drawn into the render window
 * with its depth. Where vtkStochasticTetrahedraMapper needs a GPU to be
 * fast, this mapper needs none: on llvmpipe or OSMesa (pvbatch on a cluster
 * node, CI, a laptop over SSH) it gives the exact image faster than SPT gives
 * a noisy one (docs/exact-mapper.md).
 *
 * Inputs are those of vtkStochasticTetrahedraMapper: one vtkUnstructuredGrid
 * (any linear 3-D cells), a composite dataset of them shown with one
 * property, or several volumes through a vtkStochasticMultiVolume (one input
 * per port, each with its own property, array (SelectInputScalarArray) and
 * matrix); extinctions of overlapping volumes add and colours mix by
 * extinction, exactly. The opaque scene's depth is read back from the window
 * and ends the rays; the image is drawn with the depth where each ray first
 * meets the medium, so that opaque geometry in front hides it.
 *
 * The cells (face planes, scalar gradients, bounding volume hierarchy) are
 * built once per data, array or matrix change, the transfer function once
 * per property change: a camera move only casts new rays. An unchanged
 * frame (camera, viewport, volumes, opaque depth) redraws the last image.
 * When a full frame would exceed the volume's allocated render time (VTK
 * allots it from the window's desired update rate: while interacting), it
 * renders coarser pixels (blocks of
 * InteractivePixelSize, grown to fit the time), then the full image when
 * still. Long frames fire StartEvent, ProgressEvent and EndEvent, and stop
 * early when an observer calls SetAbortExecute(1) (the partial image
 * is drawn, the next frame renders again).
 *
 * @sa vtkStochasticTetrahedraMapper vtkStochasticReferenceRenderer
 * vtkStochasticMultiVolume vtkUnstructuredGridVolumeMapper
 */
#ifndef vtkExactTetrahedraMapper_h
#define vtkExactTetrahedraMapper_h

#include "sptRenderingExactModule.h" // For export macro
#include "vtkTetrahedraVolumeMapper.h"

#include <memory> // For the internals

class vtkActor;
class vtkActorCollection;
class vtkImageData;
class vtkWindow;

class SPTRENDERINGEXACT_EXPORT vtkExactTetrahedraMapper : public vtkTetrahedraVolumeMapper
{
public:
  static vtkExactTetrahedraMapper* New();
  vtkTypeMacro(vtkExactTetrahedraMapper, vtkTetrahedraVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /// Absolute error allowed per colour channel in each pixel's integral;
  /// 1e-5 by default (the reference's is 1e-6).
  vtkSetClampMacro(Tolerance, double, 1e-12, 1e-1);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Smallest block of pixels (side) one ray stands for while interacting;
  /// 2 by default. 1 turns coarse interactive frames off.
  vtkSetClampMacro(InteractivePixelSize, int, 1, 64);
  vtkGetMacro(InteractivePixelSize, int);
  ///@}

  ///@{
  /**
   * Translucent surfaces integrated exactly with the volumes, as the
   * reference does (docs/translucent-surfaces.md): each crossing of an
   * actor's surface of opacity a and colour c, with transmittance T so far,
   * adds T a c and leaves T (1 - a); an actor of opacity 1 ends the ray.
   * Colours as for vtkStochasticTetrahedraMapper::AddTranslucentActor
   * (scalars through the mapper's lookup table times the property's opacity,
   * or the property's colour and opacity), flat and unlit; invisible actors
   * are skipped. Give the actor to the mapper, not to the renderer too.
   */
  void AddTranslucentActor(vtkActor* actor);
  void RemoveTranslucentActor(vtkActor* actor);
  void RemoveAllTranslucentActors();
  int GetNumberOfTranslucentActors();
  vtkActorCollection* GetTranslucentActors();
  ///@}

  /// The last image (see vtkTetrahedraVolumeMapper): coarse frames give the coarse image.
  bool GetLastImage(vtkImageData* image) override;

  /// Side of the pixel blocks of the last frame (1: full resolution).
  vtkGetMacro(LastPixelSize, int);
  /// Wall seconds the last frame spent integrating (0 when it reused the image).
  vtkGetMacro(LastIntegrationSeconds, double);
  /// Whether the last frame read the window's depth back: only when the
  /// renderer has visible opaque geometry (or a depth it did not draw).
  vtkGetMacro(LastOpaqueDepthRead, bool);
  /// Cells ready for rays over all volumes (zero-volume cells left out).
  vtkIdType GetNumberOfCells();
  /// How many times cells were built since the mapper was made: camera
  /// moves do not add to it.
  int GetNumberOfCellBuilds();
  /// Host memory of the prepared cells, hierarchies and images, in bytes.
  vtkIdType GetHostMemoryInBytes();

protected:
  vtkExactTetrahedraMapper();
  ~vtkExactTetrahedraMapper() override;

  double Tolerance = 1e-5;
  int InteractivePixelSize = 2;
  int LastPixelSize = 1;
  double LastIntegrationSeconds = 0.0;
  bool LastOpaqueDepthRead = false;

private:
  vtkExactTetrahedraMapper(const vtkExactTetrahedraMapper&) = delete;
  void operator=(const vtkExactTetrahedraMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  bool PrepareVolumes(vtkRenderer* renderer, vtkVolume* volume);
  int ChoosePixelSize(vtkRenderer* renderer, vtkVolume* volume, int width, int height);
  void IntegrateImage(vtkRenderer* renderer, int width, int height, int pixelSize);
};

#endif
