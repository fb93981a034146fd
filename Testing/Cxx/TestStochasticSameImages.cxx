// The mapper's images with fixed seeds, against float images the shader made
// before it was optimized (docs/mapper.md, "The fragment stage's cost"): a
// change of what is computed, not only
// of how fast, fails here, while the statistical tests would pass it.
//
// Each case renders a fixed-seed ensemble (LR 16, 48 x 48) through the mapper
// and compares its float RGBA (over what lies behind) with
// Testing/Data/SameImages/NAME.vti. The cases cover every shader variant:
// the default estimator (stratified numbers and the coverage pass), plain,
// coverage alone, Front depths, parallel projection, an opaque surface,
// two volumes, thin cells (the cell-local frame), scalars across the
// quotient/limit switch, a zero-opacity gap (flat S: the inverse's near-end
// rule), and cell scalars.
//
// Tolerance. Reordered float arithmetic changes results in their last bits.
// Almost every pixel then differs by rounding only: below 1e-6 on most
// cases, up to ~6e-5 where the rounding is amplified (the slab 1e-6 of its
// size thin, whose segment length has float's precision over 1e-6, and the
// coverage pass's sums of tau). A pixel moves by a visible step only where
// some fragment's tau* sits within rounding of tau_seg (a particle appears
// or not) or two particles' depths within rounding of each other (the other
// one wins): one such event moves a pixel by up to 1/LR. So per image: at
// most 0.5 % of the pixels (11 of 2304) may differ by more than 1e-4 in any
// channel, and the RMSE over all channels must stay below 1e-3 (a few flips
// of 1/16 give ~5e-4; a change of the model, e.g. a wrong inverse or a lost
// face, moves hundreds of pixels by far more).
//
// "TestStochasticSameImages write DIR SCENES" writes the baselines into DIR.
#include "sptStabilityScenes.h"
#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkStochasticScene.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 48;
constexpr int Repetitions = 16;
constexpr unsigned int Seed = 2014;

/// A scene file's ensemble (composited over what lies behind it).
std::vector<float> SceneImage(const std::string& path, int estimator, int depthMode)
{
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(path.c_str()))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return {};
  }
  scene->SetSize(Size, Size);
  double background[3];
  scene->GetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  spt::test::StochasticRun run(scene, camera, Size, background, depthMode, Seed, Repetitions);
  if (estimator >= 0)
  {
    run.Mapper->SetEstimator(estimator);
  }
  return run.Render(Repetitions) ? run.Image : std::vector<float>();
}

/// A synthetic scene's ensemble, with the given estimator.
std::vector<float> SyntheticImage(const spt::test::StabilityScene& scene, int estimator)
{
  return spt::test::StochasticImage(scene, Repetitions, Seed,
    vtkStochasticTetrahedraMapper::Sampled,
    [estimator](vtkStochasticTetrahedraMapper* mapper) { mapper->SetEstimator(estimator); });
}

/// Slabs 1e-6 ... 1 of the size 1e3 thick (Stability-thin-thick's scene).
spt::test::StabilityScene ThinSlabs(bool cellScalars)
{
  const double size = 1000.0;
  const double thickness[4] = { 1e-6, 1e-4, 1e-2, 1.0 };
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> slabs;
  std::vector<std::array<double, 2>> opacity;
  for (int i = 0; i < 4; ++i)
  {
    const double h = thickness[i] * size;
    const double x0 = -0.5 * size + 0.25 * size * i;
    // A gentle slope inside each slab, so that point scalars interpolate.
    const double value = i / 3.0;
    slabs.push_back(spt::test::Box({ x0, x0 + 0.25 * size, -0.5 * size, 0.5 * size, -h, 0.0 },
      [value, size](double x, double, double) { return value + 0.005 * x / size; }, 2));
    const double a = -std::expm1(-(0.7 + 0.3 * i) / h);
    opacity.push_back({ value - 0.01, a });
    opacity.push_back({ value + 0.01, a });
  }
  auto grid = spt::test::Append(slabs);
  if (cellScalars)
  {
    vtkNew<vtkPointDataToCellData> toCells;
    toCells->SetInputData(grid);
    toCells->Update();
    grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->ShallowCopy(toCells->GetOutput());
    grid->GetPointData()->Initialize();
    grid->GetCellData()->SetActiveScalars("s");
  }
  spt::test::StabilityScene scene;
  scene.Add(grid, spt::test::Property(opacity, spt::test::ColourRamp, 1.0));
  scene.Camera = spt::test::Camera({ 0.3 * size, 0.2 * size, 2.5 * size }, { 0, 0, 0 });
  scene.Size = Size;
  return scene;
}

