/**
 * @file sptBenchMethods.h
 * @brief spt-bench's methods, each set up in its own offscreen window and
 *        timed the same way: one warm-up frame, then N frames (the GPU waited
 *        for), the last frame compared with the reference.
 *
 * Methods: `spt` (vtkStochasticTetrahedraMapper, no progressive refinement:
 * each frame is one independent estimate at that LR; several volumes share
 * one buffer through vtkStochasticMultiVolume), `spt-raster` (the same with
 * vtkOpenGLStochasticTetrahedraMapper's RasterLimitMode: the same proxy
 * geometry and repetitions with a trivial fragment shader, the cost of
 * rasterizing alone; its image means nothing, so no error), `vtk-pt`
 * (vtkProjectedTetrahedraMapper, opacity converted to its convention,
 * vtkStochasticScene::NewVolume), `vtk-zsweep`, `vtk-raycast` (VTK's
 * unstructured-grid mappers, the property as it is), `vtk-resample`
 * (sptBenchResample.h), `cpu-exact` (vtkExactTetrahedraMapper, the exact
 * integral on every core; its note gives the first frame, which builds the
 * cells, and a frame after a camera move, which reuses them) and
 * `cpu-exact-1thread` (the same on one thread: the speed-up's baseline).
 * VTK's unstructured-grid mappers get one vtkVolume per
 * grid (per-prop compositing, as a VTK user would).
 */
#ifndef sptBenchMethods_h
#define sptBenchMethods_h

#include "sptBenchOptions.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkStochasticScene;
class vtkUnstructuredGrid;

namespace spt
{
/// What one configuration draws: the scene, its grids at one refinement level.
struct BenchInput
{
  vtkStochasticScene* Scene = nullptr;
  std::vector<vtkUnstructuredGrid*> Grids; ///< per scene volume (refined, or the scene's own)
  int Split = 1;                           ///< > 1: Grids[0] shown as Split interleaved volumes
  int Level = 0;                           ///< --subdivide level of Grids
  int Estimator = -1;                      ///< spt: the estimator; -1: the mapper's default
  const BenchOptions* Options = nullptr;
  vtkIdType CellCount() const;
};

/// One row of spt-bench's table.
struct BenchRow
{
  std::string Method;
  std::string Depth = "-";
  std::string Estimator = "-"; ///< spt: GetEstimatorName of the mapper's estimator
  int Repetitions = 0; ///< spt: LR; others 0
  int Volumes = 1;
  int Level = 0;
  vtkIdType Cells = 0;                 ///< cells of all grids drawn
  double Median = 0, Min = 0, Max = 0; ///< frame time, ms
  double RMSE = -1, PSNR = -1, OverlapRMSE = -1;
  double PrepareMilliseconds = -1; ///< vtk-resample: resampling, not in the frame time
  double GPUBytesPerCell = -1;     ///< spt, spt-raster: the mapper's GPU memory / cells
  double HostBytesPerCell = -1;    ///< spt, spt-raster: its host memory / cells
  double RasterRatio = -1; ///< spt: median over spt-raster's at the same LR (SetRasterRatios)
  std::string Note;
};

/// Renders row.Method (with the spt depth mode) and fills the row's times,
/// errors and note; false with error on failure (a failed render is never a row).
bool MeasureRow(const BenchInput& input, int depthMode, const std::vector<float>& exact,
  const std::vector<unsigned char>& overlap, BenchRow& row, std::string& error);

/// Fills RasterRatio of each spt row that has an spt-raster row of the same
/// LR, volumes and cell count.
void SetRasterRatios(std::vector<BenchRow>& rows);

/// Notes, on each row of spt with specializations off (SpecializationsOfMethod),
/// its time as a ratio to the spt row of the same depth mode, LR and cells.
void SetSpecializationRatios(std::vector<BenchRow>& rows);

/**
 * Progressive refinement of spt Sampled with the camera still: frames of 4
 * repetitions each accumulate (up to 4096); the time (all frames so far,
 * warm-up excluded) at which the image first reaches each target RMSE, and
 * the LR then; -1 where not reached.
 */
bool MeasureProgressive(const BenchInput& input, const std::vector<float>& exact,
  const std::vector<double>& targets, std::vector<double>& milliseconds, std::vector<int>& reached,
  std::string& error);
}

#endif
