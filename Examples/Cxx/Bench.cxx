// spt-bench: error against frame time for a scene file, for the stochastic
// mapper and for what a VTK user would use instead. Prints a table and
// writes a CSV.
//
//   spt-bench SCENE.json [--methods spt,spt-raster,vtk-pt,vtk-zsweep,vtk-raycast,vtk-resample]
//             [--repetitions 1,4,16,64] [--depth-modes sampled,front,middle,back]
//             [--frames N] [--size WxH] [--split 1,2,4,8] [--subdivide 0,1]
//             [--resample-dims N|NxNxN] [--csv out.csv] [--plot out.png]
//             [--progressive] [--images DIR] [--cache DIR] [--data-dir DIR]
//
// Each configuration gets its own window; one warm-up frame, then N timed
// frames (median, min, max; the GPU is waited for). Errors are colour RMSE
// and PSNR of the last frame against vtkStochasticReferenceRenderer's image,
// computed once per scene, size and data folder and cached as .vti under
// --cache; for scenes of several volumes also in the overlap region (pixels
// where two volumes each cover more than 5 %). The methods and their opacity
// conventions: sptBenchMethods.h, sptBenchResample.h (vtk-resample, whose
// resampling time is its own column, not part of the frame time).
// spt rows also give the mapper's GPU and host memory per cell (the GPU's
// includes the image-sized ensemble buffers) and, where spt-raster was run at
// the same LR and cells, their frame time over the raster limit ("x raster").
// spt-no-culling, -no-variants, -no-direct, -no-region, -no-cache and
// spt-general run spt with one (all) of the mapper's specializations off
// (vtkOpenGLStochasticTetrahedraMapper::Specializations): their note gives
// the time as a ratio to spt's, what that specialization saves.
//
// --split N shows a one-volume scene's grid as N volumes (cells interleaved,
// cell id modulo N; same property): the total cell count stays fixed, so the
// cost must not grow with N. The image stays the same.
//
// --subdivide L refines every tetrahedron into 8^L (edge midpoints, point data
// averaged on the edge: the same piecewise-linear field, so the same
// reference image) and prints, per method, the fitted exponent of frame time
// against cell count. With any level above 0 every grid is first made of
// tetrahedra only, so the cell counts are tetrahedra at every level.
//
// --from-csv FILE reads the rows of an earlier --csv instead of measuring,
// and prints and plots them (the scene gives the plot's title and size).
//
// --images DIR writes each row's last frame there as a PNG (to look at).
//
// --plot draws error (log) against median frame time (log): one line per SPT
// depth mode over LR, one point per other method (VTK's charts, offscreen).
// --progressive also measures, for spt Sampled with the camera still, the time
// until the accumulated image reaches RMSE 0.02, 0.01 and 0.005 (4
// repetitions per frame, up to 4096), to set against one frame of each VTK
// method in the table.
#include "sptBenchMethods.h"
#include "sptBenchOptions.h"
#include "sptBenchPlot.h"
#include "sptBenchReference.h"
#include "sptBenchReport.h"
#include "sptTetrahedraSubdivision.h"

#include "vtkOffscreenRenderWindowFactory.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtksys/SystemTools.hxx"

#include <malloc.h> // mallopt

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The scene's grids refined to each requested level (index = level).
bool RefineGrids(vtkStochasticScene* scene, int maximumLevel,
  std::vector<std::vector<vtkSmartPointer<vtkUnstructuredGrid>>>& levels, std::string& error)
{
  levels.assign(1, {});
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    levels[0].push_back(maximumLevel > 0 ? spt::AsTetrahedra(scene->GetVolumeGrid(v))
                                         : vtkSmartPointer<vtkUnstructuredGrid>(scene->GetVolumeGrid(v)));
  }
  for (int level = 1; level <= maximumLevel; ++level)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    levels.emplace_back();
    for (const auto& coarse : levels[level - 1])
    {
      auto fine = spt::SubdivideTetrahedra(coarse, error);
      if (!fine)
      {
        return false;
      }
      levels[level].push_back(fine);
    }
    timer->StopTimer();
    std::fprintf(stderr, "spt-bench: subdivision level %d made in %.1f s\n", level,
      timer->GetElapsedTime());
  }
  return true;
}

