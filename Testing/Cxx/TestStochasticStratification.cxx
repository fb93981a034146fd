// Stratification is on, and pays: at the same LR, an estimator with
// stratified numbers has less noise than the same estimator with independent
// ones (vtkStochasticTetrahedraMapper::IsStratified):
//   TestStochasticStratification SCENES_DIR SIZE LR FRACTION SCENE.json...
// For each scene, each pair (plain, stratified) and (coverage,
// stratified-coverage) renders one run at LR (seed 2014); its noise is
// sqrt(MSE(A - exact)) over the pixels the reference covers (its alpha > 0).
// The stratified one's must be at most FRACTION of the independent one's. A
// default that fell back to independent numbers gives a ratio near 1, which
// the slope windows of the convergence tests (they overlap) let pass.
// One run against the exact reference has the same number of degrees of
// freedom as sqrt(MSE(A - B) / 2) of two runs (A - B has twice the variance),
// at half the cost; the bias it adds (the mapper's floor, about 0.0005 RMS
// on these scenes, and the ratio estimator's O(1/LR)) is below the noise
// (0.00075 to 0.04). Measured at 32 x 32, LR 64, on spx, post_small and
// bluntfin: A - exact and B - exact gave ratios within the spread of A - B's
// (spx 0.708 and 0.709 against 0.799; post_small's coverage pair 0.494 and
// 0.699 against 0.526). Two noise estimates of one estimator differ by up to
// about 25 % at this size, hence twelve checks (docs/testing-tiers.md).
// The gain grows with LR (each cell's own existence test's variance falls
// like 1/LR^2, once LR times its probability nears 1): at LR 16 the measured
// ratios were 0.64 to 0.93, too close to 1 on spx; at LR 32 on bluntfin
// (A - B) 0.947 at 32 x 32 and 0.855 at 96 x 96 (0.774 for plain's pair),
// too close to the limit; at LR 64 0.49 to 0.80, so the limit is 0.9.
#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
/// The noise of one run: sqrt(MSE(A - exact)) over covered pixels, R, G, B together.
double CoveredNoise(const std::vector<float>& a, const float* exact)
{
  double sum = 0.0, count = 0.0;
  for (std::size_t p = 0; 4 * p < a.size(); ++p)
  {
    for (int c = 0; exact[4 * p + 3] > 0.0f && c < 3; ++c)
    {
      const double d = a[4 * p + c] - exact[4 * p + c];
      sum += d * d;
      count += 1.0;
    }
  }
  return count > 0.0 ? std::sqrt(sum / count) : 0.0;
}
}

int TestStochasticStratification(int argc, char* argv[])
{
  if (argc < 6)
  {
    std::cerr << "ERROR: usage: TestStochasticStratification SCENES_DIR SIZE LR FRACTION "
                 "SCENE.json...\n";
    return EXIT_FAILURE;
  }
  const std::string directory = argv[1];
  const int size = std::atoi(argv[2]);
  const int repetitions = std::atoi(argv[3]);
  const double fraction = std::atof(argv[4]);
  const int pairs[2][2] = { { vtkStochasticTetrahedraMapper::Plain,
                              vtkStochasticTetrahedraMapper::Stratified },
    { vtkStochasticTetrahedraMapper::Coverage,
      vtkStochasticTetrahedraMapper::StratifiedCoverage } };
  spt::test::Expectations expect;
  std::printf("| scene | independent | stratified | noise, independent | noise, stratified | "
              "ratio (limit %.2f) |\n|---|---|---|---|---|---|\n",
    fraction);
  for (int i = 5; i < argc; ++i)
  {
    vtkNew<vtkStochasticScene> scene;
    if (!scene->ReadFile((directory + "/" + argv[i]).c_str()))
    {
      std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
      return EXIT_FAILURE;
    }
    scene->SetSize(size, size);
    double background[3];
    scene->GetBackground(background);
    vtkNew<vtkCamera> camera;
    scene->ConfigureCamera(camera);
    const std::vector<float> exact = spt::test::RenderReference(scene, camera, size);
    if (exact.empty())
    {
      return EXIT_FAILURE;
    }
    for (const auto& pair : pairs)
    {
      double noise[2];
      for (int k = 0; k < 2; ++k)
      {
        spt::test::StochasticRun a(scene, camera, size, background, 0, 2014, repetitions);
        a.Mapper->SetEstimator(pair[k]);
        if (!a.Render(repetitions))
        {
          return EXIT_FAILURE;
        }
        if (a.Image.size() != exact.size())
        {
          std::cerr << "ERROR: the image and the reference differ in size\n";
          return EXIT_FAILURE;
        }
        noise[k] = CoveredNoise(a.Image, exact.data());
      }
      const double ratio = noise[1] / noise[0];
      std::printf("| %s | %s | %s | %.5f | %.5f | %.3f |\n", argv[i],
        vtkStochasticTetrahedraMapper::GetEstimatorName(pair[0]),
        vtkStochasticTetrahedraMapper::GetEstimatorName(pair[1]), noise[0], noise[1], ratio);
      const std::string what = std::string(argv[i]) + ": " +
        vtkStochasticTetrahedraMapper::GetEstimatorName(pair[1]) + "'s noise at most " +
        std::to_string(fraction) + " of " +
        vtkStochasticTetrahedraMapper::GetEstimatorName(pair[0]) + "'s";
      expect(noise[0] > 0.0 && ratio <= fraction, what.c_str());
    }
  }
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
