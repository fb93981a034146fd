#include "sptBenchPlot.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>

namespace spt
{
bool WriteErrorTimePlot(vtkRenderWindow* window, const std::vector<PlotSeries>& series,
  const std::string& title, const std::string& path, std::string& error)
{
  if (!window)
  {
    error = "no offscreen render window for the plot";
    return false;
  }
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("frame time (ms)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("colour RMSE against the reference");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);

  // A distinct colour per series (Tableau-like, readable on white).
  const unsigned char colours[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 } };
  std::vector<vtkSmartPointer<vtkTable>> tables; // kept alive until rendered
  double lowest[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, highest[2] = { 0.0, 0.0 };
  for (std::size_t s = 0; s < series.size(); ++s)
  {
    const PlotSeries& one = series[s];
    for (std::size_t i = 0; i < one.Milliseconds.size(); ++i)
    {
      const double xy[2] = { one.Milliseconds[i], std::max(one.Errors[i], 1e-6) };
      for (int k = 0; k < 2; ++k)
      {
        lowest[k] = std::min(lowest[k], xy[k]);
        highest[k] = std::max(highest[k], xy[k]);
      }
    }
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("ms");
    y->SetName(one.Name.c_str());
    for (std::size_t i = 0; i < one.Milliseconds.size(); ++i)
    {
      x->InsertNextValue(one.Milliseconds[i]);
      y->InsertNextValue(std::max(one.Errors[i], 1e-6)); // log axis
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    const bool line = one.Milliseconds.size() > 1;
    vtkPlot* plot = chart->AddPlot(line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    const unsigned char* c = colours[s % 8];
    plot->SetColor(c[0], c[1], c[2], 255);
    plot->SetWidth(line ? 2.0f : 1.0f);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot))
    {
      points->SetMarkerStyle(line ? vtkPlotPoints::CIRCLE : vtkPlotPoints::DIAMOND);
      points->SetMarkerSize(line ? 6.0f : 12.0f);
    }
  }
  if (highest[0] > 0.0)
  {
    // Fixed ranges with a margin: the automatic ones end at the extreme
    // points, which then sit half outside the frame.
    const int axes[2] = { vtkAxis::BOTTOM, vtkAxis::LEFT };
    for (int k = 0; k < 2; ++k)
    {
      chart->GetAxis(axes[k])->SetBehavior(vtkAxis::FIXED);
      chart->GetAxis(axes[k])->SetUnscaledRange(lowest[k] / 1.4, highest[k] * 1.4);
    }
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // the frame above, not one more
  capture->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "could not write " + path;
    return false;
  }
  return true;
}
}
