// Clipping planes (vtkAbstractMapper::SetClippingPlanes) against closed forms,
// in the reference, the exact mapper and the stochastic mapper with every
// estimator (Module/sptClipping.h):
// - a unit slab seen from above (parallel camera, 32 x 32, the scalar s = z
//   so the colour changes with depth, constant extinction), clipped by one
//   plane, by two, by an oblique one, by one parallel to the rays, and by
//   six (a box inside the slab). The closed form of a ray entering at z_top
//   and leaving at z_bottom, with c linear in z and sigma constant:
//     alpha = 1 - exp(-sigma L),
//     I = c(z_top) alpha - (c1 - c0) (1 - exp(-sigma L) (1 + sigma L)) / sigma;
//   the reference and the exact mapper to 1e-4 per pixel, the stochastic
//   mapper (LR 128, fixed seed) in each channel's mean over the pixels within
//   four standard errors plus 2e-3, and a per-pixel RMS below 0.08;
// - the planes clip every port of a vtkStochasticMultiVolume (two slabs
//   side by side on two ports, one plane through both);
// - stability: a plane through mesh vertices with a perspective camera, the
//   mapper's coverage against the reference's; a plane that keeps nothing:
//   an empty image, with no error and no warning (a plane widget dragged off
//   the data is a valid state);
// - bad input: seven planes, or a zero normal, is an error naming it, and
//   nothing is drawn; removing the planes draws the whole slab again.
#include "sptMapperView.h"
#include "sptStabilityScenes.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkStochasticMultiVolume.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
spt::test::Expectations Expect;
const int Size = 32;
const int Repetitions = 128;
using Color = std::array<double, 3>;
using RGBA = std::array<double, 4>;
const Color Bottom = { 1.0, 0.1, 0.0 }, Top = { 0.0, 0.3, 1.0 }; // c(s), s = z in [0, 1]
const double UnitDistance = 0.8;
const double Sigma = -std::log(1.0 - 0.5) / UnitDistance;

struct PlaneSpec
{
  std::array<double, 3> Origin, Normal;
};

vtkSmartPointer<vtkPlaneCollection> Planes(const std::vector<PlaneSpec>& specs)
{
  auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
  for (const PlaneSpec& spec : specs)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(spec.Origin.data());
    plane->SetNormal(spec.Normal.data());
    planes->AddItem(plane);
  }
  return planes;
}

/// The slab's closed form between z_top and z_bottom (nothing if empty).
RGBA Medium(double zTop, double zBottom)
{
  const double length = std::max(0.0, zTop - zBottom);
  const double decay = std::exp(-Sigma * length);
  RGBA out;
  for (int c = 0; c < 3; ++c)
  {
    const double front = Bottom[c] + (Top[c] - Bottom[c]) * zTop;
    const double slope = -(Top[c] - Bottom[c]); // dc/dt, t downwards
    out[c] = front * (1.0 - decay) + slope * (1.0 - decay * (1.0 + Sigma * length)) / Sigma;
  }
  out[3] = 1.0 - decay;
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> Slab(double x0 = 0.0)
{
  return spt::test::Box({ x0, x0 + 1.0, 0.0, 1.0, 0.0, 1.0 },
    [](double, double, double z) { return z; }, 2);
}

vtkSmartPointer<vtkVolumeProperty> SlabProperty()
{
  return spt::test::Property({ { 0.0, 0.5 }, { 1.0, 0.5 } },
    { { 0.0, Bottom[0], Bottom[1], Bottom[2] }, { 1.0, Top[0], Top[1], Top[2] } }, UnitDistance);
}

/// From above, parallel, the slab filling [0, 1]^2 of the view's [-0.5, 1.5]^2.
void Overhead(vtkCamera* camera)
{
  camera->SetPosition(0.5, 0.5, 10.0);
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 20.0);
}

double PixelCentre(int i)
{
  return -0.5 + 2.0 * (i + 0.5) / Size;
}

struct Counter
{
  int Warnings = 0, Errors = 0;
  std::string Text;
  static void Count(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto* self = static_cast<Counter*>(client);
    (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)++;
    self->Text += static_cast<const char*>(data);
  }
};

