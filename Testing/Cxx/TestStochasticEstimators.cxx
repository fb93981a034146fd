// The estimators as the mapper runs them (vtkStochasticTetrahedraMapper::
// Estimator; the statistics are in the convergence tests): the setting and its
// names; the coverage pass runs once per ensemble, only for the estimators
// that use it, and progressive refinement keeps it; stratified numbers come
// only with the estimators that ask for them (the shader variant); changing
// the estimator restarts the ensemble; a fixed seed gives the same image; the
// image blended into the window is the image GetLastImage() gives (the
// composite shader and sptEstimator.h agree); and analytic coverage gives the
// reference's alpha after any number of repetitions.
#include "sptMapperView.h"

#include "vtkFloatArray.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkStochasticReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
spt::test::Expectations Expect;
using View = spt::test::MapperView;

/// The largest difference of one channel of two RGBA images (1 if sizes differ).
double LargestDifference(const std::vector<float>& a, const std::vector<float>& b, int channel)
{
  double largest = a.size() == b.size() && !a.empty() ? 0.0 : 1.0;
  for (std::size_t p = channel; p < a.size() && p < b.size(); p += 4)
  {
    largest = std::max(largest, double(std::abs(a[p] - b[p])));
  }
  return largest;
}
}

int TestStochasticEstimators(int argc, char* argv[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "spx.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  using Mapper = vtkStochasticTetrahedraMapper;

  // The setting, VTK style.
  {
    View view(grid, 4); // names its estimator: the default is a fresh mapper's
    auto fresh = vtkSmartPointer<Mapper>::Take(Mapper::New());
    Expect(fresh->GetEstimator() == Mapper::TrackLength, "TrackLength to be the default estimator");
    view.Mapper->SetEstimatorToPlain();
    Expect(view.Mapper->GetEstimator() == Mapper::Plain, "SetEstimatorToPlain");
    view.Mapper->SetEstimator(99);
    Expect(view.Mapper->GetEstimator() == Mapper::NumberOfEstimators - 1, "the estimator clamped");
    view.Mapper->SetEstimatorToStratifiedCoverage();
    for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
    {
      Expect(Mapper::GetEstimatorFromName(Mapper::GetEstimatorName(e)) == e, "names round trip");
    }
    Expect(Mapper::GetEstimatorFromName("nonsense") == -1 && !Mapper::GetEstimatorName(7),
      "unknown names and values to be refused");
    std::ostringstream printed;
    view.Mapper->Print(printed);
    Expect(printed.str().find("Estimator: stratified-coverage") != std::string::npos,
      "PrintSelf to name the estimator");
  }

  // The coverage pass: once per ensemble, kept by progressive refinement,
  // none for the estimators without analytic coverage; the stratified variant
  // only where asked for.
  for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
  {
    View view(grid, 2);
    auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(view.Mapper);
    view.Mapper->SetEstimator(e);
    view.Window->Render();
    view.Window->Render();
    view.Window->Render(); // progressive refinement: 6 repetitions, one ensemble
    const vtkIdType expected = Mapper::UsesAnalyticCoverage(e) ? 1 : 0;
    const std::string name = Mapper::GetEstimatorName(e);
    std::printf("%s: %lld coverage passes after 3 renders, accumulated %d, defines %s\n",
      name.c_str(), static_cast<long long>(gl->GetNumberOfCoveragePasses()),
      view.Mapper->GetAccumulatedRepetitionCount(), gl->GetShaderDefines().c_str());
    Expect(view.Mapper->GetAccumulatedRepetitionCount() == 6, "refinement to accumulate");
    Expect(gl->GetNumberOfCoveragePasses() == expected,
      "one coverage pass per ensemble with analytic coverage, none without");
    // The track-length pass: once per render's batch (of at most 16
    // repetitions), and only for that estimator.
    Expect(gl->GetNumberOfTrackPasses() == (Mapper::UsesTrackLength(e) ? 3 : 0),
      "one track pass per render's batch with track length, none without");
    const bool stratifiedVariant = gl->GetShaderDefines().find("SPT_STRATIFIED") != std::string::npos;
    Expect(stratifiedVariant == Mapper::IsStratified(e),
      "the stratified numbers compiled in only for the stratified estimators");
    view.Renderer->GetActiveCamera()->Azimuth(10.0);
    view.Window->Render();
    Expect(gl->GetNumberOfCoveragePasses() == 2 * expected, "a camera move to redo the coverage");
    // Another estimator is another ensemble.
    view.Mapper->SetEstimator((e + 1) % Mapper::NumberOfEstimators);
    view.Window->Render();
    Expect(view.Mapper->GetAccumulatedRepetitionCount() == 2, "a new estimator to restart");
  }

  // A fixed seed gives the same image, for every estimator.
  for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
  {
    std::vector<float> images[2];
    for (auto& image : images)
    {
      View view(grid, 4, 21);
      view.Mapper->SetEstimator(e);
      view.Window->Render();
      image = spt::test::EnsembleOf(view.Mapper);
    }
    Expect(!images[0].empty() && images[0] == images[1], "the same image for the same seed");
  }

  // What the window shows is GetLastImage() over the black background,
  // for each estimator (8-bit window: 1.5/255 allowed), in the single
  // repetition path (no float sum) and in the accumulating one.
  for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
  {
    for (bool progressive : { false, true })
    {
      View view(grid, progressive ? 4 : 1, 3);
      view.Mapper->SetEstimator(e);
      view.Mapper->SetProgressiveRefinement(progressive);
      view.Window->Render();
      const std::vector<float> ensemble = spt::test::EnsembleOf(view.Mapper);
      vtkNew<vtkFloatArray> shown;
      view.Window->GetRGBAPixelData(0, 0, 63, 63, 0, shown);
      const std::vector<float> window(shown->GetPointer(0), shown->GetPointer(0) + 4 * 64 * 64);
      double largest = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        largest = std::max(largest, LargestDifference(ensemble, window, c));
      }
      std::printf("%s, %s: window vs GetLastImage, largest difference %.4f\n",
        Mapper::GetEstimatorName(e), progressive ? "LR 4, summed" : "LR 1, direct", largest);
      Expect(largest <= 1.5 / 255.0, "the composite to show GetLastImage's image");
    }
  }

  // Analytic coverage: alpha is the reference's after any LR, even LR 1.
  {
    View view(grid, 1, 3);
    view.Window->Render(); // sets the camera's clipping range for the reference too
    vtkNew<vtkStochasticReferenceRenderer> reference;
    reference->AddVolume(grid, "density", vtkStochasticReferenceRenderer::PointData, -1,
      view.Property(), nullptr);
    reference->SetCamera(view.Renderer->GetActiveCamera());
    reference->SetSize(64, 64);
    reference->Update();
    auto* rgba =
      vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
    const std::vector<float> exact(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * 64 * 64);
    for (int e : { Mapper::Coverage, Mapper::StratifiedCoverage, Mapper::TrackLength })
    {
      view.Mapper->SetEstimator(e);
      view.Window->Render();
      const double largest = LargestDifference(spt::test::EnsembleOf(view.Mapper), exact, 3);
      std::printf("%s at LR 1: alpha vs the reference, largest difference %.2e\n",
        Mapper::GetEstimatorName(e), largest);
      Expect(largest <= 1e-4, "analytic coverage to give the reference's alpha at LR 1");
    }
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
