// Where volumes overlap, only sampled particle depths are right (the
// promise of several irregular volumes in one shared depth buffer):
//   TestStochasticOverlap SCENE.json SIZE LR MODES [artifact | partitions N] [estimator NAME]
// MODES: a comma-separated list of sampled, front, middle, back; the estimator
// is the mapper's default unless named.
// Errors are against vtkStochasticReferenceRenderer's exact mixture
// (docs/model.md section 1), in the overlap region: pixels where at least two
// volumes each cover more than 5 % (their own reference alphas); with
// partitions, every pixel the grid covers by more than 5 %.
//
// For each depth mode two runs with independent seeds give the RMSE at LR / 4
// and LR and the bias floor in the overlap region (spt::test::EstimateBias:
// what remains as LR -> infinity). VTK's way is measured next to it: one
// vtkVolume per grid with vtkProjectedTetrahedraMapper, composited per prop
// (its opacity converted to VTK's documented meaning by
// vtkStochasticScene::NewVolume); for partitions, one such volume per
// partition drawn back to front by partition centre, which is what
// vtkMultiBlockUnstructuredGridVolumeMapper (VTK >= 9.3; VTK 9.1 has no such
// class) does. Its error is deterministic: all bias.
//
// Asserted always: Exact's bias, even at its 2-sigma upper bound, is below
// VTK's error in the overlap, and Exact's signed bias in the overlap, as a
// whole and in its worst tile of a 4 x 4 grid, within 0.5/255 + 4 standard
// errors (sptCoveredBias.h: a regression of the shared buffer shifts these
// pixels one way, which the floor's RMS resolves far less well). With "artifact" (the coarse scenes, cheap
// enough for LR = 512): Exact's floor is at most 1/255, and every fixed
// mode's floor is above 2/255 and above three times Exact's upper bound (the
// bias the 2014 paper removes, which does not shrink with LR). On the real,
// finely meshed scenes the fixed modes' bias is below what LR = 64 resolves
// (it grows with the optical depth of single cells); their table rows are
// reported, and Exact's floor there is the convergence tests' job.
#include "sptCoveredBias.h"
#include "sptImageMetrics.h"
#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
/// VTK's way: one vtkVolume with vtkProjectedTetrahedraMapper per grid, in
/// the order given (partitions: sorted back to front first).
std::vector<float> RenderProjectedTetrahedra(vtkStochasticScene* scene, vtkCamera* camera,
  int size, vtkPartitionedDataSet* partitions)
{
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(size, size);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderer> renderer;
  double background[3];
  scene->GetBackground(background);
  renderer->SetBackground(background);
  renderer->SetBackgroundAlpha(0.0);
  renderer->SetActiveCamera(camera);
  window->AddRenderer(renderer);
  scene->AddSurfaceActors(renderer);
  if (!partitions)
  {
    for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
    {
      vtkNew<vtkProjectedTetrahedraMapper> mapper;
      auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(v, mapper));
      renderer->AddVolume(volume);
    }
  }
  else
  {
    // Farthest partition first, by the distance of its bounds' centre.
    std::vector<std::pair<double, unsigned int>> order;
    for (unsigned int p = 0; p < partitions->GetNumberOfPartitions(); ++p)
    {
      double bounds[6], centre[3];
      partitions->GetPartition(p)->GetBounds(bounds);
      for (int i = 0; i < 3; ++i)
      {
        centre[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
      }
      const double* eye = camera->GetPosition();
      const double distance = (centre[0] - eye[0]) * (centre[0] - eye[0]) +
        (centre[1] - eye[1]) * (centre[1] - eye[1]) + (centre[2] - eye[2]) * (centre[2] - eye[2]);
      order.emplace_back(-distance, p);
    }
    std::sort(order.begin(), order.end());
    for (const auto& entry : order)
    {
      vtkNew<vtkProjectedTetrahedraMapper> mapper;
      auto volume = vtkSmartPointer<vtkVolume>::Take(scene->NewVolume(0, mapper));
      mapper->SetInputDataObject(partitions->GetPartition(entry.second));
      renderer->AddVolume(volume);
    }
  }
  // VTK 9.1's projected tetrahedra draw nothing in the first render of a
  // fresh window (seen here, under OSMesa and GLX); the second is the image.
  window->Render();
  window->Render();
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, pixels);
  return std::vector<float>(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * size * size);
}
}