/// Progressive spt against fixed targets and against the error of each other
/// method's one frame (on the unrefined grids), with the time as a ratio to it.
bool RunProgressive(const spt::BenchInput& input, const std::vector<float>& exact,
  const std::vector<spt::BenchRow>& rows, std::string& error)
{
  std::vector<double> targets;
  std::vector<const spt::BenchRow*> owners; // nullptr: a fixed target
  for (const spt::BenchRow& row : rows)
  {
    if (row.Method.compare(0, 3, "vtk") == 0 && row.RMSE > 0.0 && row.Level == input.Level &&
      row.Volumes == input.Scene->GetNumberOfVolumes())
    {
      targets.push_back(row.RMSE);
      owners.push_back(&row);
    }
  }
  for (double fixed : { 0.02, 0.01, 0.005 })
  {
    targets.push_back(fixed);
    owners.push_back(nullptr);
  }
  std::vector<double> milliseconds;
  std::vector<int> reached;
  if (!spt::MeasureProgressive(input, exact, targets, milliseconds, reached, error))
  {
    return false;
  }
  std::printf("\nprogressive spt Sampled, camera still (4 repetitions per frame; stops at LR "
              "4096 or 600 s):\n\n"
              "| target RMSE | time to reach it (ms) | LR then | x that method's frame time |\n"
              "|---|---|---|---|\n");
  for (std::size_t t = 0; t < targets.size(); ++t)
  {
    const std::string name =
      owners[t] ? " (" + owners[t]->Method + "'s)" : std::string();
    if (milliseconds[t] >= 0.0)
    {
      char ratio[32] = "-";
      if (owners[t] && owners[t]->Median > 0.0)
      {
        std::snprintf(ratio, sizeof(ratio), "%.2f", milliseconds[t] / owners[t]->Median);
      }
      std::printf("| %.4f%s | %.1f | %d | %s |\n", targets[t], name.c_str(), milliseconds[t],
        reached[t], ratio);
    }
    else
    {
      std::printf("| %.4f%s | not reached | - | - |\n", targets[t], name.c_str());
    }
  }
  return true;
}

bool WritePlot(const std::vector<spt::BenchRow>& rows, const spt::BenchOptions& options,
  vtkStochasticScene* scene, std::string& error)
{
  const std::string title = vtksys::SystemTools::GetFilenameName(options.ScenePath) + ", " +
    std::to_string(scene->GetWidth()) + "x" + std::to_string(scene->GetHeight());
  vtkSmartPointer<vtkRenderWindow> plotWindow =
    vtkSmartPointer<vtkRenderWindow>::Take(vtkOffscreenRenderWindowFactory::NewRenderWindow());
  if (plotWindow)
  {
    plotWindow->SetSize(800, 600);
  }
  return spt::WriteErrorTimePlot(
    plotWindow, spt::BenchPlotSeries(rows), title, options.PlotPath, error);
}
}

namespace
{
/**
 * Keeps freed heap memory in the process. A software GL (llvmpipe) allocates
 * its binned scene, hundreds of MB for a frame of 187k cells at LR 4, with
 * malloc and frees it at the end of the frame. With glibc's defaults that
 * memory goes back to the kernel (mmap'd chunks, trimmed heaps, the dynamic
 * mmap threshold deciding which per run) and the next frame page-faults it in
 * again: measured on bluntfin 256x256, spt-raster LR 4, 428k minor faults and
 * a median of 2964 ms against 49k faults and 805 ms with this, in the same
 * minute; whether glibc's threshold adapted early made the 286 against 740 ms
 * of earlier runs. Frame times then measure rendering, not the allocator.
 */
void KeepFreedMemory()
{
  mallopt(M_MMAP_THRESHOLD, 32 << 20); // the largest; fixed, so not adapted per run
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // freed memory stays for the next frame
}
}

