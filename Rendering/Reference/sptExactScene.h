/**
 * @file sptExactScene.h
 * @brief The exact emission-absorption integral of several overlapping
 *        unstructured volumes, prepared once and integrated along any number
 *        of rays: what vtkExactTetrahedraMapper renders every frame with.
 *
 * vtkStochasticReferenceRenderer prepares its cells relative to the camera on
 * every run, which suits a reference image but not a camera that moves. Here
 * each volume's cells (spt::TetrahedralWalk: face planes, neighbours, the
 * scalar as a linear function, a hierarchy over the boundary faces) are
 * placed relative to an anchor of their own
 * (the centre of the volume's world bounds), so they do not depend on the
 * camera: Prepare rebuilds a volume's cells only when its data, array or
 * matrix changed, and its transfer function only when its property did.
 * Rays are given in world coordinates; each volume takes them relative to
 * its anchor, in double, so offsets far from the origin cost no precision.
 *
 * The cells come from the reference's preparation (spt::PrepareTetrahedron:
 * same planes, same face rule) and the segments are integrated as the
 * reference does (spt::IntegrateSegments: pieces where segments do not
 * overlap, spt::IntegrateRay over the stretches where
 * volumes overlap), so the two agree to the integration tolerance; only the
 * way a ray finds its cells differs (the walk through face neighbours).
 *
 * @sa vtkStochasticReferenceRenderer sptRayIntegral.h
 */
#ifndef sptExactScene_h
#define sptExactScene_h

#include "sptRenderingReferenceModule.h" // For export macro

#include "sptClipping.h"
#include "sptLinearTransferTable.h"
#include "sptRayIntegral.h"
#include "sptTetrahedralWalk.h"
#include "sptTetrahedralMesh.h"
#include "sptTransferFunction.h"

#include "vtkType.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkDataObject;
class vtkVolumeProperty;

namespace spt
{
/// One volume as the scene is given it: a dataset or a composite of them
/// (all leaves share the property), the array to show, the property and the
/// model matrix (row-major, 16 values; nullptr: identity).
struct ExactVolumeSource
{
  vtkDataObject* Data = nullptr;
  ScalarSelection Selection;
  vtkVolumeProperty* Property = nullptr;
  const double* Matrix = nullptr;
  /// Shade with point normals (the vertex gradients interpolated in the
  /// cell, sptPointNormals.h) instead of the cell's own gradient.
  bool PointNormals = false;
};

/// One ray in world coordinates: origin + t * direction (unit), t in [0, TEnd].
struct ExactRay
{
  double Origin[3];
  double Direction[3];
  double TEnd;
};

/// What a ray gives: the integral and where it first meets a cell that is
/// not transparent (TFirst; infinite when none).
struct ExactRayResult
{
  RayIntegral Integral;
  double TFirst;
};

class SPTRENDERINGREFERENCE_EXPORT ExactScene
{
public:
  ExactScene();
  ~ExactScene();
  ExactScene(const ExactScene&) = delete;
  ExactScene& operator=(const ExactScene&) = delete;

  /// Empties volume index (its rays see nothing) until it is prepared again.
  void ClearVolume(std::size_t index);

  /// Volumes beyond count are dropped.
  void SetNumberOfVolumes(std::size_t count);
  std::size_t GetNumberOfVolumes() const { return this->Volumes.size(); }

  /**
   * Makes volume index show source, rebuilding its cells only if the data
   * (pointer or MTime), the selection or the matrix changed, and its
   * transfer function only if the property (pointer or MTime) changed.
   * Returns false with a sentence in error on bad input (the volume is then
   * empty: its rays see nothing); warning may hold a sentence either way.
   */
  bool Prepare(std::size_t index, const ExactVolumeSource& source, std::string& error,
    std::string& warning);

  /// Whether the last Prepare of any volume rebuilt something; resets it.
  bool TakeChanged();

  /**
   * Half-spaces that clip every volume (world coordinates; empty: none).
   * Marks the scene changed when they differ from the last ones.
   */
  void SetClipping(const std::vector<HalfSpace>& planes);
  const std::vector<HalfSpace>& GetClipping() const { return this->Clipping; }

  /// Absolute error allowed per colour channel (spt::IntegrateRay).
  void SetTolerance(double tolerance) { this->Tolerance = tolerance; }
  double GetTolerance() const { return this->Tolerance; }

  /// Scratch space of one thread: reuse it from ray to ray.
  struct Workspace
  {
    std::vector<RaySegment> Segments;
    std::vector<const TransferFunction*> Transfers;
    std::vector<const LinearTransferTable*> Tables;
    std::vector<RaySegment> Cluster; ///< overlapping segments, for the mixture
    std::vector<SegmentShading> Shadings; // per volume (Shading pointers stay valid)
    TetrahedralWalk::Workspace Walk;
  };

  /// The integral along ray through every volume, unshaded.
  ExactRayResult Integrate(const ExactRay& ray, Workspace& workspace) const;
  /**
   * The same, with the volumes whose property has Shade on lit by the
   * headlight light (unit, world axes: camera position - focal point), with
   * cell normals or, for a source with PointNormals, point normals; the
   * gradient opacity applies either way.
   */
  ExactRayResult Integrate(const ExactRay& ray, const double light[3], Workspace& workspace) const;

  /// World bounds of every prepared cell; false when there are none.
  bool GetBounds(double bounds[6]) const;

  /// Cells ready for rays (zero-volume cells are left out), over all volumes.
  vtkIdType GetNumberOfCells() const;
  /// Cells dropped for NaN or infinite scalars, over all volumes.
  vtkIdType GetNumberOfSkippedCells() const;
  /// Host memory of the prepared cells and hierarchies, in bytes.
  std::size_t GetMemoryBytes() const;

  /// How many times any volume's cells were rebuilt (for tests of the reuse).
  int GetNumberOfCellBuilds() const { return this->CellBuilds; }

  struct Cells; // one leaf dataset's cells
  struct Volume;

private:
  std::vector<std::unique_ptr<Volume>> Volumes;
  std::vector<HalfSpace> Clipping;
  double Tolerance = 1e-6;
  bool Changed = false;
  int CellBuilds = 0;
};
}

#endif
