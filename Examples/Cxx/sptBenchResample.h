/**
 * @file sptBenchResample.h
 * @brief spt-bench's `vtk-resample` method: what a VTK user does who has a GPU
 *        image ray caster and an unstructured grid. Each volume is resampled
 *        to an image (vtkResampleToImage) and drawn by
 *        vtkGPUVolumeRayCastMapper; several volumes go into one
 *        vtkMultiVolume, one input port each.
 *
 * Fairness choices, printed in spt-bench's note column:
 * - Opacity: the ray caster reads a transfer-function opacity per
 *   ScalarOpacityUnitDistance and corrects it for its step (1 - (1-a)^(d/u)),
 *   the convention of docs/model.md section 2 and of the reference, so it gets
 *   the scene's property as it is.
 * - Outside the mesh: vtkResampleToImage gives points outside every cell the
 *   value 0 and vtkValidPointMask = 0. Scalar 0 may be opaque (coarse-blobs:
 *   opacity 0.9 at r = 0), so those points get the sentinel
 *   lo - (hi - lo) instead, below every scalar of the volume and of its
 *   transfer function, where the opacity is set to 0. Between an inside and
 *   an outside sample the trilinear value then crosses lo about halfway: the
 *   volume ends about midway between them (a half-voxel boundary blur, and
 *   the values on that last half voxel are pulled toward lo).
 * - Sample distance: half the smallest voxel spacing, fixed
 *   (AutoAdjustSampleDistances off), no jittering.
 * - Shading and gradient opacity: the scene's (the note column says
 *   "shaded", "gradient opacity"); the ray caster takes its normals and
 *   gradient magnitudes from the resampled image, and scales each sample's
 *   alpha by the gradient opacity where the model scales the extinction.
 * - Clipping planes: the scene's, given to the ray caster.
 */
#ifndef sptBenchResample_h
#define sptBenchResample_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkRenderer;
class vtkStochasticScene;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

namespace spt
{
struct ResampledScene
{
  std::vector<vtkSmartPointer<vtkImageData>> Images; ///< one float scalar per point
  std::vector<vtkSmartPointer<vtkVolumeProperty>> Properties; ///< with the sentinel
  double Seconds = 0.0;        ///< vtkResampleToImage and the scalar copy, all volumes
  double SampleDistance = 0.0; ///< given to the ray caster
  int Dimensions[3] = { 0, 0, 0 };
};

/// Resamples grids[v] (scene volume v's array and component) to dimensions
/// over its bounds; false with error on failure.
bool ResampleScene(vtkStochasticScene* scene, const std::vector<vtkUnstructuredGrid*>& grids,
  const int dimensions[3], ResampledScene& out, std::string& error);

/// Adds the images to renderer with one vtkGPUVolumeRayCastMapper (a
/// vtkMultiVolume for several) and returns the mapper.
vtkSmartPointer<vtkGPUVolumeRayCastMapper> AddRayCastVolumes(
  vtkStochasticScene* scene, const ResampledScene& resampled, vtkRenderer* renderer);

/// One line for the note column: dimensions, sample distance, outside points.
std::string DescribeResampling(const ResampledScene& resampled);
}

#endif