/// A cube whose scalar changes by d through it, in front of a second volume
/// (so that w* shows), for d on both sides of the limit switch.
spt::test::StabilityScene NearConstant(double d)
{
  spt::test::StabilityScene scene;
  auto property = spt::test::Property({ { 0.0, 0.0 }, { 1.0, 0.9 } }, spt::test::ColourRamp, 0.5);
  auto white =
    spt::test::Property({ { 0.0, 0.6 }, { 1.0, 0.6 } }, { { 0.0, 1.0, 1.0, 1.0 } }, 0.2);
  scene.Add(spt::test::Append({ spt::test::Box({ 0, 1, 0, 1, 0, 1 },
                                  [d](double x, double, double z)
                                  { return 0.5 + d * (z - 0.5) + 0.3 * d * x; },
                                  2),
              spt::test::Box({ 5, 6, 5, 6, 0, 1 }, [](double x, double, double) { return x - 5.0; }) }),
    property);
  scene.Add(spt::test::Box({ 0, 1, 0, 1, 0, 0.5 }, [](double, double, double) { return 0.5; }), white);
  scene.Camera = spt::test::Camera({ 0.8, 0.6, 4.0 }, { 0.5, 0.5, 0.5 }, 20.0);
  scene.Size = Size;
  return scene;
}

/// A transfer function with a zero-opacity gap and steps, over a scalar that
/// rises and falls along the rays: S is flat over the gap, and the inverse
/// must pick the gap's near end in both directions.
spt::test::StabilityScene Gap()
{
  spt::test::StabilityScene scene;
  auto property = spt::test::Property({ { 0.0, 0.7 }, { 0.3, 0.7 }, { 0.3, 0.0 }, { 0.6, 0.0 },
                                        { 0.6, 0.9 }, { 1.0, 0.2 } },
    spt::test::ColourRamp, 0.3);
  scene.Add(spt::test::Box({ 0, 1, 0, 1, 0, 1 },
              [](double x, double y, double z)
              { return std::min(1.0, 4.0 * (x - 0.5) * (x - 0.5) + 0.5 * y * z); },
              4),
    property);
  scene.Camera = spt::test::Camera({ 2.5, 1.8, 3.0 }, { 0.5, 0.5, 0.5 }, 30.0);
  scene.Size = Size;
  return scene;
}

struct Case
{
  const char* Name;
  std::function<std::vector<float>()> Render;
};

bool Write(const std::vector<float>& image, const std::string& path)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(Size, Size, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(Size * Size);
  std::copy(image.begin(), image.end(), rgba->GetPointer(0));
  data->GetPointData()->SetScalars(rgba);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

std::vector<float> Read(const std::string& path)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return {};
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!rgba || rgba->GetNumberOfValues() != 4 * Size * Size)
  {
    return {};
  }
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}
}

