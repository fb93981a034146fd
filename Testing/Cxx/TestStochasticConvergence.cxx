// The mapper converges to the exact reference (issue: "Correctness, measured
// against the reference renderer"), with a fixed seed:
//   TestStochasticConvergence SCENE.json SIZE MAX_LR [depth-modes | partitions N]
// - RMSE(LR) of the ensemble mean against vtkStochasticReferenceRenderer, for
//   LR = 4, 8, ..., MAX_LR (progressive refinement gives the nested snapshots);
// - the estimator is the mapper's default unless "estimator NAME" names one
//   (vtkStochasticTetrahedraMapper::GetEstimatorName);
// - the fitted log-log slope over LR of the noise (sqrt(MSE(A - B) / 2) of
//   two runs A, B with independent seeds, at each LR) must lie in [-0.6, -0.4] for
//   independent numbers (plain, coverage). Stratified numbers (stratified,
//   stratified-coverage) remove the variance of each cell's own existence
//   test, which then falls like 1/LR^2, and leave the part from the cells'
//   interplay, which falls like 1/LR: the RMSE falls faster than 1/sqrt(LR)
//   at first and like it later, so the slope lies in [-1, -0.5]; accepted
//   [-1.1, -0.4], the same margin of 0.1 for the fit's own noise;
// - the bias floor must be at most 1/255 per channel. A bright scene's noise
//   at LR = 1024 is itself above 1/255, so bias and noise are separated: two
//   runs A, B with independent seeds give the noise variance per pixel,
//   sigma^2 / LR = MSE(A - B) / 2, and the bias
//   b^2 = MSE((A + B) / 2 - reference) - sigma^2 / (2 LR), an unbiased
//   estimate (RMSE at LR = MAX_LR is printed too);
// - where the volume is (the reference's alpha > 0): the signed bias of
//   (A + B) / 2 over all covered pixels and in each tile of a 4 x 4 grid must
//   lie within 0.5/255 + 4 standard errors (sptCoveredBias.h; the worst tile
//   is printed), which an RMS over the whole image, background included,
//   would dilute;
// - with "negative-control K", the mapper's extinction alone is scaled by K
//   (its properties' unit distance divided by K once the reference is
//   rendered): the covered-pixel check above must then fail, at MAX_LR only
//   (the slope is not checked); the test passes when it does, and prints
//   the margin (the worst |bias| / limit);
// - with "partitions N", the mapper gets the grid split into N interleaved
//   partitions (cell id modulo N) as one vtkPartitionedDataSet, the
//   sub-domains of a parallel run in no visibility order; the reference keeps
//   the unsplit grid, so the split must converge to the same image;
// - with "depth-modes", Front, Middle and Back give the same image as Exact
//   (one conforming mesh: segments are disjoint, docs/model.md section 4), to
//   RMSE 1e-3 at LR = 16 (the same seed in every mode, so the noise cancels
//   and a mode that ordered or weighted differently shows at any LR);
// - a scene of several volumes goes through one mapper and a
//   vtkStochasticMultiVolume (one shared buffer); the reference renders the
//   mixture of all volumes exactly (docs/model.md section 1).
#include "sptCoveredBias.h"
#include "sptImageMetrics.h"
#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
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
/// Least-squares slope of log y over log LR.
double FitSlope(const std::vector<int>& counts, const std::vector<double>& values)
{
  const double n = double(counts.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < counts.size(); ++i)
  {
    const double x = std::log(double(counts[i])), y = std::log(values[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// The noise (RMS over R, G, B) of one run from two: sqrt(MSE(A - B) / 2) over the mask.
double PairNoise(const std::vector<float>& a, const std::vector<float>& b,
  const std::vector<unsigned char>& mask)
{
  double sum = 0.0, count = 0.0;
  for (std::size_t p = 0; p < mask.size(); ++p)
  {
    for (int c = 0; mask[p] && c < 3; ++c)
    {
      const double d = a[4 * p + c] - b[4 * p + c];
      sum += d * d;
      count += 1.0;
    }
  }
  return std::sqrt(0.5 * sum / std::max(count, 1.0));
}

}

int TestStochasticConvergence(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "ERROR: usage: TestStochasticConvergence SCENE.json SIZE MAX_LR [depth-modes]\n";
    return EXIT_FAILURE;
  }
  const std::string scenePath = argv[1];
  const int size = std::atoi(argv[2]);
  const int maximum = std::atoi(argv[3]);
  bool allModes = false;
  int partitions = 1;
  int estimator = -1; // the mapper's default
  double extinctionScale = 1.0; // "negative-control K": the mapper's extinction x K
  for (int i = 4; i < argc; ++i)
  {
    const std::string option = argv[i];
    if (option == "depth-modes")
    {
      allModes = true;
    }
    else if (option == "partitions" && i + 1 < argc)
    {
      partitions = std::atoi(argv[++i]);
    }
    else if (option == "negative-control" && i + 1 < argc)
    {
      extinctionScale = std::atof(argv[++i]);
      if (!(extinctionScale > 0.0) || extinctionScale == 1.0)
      {
        std::cerr << "ERROR: negative-control needs a factor K > 0 other than 1\n";
        return EXIT_FAILURE;
      }
    }
    else if (option == "estimator" && i + 1 < argc)
    {
      estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[++i]);
      if (estimator < 0)
      {
        std::cerr << "ERROR: unknown estimator " << argv[i] << "\n";
        return EXIT_FAILURE;
      }
    }
    else
    {
      std::cerr << "ERROR: unknown argument " << option << "\n";
      return EXIT_FAILURE;
    }
  }

  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(scenePath.c_str()))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  scene->SetSize(size, size);
  double background[3];
  scene->GetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);

  const std::vector<float> exactImage = spt::test::RenderReference(scene, camera, size);
  if (exactImage.empty())
  {
    return EXIT_FAILURE;
  }
  const float* exact = exactImage.data();

  if (partitions > 1 && scene->GetNumberOfVolumes() != 1)
  {
    std::cerr << "ERROR: partitions split a scene of one volume\n";
    return EXIT_FAILURE;
  }

  const std::size_t pixels = std::size_t(size) * size;
  int failures = 0;
  const bool negativeControl = extinctionScale != 1.0;
  if (negativeControl)
  {
    // The reference is rendered: from here on the properties are the mapper's.
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      vtkVolumeProperty* property = scene->GetVolumeProperty(v);
      for (int component = 0; component < 4; ++component)
      {
        property->SetScalarOpacityUnitDistance(
          component, property->GetScalarOpacityUnitDistance(component) / extinctionScale);
      }
    }
    std::printf("negative control: the mapper's extinction x %g\n", extinctionScale);
  }
  spt::test::StochasticRun a(scene, camera, size, background, 0, 2014, maximum, partitions);
  spt::test::StochasticRun b(scene, camera, size, background, 0, 7, maximum, partitions);
  if (estimator < 0)
  {
    estimator = a.Mapper->GetEstimator();
  }
  a.Mapper->SetEstimator(estimator);
  b.Mapper->SetEstimator(estimator);
  const bool stratified = vtkStochasticTetrahedraMapper::IsStratified(estimator);
  std::printf("estimator: %s\n", vtkStochasticTetrahedraMapper::GetEstimatorName(estimator));

  // Opaque surfaces are rasterized by VTK in float and ray traced by the
  // reference in double: a pixel centre on a surface's edge may fall on
  // different sides. Such pixels measure the surface, not the volume
  // algorithm; they are left out (at most 0.5 % of the image may be).
  std::vector<unsigned char> mask(pixels, 1);
  if (scene->GetNumberOfSurfaces() > 0)
  {
    const std::vector<float> behindImage =
      spt::test::RenderReference(scene, camera, size, spt::test::SurfacesOnly);
    if (behindImage.empty())
    {
      return EXIT_FAILURE;
    }
    const float* exactBehind = behindImage.data();
    std::size_t excluded = 0;
    for (std::size_t p = 0; p < pixels; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (std::abs(a.Behind[4 * p + c] - exactBehind[4 * p + c]) > 2.0 / 255.0)
        {
          mask[p] = 0;
        }
      }
      excluded += mask[p] ? 0 : 1;
    }
    std::printf("surface edge pixels left out: %zu of %zu\n", excluded, pixels);
    if (excluded > pixels / 200)
    {
      std::cerr << "ERROR: the opaque surfaces differ from the reference's on " << excluded
                << " pixels\n";
      ++failures;
    }
  }
  std::vector<int> counts;
  std::vector<spt::ImageError> errors;
  std::vector<double> noises;
  for (int target = negativeControl ? maximum : 4; target <= maximum; target *= 2)
  {
    if (!a.Render(target) || !b.Render(target))
    {
      return EXIT_FAILURE;
    }
    counts.push_back(target);
    errors.push_back(spt::CompareImages(a.Image.data(), exact, pixels, mask));
    noises.push_back(PairNoise(a.Image, b.Image, mask));
    std::printf("LR=%4d RMSE=%.6f noise=%.6f\n", target, errors.back().ColorRMSE(true),
      noises.back());
  }
  // The slope is the noise's, from the two independent runs at each LR: what
  // 1/sqrt(LR) (or faster, stratified) describes. The RMSE also holds the
  // bias, which the floor below bounds; where an estimator's noise comes down
  // to a bias of a few 1e-4 (analytic coverage on notch_stress: 0.0011 in blue,
  // as plain's), the RMSE's slope flattens for that reason alone.
  const std::vector<unsigned char> covered = spt::test::CoveredPixels(exact, mask);
  const spt::test::CoveredBias coveredBias =
    spt::test::MeasureCoveredBias(a.Image, b.Image, exact, covered, size);
  std::printf("covered pixels (reference alpha > 0): %zu of %zu; %d tiles of at least %d\n",
    coveredBias.Covered, pixels, coveredBias.Regions, spt::test::MinimumRegionPixels);
  spt::test::PrintRegion("covered bias, all", coveredBias.Whole);
  spt::test::PrintRegion("covered bias, worst tile", coveredBias.Worst);
  const double coveredRatio = std::max(coveredBias.Whole.Ratio(), coveredBias.Worst.Ratio());
  if (negativeControl)
  {
    std::printf("negative control margin (worst |bias| / limit, must exceed 1): %.3f\n",
      coveredRatio);
    if (!(coveredRatio > 1.0))
    {
      std::cerr << "ERROR: the extinction x " << extinctionScale
                << " escaped the covered-pixel bias check\n";
      return EXIT_FAILURE;
    }
    return EXIT_SUCCESS;
  }
  if (!(coveredRatio <= 1.0))
  {
    std::cerr << "ERROR: bias over the covered pixels above its limit\n";
    ++failures;
  }

  const double slope = FitSlope(counts, noises);
  std::vector<double> rmse;
  for (const spt::ImageError& error : errors)
  {
    rmse.push_back(error.ColorRMSE(true));
  }
  const double steepest = stratified ? -1.1 : -0.6;
  std::printf("slope of log noise over log LR: %.3f (accepted: %.1f .. -0.4); of log RMSE: %.3f\n",
    slope, steepest, FitSlope(counts, rmse));
  // Written so that NaN fails (a NaN pixel makes every error NaN).
  if (!(slope >= steepest && slope <= -0.4))
  {
    std::cerr << "ERROR: the noise does not fall as the estimator's numbers say it must\n";
    ++failures;
  }

  const spt::test::BiasEstimate bias =
    spt::test::EstimateBias(a.Image, b.Image, exact, mask);
  const char* channels = "RGB";
  for (int c = 0; c < 3; ++c)
  {
    std::printf("%c: RMSE at LR=%d %.5f, noise %.5f, bias floor %.5f (2-sigma upper %.5f; "
                "limit %.5f)\n",
      channels[c], maximum, errors.back().Masked[c].RMSE, bias.Noise[c], bias.Floor[c],
      bias.Upper[c], 1.0 / 255.0);
    if (!(bias.Floor[c] <= 1.0 / 255.0))
    {
      std::cerr << "ERROR: bias floor above 1/255 in channel " << channels[c] << "\n";
      ++failures;
    }
  }

  if (allModes)
  {
    const int modeRepetitions = 16;
    spt::test::StochasticRun exactMode(scene, camera, size, background, 0, 99, modeRepetitions);
    exactMode.Mapper->SetEstimator(estimator);
    if (!exactMode.Render(modeRepetitions))
    {
      return EXIT_FAILURE;
    }
    for (int mode = 1; mode < 4; ++mode)
    {
      spt::test::StochasticRun fixed(
        scene, camera, size, background, mode, 99, modeRepetitions);
      fixed.Mapper->SetEstimator(estimator);
      if (!fixed.Render(modeRepetitions))
      {
        return EXIT_FAILURE;
      }
      const double difference =
        spt::CompareImages(fixed.Image.data(), exactMode.Image.data(), pixels, mask).ColorRMSE(true);
      std::printf("%s vs Exact at LR=%d: RMSE %.6f\n",
        vtkStochasticTetrahedraMapper::GetDepthModeName(mode), modeRepetitions, difference);
      if (!(difference <= 1e-3))
      {
        std::cerr << "ERROR: depth mode " << vtkStochasticTetrahedraMapper::GetDepthModeName(mode)
                  << " differs from Exact on a single volume\n";
        ++failures;
      }
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
