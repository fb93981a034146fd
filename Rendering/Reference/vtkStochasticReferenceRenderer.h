/**
 * @class   vtkStochasticReferenceRenderer
 * @brief   Exact CPU reference image of one or several overlapping unstructured
 *          volumes: the ground truth every stochastic image is measured against.
 *
 * For each pixel it casts the ray VTK's camera gives that pixel's centre (so
 * the image aligns pixel for pixel with a rendered one), from the near
 * clipping plane to the far one or to the first opaque surface, and computes
 * the emission-absorption integral of docs/model.md section 1 in double precision:
 * extinctions of overlapping volumes add and colours mix by extinction. Each
 * volume has its own grid, scalar array, vtkVolumeProperty and matrix.
 * The integral is split at every cell boundary and transfer-function
 * breakpoint and integrated to Tolerance (absolute, per channel); see
 * sptRayIntegral.h.
 *
 * Cells are found with a bounding volume hierarchy per volume; pixels run in
 * parallel (vtkSMPTools); ProgressEvent is fired as rows complete.
 * Non-tetrahedral linear cells are split as the mapper splits them
 * (spt::BuildTetrahedralMesh). Surfaces are unlit and flat coloured (or
 * coloured per vertex or cell through an actor's mapper), opaque or
 * translucent (sptSurfaceCrossings.h).
 *
 * The output is a vtkImageData of Size[0] x Size[1] x 1 with the float RGBA
 * point array "RGBA": RGB the final colour (background or surface included),
 * A the coverage 1 - transmittance through the volumes and the translucent
 * surfaces (up to the first opaque surface).
 *
 * @sa vtkStochasticTetrahedraMapper
 */
#ifndef vtkStochasticReferenceRenderer_h
#define vtkStochasticReferenceRenderer_h

#include "sptRenderingReferenceModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For the internals

class vtkActor;
class vtkCamera;
class vtkDataSet;
class vtkMatrix4x4;
class vtkPlaneCollection;
class vtkPolyData;
class vtkVolume;
class vtkVolumeProperty;

class SPTRENDERINGREFERENCE_EXPORT vtkStochasticReferenceRenderer : public vtkImageAlgorithm
{
public:
  static vtkStochasticReferenceRenderer* New();
  vtkTypeMacro(vtkStochasticReferenceRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where a volume's scalars come from.
  enum Associations
  {
    PointData = 0,
    CellData = 1
  };

  /**
   * Add a volume: grid (any dataset of linear 3-D cells), the array to show
   * (name, PointData or CellData, component or -1 for the magnitude), its
   * property (component 0 is used) and an optional model matrix (nullptr:
   * identity). Returns the volume's index.
   */
  int AddVolume(vtkDataSet* grid, const char* arrayName, int association, int component,
    vtkVolumeProperty* property, vtkMatrix4x4* matrix);

  /**
   * Add the volume a vtkVolume shows: its mapper's input and array selection
   * (ScalarMode, ArrayName), its property, its matrix and its mapper's
   * clipping planes.
   */
  int AddVolume(vtkVolume* volume);

  /**
   * Clip volume index by planes (world coordinates, as
   * vtkAbstractMapper::SetClippingPlanes: what is kept is
   * (x - origin) . normal >= 0; at most 6; nullptr: none). Read at each run:
   * a bad plane is an error then.
   */
  void SetVolumeClippingPlanes(int index, vtkPlaneCollection* planes);

  /**
   * Shade volume index with point normals (the vertex gradients, each the
   * volume-weighted mean of its cells' gradients, interpolated linearly in
   * the cell) instead of the cell's own gradient (the default). Only a
   * property with Shade on uses it; the gradient opacity keeps the cell's.
   */
  void SetVolumePointNormals(int index, bool pointNormals);

  void RemoveAllVolumes();
  int GetNumberOfVolumes();

  /// Add an opaque, unlit surface of one colour (polygons are triangulated).
  void AddSurface(vtkPolyData* surface, double red, double green, double blue,
    vtkMatrix4x4* matrix = nullptr);

  /**
   * Add an unlit surface of one colour and opacity in [0, 1] (an error, and
   * nothing added, outside it). Each crossing of a ray with it, where T is
   * the transmittance so far, adds T opacity colour and leaves T (1 -
   * opacity); opacity 1 ends the ray as an opaque surface does. A ray through
   * an edge shared by two of its triangles crosses it once.
   */
  void AddSurface(vtkPolyData* surface, double red, double green, double blue, double opacity,
    vtkMatrix4x4* matrix);

  /**
   * Add the surface an actor shows: its mapper's vtkPolyData input, its
   * matrix, and the colours a vtkMapper gives it (scalars through the
   * mapper's lookup table, point or cell, times the property's opacity;
   * without scalar colouring the property's colour and opacity). Drawn flat
   * and unlit, interpolated across each triangle as a rasterizer does.
   */
  void AddSurface(vtkActor* actor);
  void RemoveAllSurfaces();
  int GetNumberOfSurfaces();

  ///@{
  /// The camera; its clipping range bounds the rays.
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /// Image size in pixels; 512 x 512 by default.
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /// Background colour (linear RGB); black by default.
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /// Absolute error allowed per colour channel; 1e-6 by default.
  vtkSetClampMacro(Tolerance, double, 1e-12, 1e-1);
  vtkGetMacro(Tolerance, double);
  ///@}

  /// Cells dropped because a scalar they touch is NaN or infinite (last run).
  vtkGetMacro(NumberOfSkippedCells, vtkIdType);

protected:
  vtkStochasticReferenceRenderer();
  ~vtkStochasticReferenceRenderer() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkMTimeType GetMTime() override;

  int Size[2] = { 512, 512 };
  double Background[3] = { 0.0, 0.0, 0.0 };
  double Tolerance = 1e-6;
  vtkIdType NumberOfSkippedCells = 0;

private:
  vtkStochasticReferenceRenderer(const vtkStochasticReferenceRenderer&) = delete;
  void operator=(const vtkStochasticReferenceRenderer&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
