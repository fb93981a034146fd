/**
 * @file sptBenchPlot.h
 * @brief spt-bench's plot: error (log) against frame time (log), one line per
 *        series of several points (SPT over LR), one marker per single point
 *        (another method), drawn with VTK's charts in an offscreen window.
 */
#ifndef sptBenchPlot_h
#define sptBenchPlot_h

class vtkRenderWindow;

#include <string>
#include <vector>

namespace spt
{
struct PlotSeries
{
  std::string Name;
  std::vector<double> Milliseconds;
  std::vector<double> Errors;
};

/// Draws the plot in window (an offscreen window, sized by the caller) and
/// writes it as a PNG; false with error on failure.
bool WriteErrorTimePlot(vtkRenderWindow* window, const std::vector<PlotSeries>& series,
  const std::string& title, const std::string& path, std::string& error);
}

#endif
