// VTK's regression comparison of a window's image with the test's baseline
// (-V, -T, -D from the driver), on the image as it is now: the same
// comparison as vtkRegressionTestImage (vtkTesting, vtkImageDifference, the
// same threshold, its failure images and dashboard output), without the
// render vtkTesting::RegressionTest adds before reading the window. The
// mapper draws its whole ensemble again in that render (LR repetitions, the
// same pixels at a fixed seed), which doubled the cost of a baseline test
// (TestStochasticBluntfinDensity, 200 x 200, LR 16: 18.3 s CPU, of which
// the second render about 10 s). The window must have been rendered.
#ifndef sptRegressionImage_h
#define sptRegressionImage_h

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"

#include <iostream>
#include <sstream>

namespace spt
{
namespace test
{
/// vtkTesting::PASSED, FAILED or NOT_RUN (no -V baseline), as
/// vtkRegressionTestImageThreshold(window, threshold) returns.
inline int RegressionTestRenderedImage(
  int argc, char* argv[], vtkRenderWindow* window, double threshold = 0.15)
{
  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  if (!testing->IsValidImageSpecified())
  {
    return vtkTesting::NOT_RUN;
  }
  testing->SetRenderWindow(window);
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff(); // as vtkTesting reads it, and CompareStrict
  grab->ShouldRerenderOff();  // the image already drawn: no second ensemble
  std::ostringstream out;
  const int result = testing->RegressionTest(grab, threshold, out);
  std::cout << out.str();
  return result;
}
}
}

#endif