int main(int argc, char* argv[])
{
  KeepFreedMemory();
  spt::BenchOptions options;
  const int status = spt::ParseBenchOptions(argc, argv, options);
  if (status >= 0)
  {
    return status;
  }
  {
    std::ifstream file(options.ScenePath);
    std::stringstream text;
    text << file.rdbuf();
    options.SceneText = text.str();
  }
  vtkNew<vtkStochasticScene> scene;
  if (!options.DataDirectory.empty())
  {
    scene->SetDataDirectory(options.DataDirectory.c_str());
  }
  if (!scene->ReadFile(options.ScenePath.c_str()))
  {
    std::fprintf(stderr, "spt-bench: %s\n", scene->GetErrorMessage());
    return 1;
  }
  if (options.Width > 0)
  {
    scene->SetSize(options.Width, options.Height);
  }
  const bool splitting = options.Splits.size() > 1 || options.Splits[0] > 1;
  if (splitting && scene->GetNumberOfVolumes() != 1)
  {
    std::fprintf(stderr, "spt-bench: --split needs a scene of one volume\n");
    return 1;
  }
  std::string error;
  if (!options.FromCsv.empty())
  {
    // Redraw: the table, exponents, comparisons and plot of rows measured before.
    std::vector<spt::BenchRow> rows;
    if (!spt::ReadBenchCsv(options.FromCsv, rows))
    {
      std::fprintf(stderr, "spt-bench: cannot read rows from %s\n", options.FromCsv.c_str());
      return 1;
    }
    spt::PrintBenchTable(rows);
    spt::PrintCostExponents(rows);
    spt::PrintCurveAgainstPoints(rows);
    if (!options.PlotPath.empty() && !WritePlot(rows, options, scene, error))
    {
      std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
      return 1;
    }
    return 0;
  }
  std::vector<float> exact;
  std::vector<unsigned char> overlap;
  if (!spt::CachedReference(scene, options, -1, exact, error) ||
    !spt::OverlapMask(scene, options, overlap, error))
  {
    std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
    return 1;
  }
  std::vector<std::vector<vtkSmartPointer<vtkUnstructuredGrid>>> levels;
  const int maximumLevel = *std::max_element(options.Subdivisions.begin(), options.Subdivisions.end());
  if (!RefineGrids(scene, maximumLevel, levels, error))
  {
    std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
    return 1;
  }

  std::vector<spt::BenchRow> rows;
  for (int level : options.Subdivisions)
  {
    for (int split : options.Splits)
    {
      spt::BenchInput input;
      input.Scene = scene;
      input.Split = split;
      input.Level = level;
      input.Options = &options;
      for (const auto& grid : levels[level])
      {
        input.Grids.push_back(grid);
      }
      for (const std::string& method : options.Methods)
      {
        if (method == "vtk-resample" && split > 1)
        {
          // One image of the whole grid: interleaved parts would be images of holes.
          std::fprintf(stderr, "spt-bench: vtk-resample is not split (--split %d)\n", split);
          continue;
        }
        const bool general = spt::SpecializationsOfMethod(method) >= 0;
        const bool stochastic = method == "spt" || method == "spt-raster" || general;
        // The raster limit has no depth mode: its fragments write no particle.
        const std::vector<int> modes =
          method == "spt" || general ? options.DepthModes : std::vector<int>{ -1 };
        const std::vector<int> counts = stochastic ? options.Repetitions : std::vector<int>{ 0 };
        // Estimators side by side for spt itself (the others keep the default).
        const std::vector<int> estimators =
          method == "spt" ? options.Estimators : std::vector<int>{ -1 };
        for (std::size_t combination = 0; combination < estimators.size() * modes.size();
             ++combination)
        {
          input.Estimator = estimators[combination / modes.size()];
          const int mode = modes[combination % modes.size()];
          for (int count : counts)
          {
            spt::BenchRow row;
            row.Method = method;
            row.Repetitions = count;
            row.Volumes = splitting ? split : scene->GetNumberOfVolumes();
            if (mode >= 0)
            {
              row.Depth = vtkStochasticTetrahedraMapper::GetDepthModeName(mode);
            }
            if (!spt::MeasureRow(input, std::max(mode, 0), exact, overlap, row, error))
            {
              if (method != "vtk-resample")
              {
                std::fprintf(stderr, "spt-bench: %s: %s\n", method.c_str(), error.c_str());
                return 1;
              }
              // Said in the table, not faked: this scene is beyond what it can draw.
              row.Cells = input.CellCount();
              row.Level = level;
              row.Median = row.Min = row.Max = 0.0;
              row.Note = "not drawn: " + error;
            }
            rows.push_back(row);
            std::fprintf(stderr, "spt-bench: %s %s %s LR=%d volumes=%d cells=%lld: %.1f ms\n",
              method.c_str(), row.Depth.c_str(), row.Estimator.c_str(), count, row.Volumes,
              static_cast<long long>(row.Cells), row.Median);
          }
        }
      }
    }
  }

  std::printf("scene %s, %dx%d, %d frames each (after one warm-up); renderer %s\n\n",
    options.ScenePath.c_str(), scene->GetWidth(), scene->GetHeight(), options.Frames,
    vtkOffscreenRenderWindowFactory::DescribeRenderer().c_str());
  spt::SetRasterRatios(rows);
  spt::SetSpecializationRatios(rows);
  spt::PrintBenchTable(rows);
  spt::PrintCostExponents(rows);
  spt::PrintEstimatorComparison(rows);
  spt::PrintCurveAgainstPoints(rows);
  if (!options.CsvPath.empty() && !spt::WriteBenchCsv(rows, options.CsvPath))
  {
    std::fprintf(stderr, "spt-bench: could not write %s\n", options.CsvPath.c_str());
    return 1;
  }
  if (options.Progressive)
  {
    spt::BenchInput input;
    input.Scene = scene;
    input.Options = &options;
    for (const auto& grid : levels[0])
    {
      input.Grids.push_back(grid);
    }
    if (!RunProgressive(input, exact, rows, error))
    {
      std::fprintf(stderr, "spt-bench: progressive: %s\n", error.c_str());
      return 1;
    }
  }
  if (!options.PlotPath.empty())
  {
    if (!WritePlot(rows, options, scene, error))
    {
      std::fprintf(stderr, "spt-bench: %s\n", error.c_str());
      return 1;
    }
    std::fprintf(stderr, "spt-bench: plot written to %s\n", options.PlotPath.c_str());
  }
  return 0;
}