int TestStochasticOverlap(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::cerr << "ERROR: usage: TestStochasticOverlap SCENE.json SIZE LR MODES "
                 "[artifact | partitions N]\n";
    return EXIT_FAILURE;
  }
  const int size = std::atoi(argv[2]);
  const int repetitions = std::atoi(argv[3]);
  std::vector<int> modes;
  for (int mode = 0; mode < 4; ++mode)
  {
    std::string name = vtkStochasticTetrahedraMapper::GetDepthModeName(mode);
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    if (("," + std::string(argv[4]) + ",").find("," + name + ",") != std::string::npos)
    {
      modes.push_back(mode);
    }
  }
  const bool artifact = argc > 5 && std::string(argv[5]) == "artifact";
  const int partitions = argc > 6 && std::string(argv[5]) == "partitions" ? std::atoi(argv[6]) : 1;
  int estimator = -1; // the mapper's default
  for (int i = 5; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "estimator")
    {
      estimator = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[i + 1]);
      if (estimator < 0)
      {
        std::cerr << "ERROR: unknown estimator " << argv[i + 1] << "\n";
        return EXIT_FAILURE;
      }
      std::printf("estimator: %s\n", argv[i + 1]);
    }
  }
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(argv[1]))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  if (modes.empty() || modes[0] != 0 || (partitions > 1) != (scene->GetNumberOfVolumes() == 1))
  {
    std::cerr << "ERROR: modes must start with sampled; several volumes, or one and partitions N\n";
    return EXIT_FAILURE;
  }
  scene->SetSize(size, size);
  double background[3];
  scene->GetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  const std::size_t pixels = std::size_t(size) * size;

  const std::vector<float> exact = spt::test::RenderReference(scene, camera, size);
  if (exact.empty())
  {
    return EXIT_FAILURE;
  }
  // The overlap region, from each volume's own coverage.
  std::vector<int> covering(pixels, 0);
  for (int v = 0; v < scene->GetNumberOfVolumes(); ++v)
  {
    const std::vector<float> alone = spt::test::RenderReference(scene, camera, size, { v });
    for (std::size_t p = 0; p < pixels && !alone.empty(); ++p)
    {
      covering[p] += alone[4 * p + 3] > 0.05f ? 1 : 0;
    }
  }
  std::vector<unsigned char> overlap(pixels, 0);
  std::size_t overlapPixels = 0;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    overlap[p] = covering[p] >= (partitions > 1 ? 1 : 2) ? 1 : 0;
    overlapPixels += overlap[p];
  }
  std::printf("overlap region: %zu of %zu pixels\n", overlapPixels, pixels);
  spt::test::Expectations expect;
  expect(overlapPixels > pixels / 100, "an overlap region of at least 1 % of the image");

  auto overlapError = [&](const std::vector<float>& image) {
    return spt::CompareImages(image.data(), exact.data(), pixels, overlap).ColorRMSE(true);
  };
  auto largest = [](const double values[3]) {
    return std::max(values[0], std::max(values[1], values[2]));
  };
  std::printf("| method | RMSE overlap, LR=%d | RMSE overlap, LR=%d | bias floor, overlap "
              "(largest channel) | RMSE all pixels, LR=%d |\n|---|---|---|---|---|\n",
    repetitions / 4, repetitions, repetitions);

  std::vector<double> floors, uppers;
  for (int mode : modes)
  {
    spt::test::StochasticRun a(scene, camera, size, background, mode, 2014, repetitions, partitions);
    spt::test::StochasticRun b(scene, camera, size, background, mode, 7, repetitions, partitions);
    if (estimator >= 0)
    {
      a.Mapper->SetEstimator(estimator);
      b.Mapper->SetEstimator(estimator);
    }
    if (!a.Render(repetitions / 4))
    {
      return EXIT_FAILURE;
    }
    const double early = overlapError(a.Image);
    if (!a.Render(repetitions) || !b.Render(repetitions))
    {
      return EXIT_FAILURE;
    }
    const spt::test::BiasEstimate bias = spt::test::EstimateBias(a.Image, b.Image, exact.data(), overlap);
    if (mode == 0)
    {
      const spt::test::CoveredBias signedBias =
        spt::test::MeasureCoveredBias(a.Image, b.Image, exact.data(), overlap, size);
      spt::test::PrintRegion("Exact's signed bias, overlap", signedBias.Whole);
      spt::test::PrintRegion("Exact's signed bias, worst tile", signedBias.Worst);
      expect(signedBias.Whole.Ratio() <= 1.0 && signedBias.Worst.Ratio() <= 1.0,
        "Exact's signed bias in the overlap within its limit, as a whole and per tile");
    }
    floors.push_back(largest(bias.Floor));
    uppers.push_back(largest(bias.Upper));
    std::printf("| spt %s | %.5f | %.5f | %.5f (2-sigma upper %.5f) | %.5f |\n",
      vtkStochasticTetrahedraMapper::GetDepthModeName(mode), early, overlapError(a.Image),
      floors.back(), uppers.back(),
      spt::CompareImages(a.Image.data(), exact.data(), pixels).ColorRMSE(false));
  }
  // VTK's way.
  vtkSmartPointer<vtkPartitionedDataSet> split =
    partitions > 1 ? spt::test::SplitInterleaved(scene->GetVolumeGrid(0), partitions) : nullptr;
  const std::vector<float> projected = RenderProjectedTetrahedra(scene, camera, size, split);
  const double projectedError = overlapError(projected);
  std::printf("| vtk-pt, one vtkVolume per %s | %.5f | %.5f | %.5f (deterministic) | %.5f |\n",
    partitions > 1 ? "partition" : "grid", projectedError, projectedError, projectedError,
    spt::CompareImages(projected.data(), exact.data(), pixels).ColorRMSE(false));

  expect(uppers[0] < projectedError, "Exact's bias (2-sigma upper bound) below VTK's error");
  expect(!artifact || floors[0] <= 1.0 / 255.0,
    "Exact's bias floor in the overlap to be at most 1/255");
  for (std::size_t m = 1; m < modes.size() && artifact; ++m)
  {
    const std::string name = vtkStochasticTetrahedraMapper::GetDepthModeName(modes[m]);
    expect(floors[m] > 2.0 / 255.0 && floors[m] > 3.0 * uppers[0],
      (name + "'s bias floor in the overlap above 2/255 and above 3x Exact's upper bound").c_str());
  }
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
