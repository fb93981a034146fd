/**
 * @file sptBenchOptions.h
 * @brief spt-bench's command line: what to measure, and how.
 */
#ifndef sptBenchOptions_h
#define sptBenchOptions_h

#include <string>
#include <vector>

namespace spt
{
struct BenchOptions
{
  std::string ScenePath, CsvPath, PlotPath, DataDirectory, CacheDirectory = "spt-bench-cache";
  std::string FromCsv;        ///< --from-csv: no measuring, the rows of an earlier --csv
  std::string ImageDirectory; ///< --images: each row's last frame as a PNG there
  std::string SceneText; ///< the file's text: part of the cached reference's name
  bool Progressive = false;
  std::vector<std::string> Methods = { "spt", "vtk-pt" };
  std::vector<int> Repetitions = { 1, 4, 16, 64 };
  std::vector<int> DepthModes = { 0 };
  /// spt's estimators (vtkStochasticTetrahedraMapper::Estimators); -1: the mapper's default
  std::vector<int> Estimators = { -1 };
  std::vector<int> Splits = { 1 };
  std::vector<int> Subdivisions = { 0 }; ///< refinement levels (8^level cells per tetrahedron)
  int ResampleDimensions[3] = { 128, 128, 128 }; ///< vtk-resample's image
  int Frames = 3, Width = 0, Height = 0;
};

/// The methods spt-bench knows.
bool IsBenchMethod(const std::string& name);

/**
 * For spt-no-culling, spt-no-variants, spt-no-direct, spt-no-region,
 * spt-no-cache (spt with that one specialization off) and spt-general (all
 * off): the vtkOpenGLStochasticTetrahedraMapper::Specializations to set;
 * -1 for any other method.
 */
int SpecializationsOfMethod(const std::string& name);

/**
 * Parses argv into options. Returns -1 to go on, else the exit status
 * (usage printed: 2).
 */
int ParseBenchOptions(int argc, char* argv[], BenchOptions& options);

/// Comma-separated items, empty ones dropped.
std::vector<std::string> SplitList(const std::string& text);
}

#endif