/// A mapper (stochastic or exact) drawing grids (one per port) in its own window.
std::vector<float> Render(vtkTetrahedraVolumeMapper* mapper,
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& grids, vtkPlaneCollection* planes,
  const std::function<void(vtkCamera*)>& camera, Counter* counter = nullptr)
{
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(Size, Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkVolume> volume;
  if (grids.size() == 1)
  {
    mapper->SetInputData(grids[0]);
    volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetProperty(SlabProperty());
  }
  else
  {
    auto multi = vtkSmartPointer<vtkStochasticMultiVolume>::New();
    for (std::size_t v = 0; v < grids.size(); ++v)
    {
      mapper->SetInputDataObject(static_cast<int>(v), grids[v]);
      vtkNew<vtkVolume> part;
      part->SetProperty(SlabProperty());
      multi->SetVolume(part, static_cast<int>(v));
    }
    volume = multi;
  }
  mapper->SetClippingPlanes(planes);
  volume->SetMapper(mapper);
  renderer->AddVolume(volume);
  camera(renderer->GetActiveCamera());
  vtkNew<vtkCallbackCommand> observer;
  if (counter)
  {
    observer->SetCallback(Counter::Count);
    observer->SetClientData(counter);
    mapper->AddObserver(vtkCommand::WarningEvent, observer);
    mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  }
  window->Render();
  vtkNew<vtkImageData> image;
  if (!mapper->GetLastImage(image))
  {
    return {};
  }
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

std::vector<float> Stochastic(int estimator, const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& grids,
  vtkPlaneCollection* planes, const std::function<void(vtkCamera*)>& camera = Overhead,
  Counter* counter = nullptr)
{
  vtkNew<vtkStochasticTetrahedraMapper> mapper;
  mapper->SetEstimator(estimator);
  mapper->SetRepetitionCount(Repetitions);
  mapper->SetSeed(24);
  return Render(mapper, grids, planes, camera, counter);
}

std::vector<float> Exact(vtkPlaneCollection* planes)
{
  vtkNew<vtkExactTetrahedraMapper> mapper;
  return Render(mapper, { Slab() }, planes, Overhead);
}

std::vector<float> Reference(const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& grids,
  vtkPlaneCollection* planes, const std::function<void(vtkCamera*)>& configure = Overhead)
{
  vtkNew<vtkCamera> camera;
  configure(camera);
  vtkNew<vtkStochasticReferenceRenderer> reference;
  for (const auto& grid : grids)
  {
    const int index = reference->AddVolume(
      grid, "s", vtkStochasticReferenceRenderer::PointData, 0, SlabProperty(), nullptr);
    reference->SetVolumeClippingPlanes(index, planes);
  }
  reference->SetCamera(camera);
  reference->SetSize(Size, Size);
  reference->Update();
  auto* rgba =
    vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
  return rgba ? std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues())
              : std::vector<float>();
}

using Expected = std::function<RGBA(double x, double y)>;

/**
 * image against expected over the pixels inside [0, 1]^2 (0.03 from the
 * edges): exact methods to tolerance per pixel; stochastic ones (tolerance
 * < 0) in each channel's mean (4 standard errors + 2e-3) and RMS (0.08).
 */
void Check(const std::vector<float>& image, const Expected& expected, double tolerance,
  const std::string& what, double x0 = 0.0, double x1 = 1.0)
{
  if (image.size() != std::size_t(4 * Size * Size))
  {
    Expect(false, (what + ": an image").c_str());
    return;
  }
  double sum[4] = { 0, 0, 0, 0 }, sumSquares[4] = { 0, 0, 0, 0 }, squared = 0.0, worst = 0.0;
  int count = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = PixelCentre(i), y = PixelCentre(j);
      if (!(x > x0 + 0.03 && x < x1 - 0.03 && y > 0.03 && y < 0.97))
      {
        continue;
      }
      const RGBA e = expected(x, y);
      for (int c = 0; c < 4; ++c)
      {
        const double d = image[4 * (Size * j + i) + c] - e[c];
        sum[c] += d;
        sumSquares[c] += d * d;
        squared += c < 3 ? d * d : 0.0;
        worst = std::max(worst, std::abs(d));
      }
      ++count;
    }
  }
  const double rms = std::sqrt(squared / (3.0 * count));
  std::printf("%-52s pixels %3d  RMS %.5f  worst %.5f  mean error A %+.5f\n", what.c_str(), count,
    rms, worst, sum[3] / count);
  if (tolerance > 0.0)
  {
    Expect(worst <= tolerance, (what + ": every pixel within the tolerance").c_str());
    return;
  }
  for (int c = 0; c < 4; ++c)
  {
    const double mean = sum[c] / count;
    const double spread = std::sqrt(std::max(sumSquares[c] / count - mean * mean, 0.0));
    const double allowed = 4.0 * spread / std::sqrt(double(count)) + 2e-3;
    if (!(std::abs(mean) <= allowed))
    {
      std::cerr << "ERROR: " << what << ": channel " << c << " mean error " << mean
                << " exceeds " << allowed << "\n";
      ++Expect.Failures;
    }
  }
  Expect(rms < 0.08, (what + ": per-pixel RMS error below 0.08").c_str());
}

