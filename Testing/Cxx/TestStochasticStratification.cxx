// Stratification is on, and pays: at the same LR, an estimator with
// stratified numbers has less noise than the same estimator with independent
// ones (vtkStochasticTetrahedraMapper::IsStratified):
//   TestStochasticStratification SCENES_DIR SIZE LR FRACTION SCENE.json...
// For each scene, each pair (plain, stratified) and (coverage,
// stratified-coverage) renders two runs with independent seeds at LR; the
// noise of one run is sqrt(MSE(A - B) / 2) over the pixels the reference
// covers (its alpha > 0). The stratified one's must be at most FRACTION of
// the independent one's. A default that fell back to independent numbers
// gives a ratio near 1 (two noise estimates of the same estimator: their
// ratio's spread is about 5 % at 32 x 32), which the slope windows of the
// convergence tests (they overlap) let pass. The gain grows with LR (each
// cell's own existence test's variance falls like 1/LR^2): at LR 16 the
// measured ratios were 0.64 to 0.93, too close to 1 on spx; at LR 64 (ctest)
// 0.61 to 0.80 on spx and bluntfin, so the limit is 0.9.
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
/// The noise of one run, from two: sqrt(MSE(A - B) / 2) over covered pixels, R, G, B together.
double CoveredNoise(const std::vector<float>& a, const std::vector<float>& b, const float* exact)
{
  double sum = 0.0, count = 0.0;
  for (std::size_t p = 0; 4 * p < a.size(); ++p)
  {
    for (int c = 0; exact[4 * p + 3] > 0.0f && c < 3; ++c)
    {
      const double d = a[4 * p + c] - b[4 * p + c];
      sum += d * d;
      count += 1.0;
    }
  }
  return count > 0.0 ? std::sqrt(0.5 * sum / count) : 0.0;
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
        spt::test::StochasticRun b(scene, camera, size, background, 0, 7, repetitions);
        a.Mapper->SetEstimator(pair[k]);
        b.Mapper->SetEstimator(pair[k]);
        if (!a.Render(repetitions) || !b.Render(repetitions))
        {
          return EXIT_FAILURE;
        }
        noise[k] = CoveredNoise(a.Image, b.Image, exact.data());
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