int TestStochasticSameImages(int argc, char* argv[])
{
  // [write] BASELINE_DIR SCENES_DIR
  std::vector<std::string> args;
  bool write = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "write")
    {
      write = true;
    }
    else
    {
      args.push_back(arg);
    }
  }
  if (args.size() != 2)
  {
    std::cerr << "ERROR: usage: TestStochasticSameImages [write] BASELINE_DIR SCENES_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string directory = args[0];
  const std::string scenes = args[1];
  using Mapper = vtkStochasticTetrahedraMapper;
  const std::vector<Case> cases = {
    { "spx", [&] { return SceneImage(scenes + "/spx.json", -1, Mapper::Sampled); } },
    { "spx-plain", [&] { return SceneImage(scenes + "/spx.json", Mapper::Plain, Mapper::Sampled); } },
    { "spx-plain-front",
      [&] { return SceneImage(scenes + "/spx.json", Mapper::Plain, Mapper::Front); } },
    { "spx-parallel", [&] { return SceneImage(scenes + "/spx-parallel.json", -1, Mapper::Sampled); } },
    { "bluntfin-coverage",
      [&] { return SceneImage(scenes + "/bluntfin.json", Mapper::Coverage, Mapper::Sampled); } },
    { "bluntfin-surface",
      [&] { return SceneImage(scenes + "/bluntfin-surface.json", -1, Mapper::Sampled); } },
    { "bluntfin-post", [&] { return SceneImage(scenes + "/bluntfin-post.json", -1, Mapper::Sampled); } },
    { "bluntfin-post-plain",
      [&] { return SceneImage(scenes + "/bluntfin-post.json", Mapper::Plain, Mapper::Sampled); } },
    { "thin-slabs", [] { return SyntheticImage(ThinSlabs(false), Mapper::Plain); } },
    { "thin-slabs-cell-scalars", [] { return SyntheticImage(ThinSlabs(true), Mapper::Plain); } },
    { "near-constant-1e-3", [] { return SyntheticImage(NearConstant(1e-3), Mapper::Plain); } },
    { "near-constant-1e-5", [] { return SyntheticImage(NearConstant(1e-5), Mapper::Plain); } },
    { "near-constant-0", [] { return SyntheticImage(NearConstant(0.0), Mapper::Plain); } },
    { "gap", [] { return SyntheticImage(Gap(), Mapper::Plain); } },
    { "gap-stratified-coverage", [] { return SyntheticImage(Gap(), Mapper::StratifiedCoverage); } },
  };
  int failures = 0;
  std::printf("%-26s %12s %12s %8s %8s %8s %8s\n", "case", "max |diff|", "RMSE", "> 1e-4",
    "> 1e-3", "> 1e-2", "> 0.1");
  for (const Case& c : cases)
  {
    const std::vector<float> image = c.Render();
    const std::string path = directory + "/" + c.Name + ".vti";
    if (image.size() != std::size_t(4 * Size * Size))
    {
      std::cerr << "ERROR: " << c.Name << ": no image\n";
      ++failures;
      continue;
    }
    if (write)
    {
      if (!Write(image, path))
      {
        std::cerr << "ERROR: could not write " << path << "\n";
        ++failures;
      }
      continue;
    }
    const std::vector<float> baseline = Read(path);
    if (baseline.empty())
    {
      std::cerr << "ERROR: no baseline " << path << "\n";
      ++failures;
      continue;
    }
    double largest = 0.0, squares = 0.0;
    int moved = 0;
    int histogram[4] = { 0, 0, 0, 0 }; // pixels moved by more than 1e-4, 1e-3, 1e-2, 1e-1
    for (int p = 0; p < Size * Size; ++p)
    {
      double pixel = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        const double d = std::abs(double(image[4 * p + k]) - double(baseline[4 * p + k]));
        pixel = std::max(pixel, d);
        squares += d * d;
      }
      largest = std::max(largest, pixel);
      moved += pixel > 1e-4 ? 1 : 0;
      for (int h = 0; h < 4; ++h)
      {
        histogram[h] += pixel > std::pow(10.0, -4 + h) ? 1 : 0;
      }
      if (std::getenv("SPT_SAME_IMAGES_VERBOSE") && pixel > 1e-4)
      {
        std::printf("  pixel (%d, %d): %.3g\n", p % Size, p / Size, pixel);
      }
    }
    const double rmse = std::sqrt(squares / (4.0 * Size * Size));
    std::printf("%-26s %12.3g %12.3g %8d %8d %8d %8d\n", c.Name, largest, rmse, histogram[0],
      histogram[1], histogram[2], histogram[3]);
    if (!(moved <= Size * Size / 200) || !(rmse < 1e-3))
    {
      std::cerr << "ERROR: " << c.Name << " differs from its baseline (" << moved
                << " pixels by more than 1e-4, RMSE " << rmse << ")\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