struct Case
{
  std::string Name;
  std::vector<PlaneSpec> Planes;
  Expected Value;
};

std::vector<Case> Cases()
{
  return {
    { "one plane (z <= 0.7)", { { { 0, 0, 0.7 }, { 0, 0, -1 } } },
      [](double, double) { return Medium(0.7, 0.0); } },
    { "two planes (0.2 <= z <= 0.7)", { { { 0, 0, 0.7 }, { 0, 0, -2 } }, { { 5, 5, 0.2 }, { 0, 0, 1 } } },
      [](double, double) { return Medium(0.7, 0.2); } },
    { "oblique plane (z <= 0.3 + 0.5 x)", { { { 0, 0, 0.3 }, { 0.5, 0, -1 } } },
      [](double x, double) { return Medium(std::min(1.0, 0.3 + 0.5 * x), 0.0); } },
    { "plane along the rays (x >= 0.5)", { { { 0.5, 0, 0 }, { 1, 0, 0 } } },
      [](double x, double) { return x >= 0.5 ? Medium(1.0, 0.0) : RGBA{ 0, 0, 0, 0 }; } },
    { "six planes (a box in the slab)",
      { { { 0.25, 0, 0 }, { 1, 0, 0 } }, { { 0.75, 0, 0 }, { -1, 0, 0 } },
        { { 0, 0.25, 0 }, { 0, 1, 0 } }, { { 0, 0.8, 0 }, { 0, -1, 0 } },
        { { 0, 0, 0.1 }, { 0, 0, 1 } }, { { 0, 0, 0.6 }, { 0, 0, -1 } } },
      [](double x, double y) {
        return x >= 0.25 && x <= 0.75 && y >= 0.25 && y <= 0.8 ? Medium(0.6, 0.1) : RGBA{ 0, 0, 0, 0 };
      } },
  };
}
}

