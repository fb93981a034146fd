/**
 * @file sptGPUVolumes.h
 * @brief The OpenGL mapper's inputs on the GPU: one spt::GPUVolume per input
 *        port (made on first use), what the frame's plan needs to know of the
 *        drawn ones, and their screen rectangle.
 */
#ifndef sptGPUVolumes_h
#define sptGPUVolumes_h

#include "sptDrawnInput.h"
#include "sptEnsemblePasses.h"
#include "sptGPUVolume.h"
#include "sptScreenBounds.h"

#include "vtkIndent.h"
#include "vtkType.h"

#include <memory>
#include <ostream>
#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkWindow;

namespace spt
{
class GPUVolumes
{
public:
  /// The most input ports (vtkTetrahedraVolumeMapper::MaximumNumberOfInputs).
  static constexpr int MaximumNumberOfPorts = 16;

  /// The volume of port, made on first use.
  GPUVolume& operator[](int port);

  /**
   * The tables and cells of input on the GPU (cached unless cache is off;
   * cull: leave out the cells that cannot hold a particle), at most
   * maximumCellsPerBatch cells a batch (0: as many as fit); trackLength: also
   * the track-length estimator's cumulative colour table; pointNormals: the
   * vertex gradients of a shaded volume (GPUVolume::UploadCells). False, with
   * the error, when it cannot be drawn.
   */
  bool Upload(const DrawnInput& input, vtkOpenGLRenderWindow* window, bool cache, bool cull,
    vtkIdType maximumCellsPerBatch, std::string& error, std::string& warning,
    bool trackLength = false, bool pointNormals = false);

  ///@{
  /// Over every port's volume: uploads since construction, and the bytes held.
  vtkIdType GetNumberOfCellUploads() const;
  vtkIdType GetNumberOfTableUploads() const;
  vtkIdType GetGPUBytes() const;
  vtkIdType GetHostBytes() const;
  ///@}

  /**
   * What the plan needs of the drawn inputs (scene.Inputs, DrawnCells,
   * CellBatches, and Rebuilt: taken from each volume, so it is reported
   * once) and the volumes the passes draw.
   */
  void Describe(const std::vector<DrawnInput>& drawn, FrameScene& scene,
    std::vector<EnsembleFrame::Volume>& volumes);

  /// The union of the drawn inputs' screen rectangles (sptScreenBounds.h)
  /// under worldToClip and each volume's matrix, in a width x height viewport.
  PixelRectangle ScreenRectangle(
    const std::vector<DrawnInput>& drawn, vtkMatrix4x4* worldToClip, int width, int height);

  void ReleaseGraphicsResources(vtkWindow* window);
  /// One line per port that has a volume: its cells on the GPU.
  void PrintSelf(std::ostream& os, vtkIndent indent) const;

private:
  /// of(volume) summed over every port's volume.
  template <typename Of>
  vtkIdType Sum(Of of) const;

  std::unique_ptr<GPUVolume> Volumes[MaximumNumberOfPorts];
};
}

#endif
