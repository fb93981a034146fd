// Both mappers draw ParaView's default colour map as VTK evaluates it:
//   TestStochasticColorMaps SCENE.json SIZE LR [estimator NAME]
// The scene's first volume gets "Cool to Warm" (Diverging, over the range of
// the scene's colour nodes) and an opacity with a step (sharpness 1) and a
// sharp curve with an off-centre midpoint (docs/model.md section 2). Then
// - the exact mapper (vtkExactTetrahedraMapper) agrees with the reference to
//   1e-4 per pixel;
// - the stochastic mapper, two runs with independent seeds at LR, passes the
//   covered-pixel bias check against the reference (sptCoveredBias.h);
// - negative controls: given the same colour nodes read linearly in RGB, the
//   stochastic mapper fails that check and the exact mapper's image is over
//   1e-4 away; given the opacity's nodes without their midpoints and
//   sharpness, the exact mapper's image is over 1e-4 away: the comparisons
//   see the difference the sampling makes.
#include "sptCoveredBias.h"
#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
/// ParaView's "Cool to Warm" (its presets' RGB points) over [low, high], and
/// an opacity over the same range with a step and a sharp curve.
void SetColorMap(vtkVolumeProperty* property, double low, double high)
{
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToDiverging();
  color->AddRGBPoint(low, 0.23137254902, 0.298039215686, 0.752941176471);
  color->AddRGBPoint(0.5 * (low + high), 0.865, 0.865, 0.865);
  color->AddRGBPoint(high, 0.705882352941, 0.0156862745098, 0.149019607843);
  vtkNew<vtkPiecewiseFunction> opacity;
  const double w = high - low;
  opacity->AddPoint(low, 0.02);
  opacity->AddPoint(low + 0.2 * w, 0.05, 0.5, 1.0); // a step at 0.4 w
  opacity->AddPoint(low + 0.6 * w, 0.3, 0.25, 0.8); // sharp, midpoint 0.25
  opacity->AddPoint(high, 0.6);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}

/// The old reading of the colour: the same nodes, linear in RGB.
void ReadColorLinearly(vtkVolumeProperty* property, bool linear)
{
  vtkColorTransferFunction* color = property->GetRGBTransferFunction();
  linear ? color->SetColorSpaceToRGB() : color->SetColorSpaceToDiverging();
}

/// The old reading of the opacity: the same nodes, default midpoints and sharpness.
void ReadOpacityLinearly(vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    node[2] = 0.5;
    node[3] = 0.0;
    opacity->SetNodeValue(i, node);
  }
}

/// The exact mapper's largest difference from the reference (black background, no surfaces).
double ExactMapperDifference(vtkStochasticScene* scene, vtkCamera* camera, int size,
  const std::vector<float>& exact, bool& ok)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetActiveCamera(camera);
  vtkNew<vtkExactTetrahedraMapper> mapper;
  auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(0, mapper));
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  ok = window != nullptr;
  if (!ok)
  {
    return 0.0;
  }
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkImageData> image;
  auto* rgba = mapper->GetLastImage(image)
    ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())
    : nullptr;
  ok = rgba && rgba->GetNumberOfValues() == 4 * size * size;
  double largest = 0.0;
  for (int i = 0; ok && i < 4 * size * size; ++i)
  {
    largest = std::max(largest, double(std::abs(rgba->GetValue(i) - exact[i])));
  }
  return largest;
}