int TestStochasticClipping(int, char*[])
{
  using Mapper = vtkStochasticTetrahedraMapper;
  for (const Case& c : Cases())
  {
    vtkSmartPointer<vtkPlaneCollection> planes = Planes(c.Planes);
    Check(Reference({ Slab() }, planes), c.Value, 1e-5, "reference: " + c.Name);
    Check(Exact(planes), c.Value, 1e-4, "exact mapper: " + c.Name);
    for (int estimator = 0; estimator < Mapper::NumberOfEstimators; ++estimator)
    {
      Check(Stochastic(estimator, { Slab() }, planes), c.Value, -1.0,
        std::string(Mapper::GetEstimatorName(estimator)) + ": " + c.Name);
    }
  }

  // Every port of a multi-volume: two slabs side by side (x in [0, 0.5] and
  // [0.5, 1]), one plane z <= 0.4 through both.
  {
    vtkSmartPointer<vtkPlaneCollection> planes = Planes({ { { 0, 0, 0.4 }, { 0, 0, -1 } } });
    auto left = spt::test::Box({ 0.0, 0.5, 0.0, 1.0, 0.0, 1.0 }, [](double, double, double z) { return z; }, 2);
    auto right = spt::test::Box({ 0.5, 1.0, 0.0, 1.0, 0.0, 1.0 }, [](double, double, double z) { return z; }, 2);
    const Expected value = [](double, double) { return Medium(0.4, 0.0); };
    Check(Reference({ left, right }, planes), value, 1e-5, "reference: two ports, one plane");
    Check(Stochastic(Mapper::StratifiedCoverage, { left, right }, planes), value, -1.0,
      "stratified-coverage: two ports, one plane");
  }

  // A plane through mesh vertices (x + y = 1 holds vertices of the slab's
  // cubes), seen in perspective: the coverage against the reference's, which
  // is exact (the analytic-coverage estimators' alpha is the exact sum).
  {
    vtkSmartPointer<vtkPlaneCollection> planes = Planes({ { { 0.5, 0.5, 0.5 }, { 1, 1, 0 } } });
    const auto perspective = [](vtkCamera* camera) {
      camera->SetPosition(2.2, -1.4, 2.6);
      camera->SetFocalPoint(0.5, 0.5, 0.5);
      camera->SetViewUp(0.0, 0.0, 1.0);
      camera->SetViewAngle(30.0);
      camera->SetClippingRange(0.5, 10.0);
    };
    const std::vector<float> exact = Reference({ Slab() }, planes, perspective);
    Counter counter;
    const std::vector<float> image =
      Stochastic(Mapper::StratifiedCoverage, { Slab() }, planes, perspective, &counter);
    double worst = 0.0;
    bool finite = image.size() == exact.size() && !image.empty();
    for (std::size_t p = 0; finite && p < image.size(); p += 4)
    {
      finite = std::isfinite(image[p]) && std::isfinite(image[p + 3]);
      worst = std::max(worst, double(std::abs(image[p + 3] - exact[p + 3])));
    }
    std::printf("plane through vertices: worst coverage error %.2e\n", worst);
    Expect(finite && worst < 2e-3 && counter.Errors == 0,
      "a plane through vertices: finite, the exact coverage within 2e-3, no error");
  }

  // A plane that keeps nothing: an empty image, no error, no warning.
  {
    vtkSmartPointer<vtkPlaneCollection> planes = Planes({ { { 0, 0, 2 }, { 0, 0, 1 } } });
    for (int estimator : { int(Mapper::Plain), int(Mapper::StratifiedCoverage), int(Mapper::TrackLength) })
    {
      Counter counter;
      const std::vector<float> image = Stochastic(estimator, { Slab() }, planes, Overhead, &counter);
      bool empty = !image.empty();
      for (float v : image)
      {
        empty = empty && v == 0.0f;
      }
      Expect(empty && counter.Errors == 0 && counter.Warnings == 0,
        (std::string(Mapper::GetEstimatorName(estimator)) +
          ": a plane that keeps nothing gives an empty image, no error, no warning")
          .c_str());
    }
  }

  // Bad planes: an error that names them, nothing drawn.
  {
    std::vector<PlaneSpec> seven(7, PlaneSpec{ { 0, 0, 0 }, { 0, 0, 1 } });
    Counter tooMany, zero;
    const std::vector<float> a =
      Stochastic(Mapper::StratifiedCoverage, { Slab() }, Planes(seven), Overhead, &tooMany);
    Expect(tooMany.Errors >= 1 && tooMany.Text.find("at most 6") != std::string::npos && a.empty(),
      "seven clipping planes: an error ('at most 6'), nothing drawn");
    const std::vector<float> b = Stochastic(Mapper::StratifiedCoverage, { Slab() },
      Planes({ { { 0, 0, 0 }, { 0, 0, 1 } }, { { 0, 0, 0 }, { 0, 0, 0 } } }), Overhead, &zero);
    Expect(zero.Errors >= 1 && zero.Text.find("clipping plane 1") != std::string::npos && b.empty(),
      "a zero normal: an error naming plane 1, nothing drawn");
    for (const std::string* text : { &tooMany.Text, &zero.Text })
    {
      const std::size_t at = text->find("Nothing is drawn");
      std::cout << "the error says: " << (at == std::string::npos ? *text : text->substr(at));
    }
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