/// The covered-pixel bias of the stochastic mapper (worst |bias| / limit).
double StochasticBiasRatio(vtkStochasticScene* scene, vtkCamera* camera, int size,
  int repetitions, int estimator, const std::vector<float>& exact, bool& ok)
{
  const double background[3] = { 0.0, 0.0, 0.0 };
  spt::test::StochasticRun a(scene, camera, size, background, 0, 2014, repetitions);
  spt::test::StochasticRun b(scene, camera, size, background, 0, 7, repetitions);
  if (estimator >= 0)
  {
    a.Mapper->SetEstimator(estimator);
    b.Mapper->SetEstimator(estimator);
  }
  ok = a.Render(repetitions) && b.Render(repetitions);
  if (!ok)
  {
    return 0.0;
  }
  const std::vector<unsigned char> mask(std::size_t(size) * size, 1);
  const std::vector<unsigned char> covered = spt::test::CoveredPixels(exact.data(), mask);
  const spt::test::CoveredBias bias =
    spt::test::MeasureCoveredBias(a.Image, b.Image, exact.data(), covered, size);
  spt::test::PrintRegion("covered bias, all", bias.Whole);
  spt::test::PrintRegion("covered bias, worst tile", bias.Worst);
  return std::max(bias.Whole.Ratio(), bias.Worst.Ratio());
}
}

int TestStochasticColorMaps(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "ERROR: usage: TestStochasticColorMaps SCENE.json SIZE LR [estimator NAME]\n";
    return EXIT_FAILURE;
  }
  const int size = std::atoi(argv[2]);
  const int repetitions = std::atoi(argv[3]);
  int estimator = -1;
  if (argc >= 6 && std::string(argv[4]) == "estimator")
  {
    estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[5]);
    if (estimator < 0)
    {
      std::cerr << "ERROR: unknown estimator " << argv[5] << "\n";
      return EXIT_FAILURE;
    }
  }
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(argv[1]) || scene->GetNumberOfVolumes() != 1)
  {
    std::cerr << "ERROR: a scene of one volume: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  scene->SetSize(size, size);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  vtkVolumeProperty* property = scene->GetVolumeProperty(0);
  double range[2];
  property->GetRGBTransferFunction()->GetRange(range);
  SetColorMap(property, range[0], range[1]);

  const std::vector<float> exact = spt::test::RenderReference(scene, camera, size);
  if (exact.empty())
  {
    return EXIT_FAILURE;
  }
  int failures = 0;
  bool ok = true;
  const double exactDifference = ExactMapperDifference(scene, camera, size, exact, ok);
  std::printf("exact mapper vs reference: largest difference %.3g (limit 1e-4)\n", exactDifference);
  if (!ok || !(exactDifference < 1e-4))
  {
    std::cerr << "ERROR: the exact mapper differs from the reference\n";
    ++failures;
  }
  const double ratio = StochasticBiasRatio(scene, camera, size, repetitions, estimator, exact, ok);
  std::printf("stochastic mapper: worst covered |bias| / limit %.3f (must be <= 1)\n", ratio);
  if (!ok || !(ratio <= 1.0))
  {
    std::cerr << "ERROR: the stochastic mapper's bias over the covered pixels is above its limit\n";
    ++failures;
  }

  // Negative controls: the mappers read the nodes linearly, the colour alone
  // first (the subtler difference), then the opacity alone; the reference
  // keeps VTK's functions.
  ReadColorLinearly(property, true);
  const double colorDifference = ExactMapperDifference(scene, camera, size, exact, ok);
  const double linearRatio =
    StochasticBiasRatio(scene, camera, size, repetitions, estimator, exact, ok);
  std::printf("negative control, colour read linearly in RGB: exact mapper's largest "
              "difference %.3g (must exceed 1e-4), stochastic mapper's worst |bias| / limit "
              "%.3f (must exceed 1)\n",
    colorDifference, linearRatio);
  if (!ok || !(colorDifference > 1e-4) || !(linearRatio > 1.0))
  {
    std::cerr << "ERROR: the colour read linearly escaped the comparison\n";
    ++failures;
  }
  ReadColorLinearly(property, false);
  ReadOpacityLinearly(property);
  const double opacityDifference = ExactMapperDifference(scene, camera, size, exact, ok);
  std::printf("negative control, opacity read linearly: exact mapper's largest difference "
              "%.3g (must exceed 1e-4)\n",
    opacityDifference);
  if (!ok || !(opacityDifference > 1e-4))
  {
    std::cerr << "ERROR: the opacity read linearly escaped the comparison\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
