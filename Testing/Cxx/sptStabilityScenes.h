/**
 * @file sptStabilityScenes.h
 * @brief Synthetic meshes and a measuring harness for the stability suite
 *        (TestStochasticStability): boxes cut into six tetrahedra with an
 *        analytic scalar, transfer functions given as node lists, and one
 *        call that renders a scene with the mapper (two seeds) and with the
 *        exact reference and says how far apart they are; the exact CPU
 *        mapper's image of the same scene (ExactImage).
 */
#ifndef sptStabilityScenes_h
#define sptStabilityScenes_h

#include "sptStochasticRun.h"
#include "sptTestSupport.h"

#include "vtkAppendFilter.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"
#include "vtkStochasticMultiVolume.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace spt
{
namespace test
{
using ScalarField = std::function<double(double, double, double)>;

/**
 * The box [x0,x1] x [y0,y1] x [z0,z1] cut into n^3 cubes of six tetrahedra
 * each (Kuhn's subdivision along each cube's main diagonal: conforming), with
 * the point array "s" = field(x, y, z). Coordinates are computed in double
 * from the corners, so thin boxes keep their thickness exactly.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> Box(const std::array<double, 6>& b,
  const ScalarField& field, int n = 1)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  auto index = [n](int i, int j, int k) { return static_cast<vtkIdType>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double x = b[0] + (b[1] - b[0]) * i / n, y = b[2] + (b[3] - b[2]) * j / n,
                     z = b[4] + (b[5] - b[4]) * k / n;
        points->InsertNextPoint(x, y, z);
        scalars->InsertNextValue(field(x, y, z));
      }
    }
  }
  static const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& order : axes)
        {
          int c[3] = { i, j, k };
          vtkIdType ids[4];
          ids[0] = index(c[0], c[1], c[2]);
          for (int step = 0; step < 3; ++step)
          {
            ++c[order[step]];
            ids[step + 1] = index(c[0], c[1], c[2]);
          }
          grid->InsertNextCell(VTK_TETRA, 4, ids);
        }
      }
    }
  }
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(scalars);
  grid->GetPointData()->SetActiveScalars("s");
  return grid;
}

/// The grids appended into one (points not merged).
inline vtkSmartPointer<vtkUnstructuredGrid> Append(
  const std::vector<vtkSmartPointer<vtkUnstructuredGrid>>& grids)
{
  vtkNew<vtkAppendFilter> append;
  for (const auto& grid : grids)
  {
    append->AddInputData(grid);
  }
  append->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(append->GetOutput());
  out->GetPointData()->SetActiveScalars("s");
  return out;
}

/// A volume property from (scalar, opacity) and (scalar, r, g, b) nodes.
inline vtkSmartPointer<vtkVolumeProperty> Property(
  const std::vector<std::array<double, 2>>& opacity,
  const std::vector<std::array<double, 4>>& colour, double unitDistance)
{
  vtkNew<vtkPiecewiseFunction> a;
  for (const auto& node : opacity)
  {
    a->AddPoint(node[0], node[1]);
  }
  vtkNew<vtkColorTransferFunction> c;
  for (const auto& node : colour)
  {
    c->AddRGBPoint(node[0], node[1], node[2], node[3]);
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(a);
  property->SetColor(c);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  return property;
}

/// A camera at position looking at focal, y up (or z when looking along y).
inline vtkSmartPointer<vtkCamera> Camera(const std::array<double, 3>& position,
  const std::array<double, 3>& focal, double viewAngle = 30.0)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  const double dx = focal[0] - position[0], dy = focal[1] - position[1],
               dz = focal[2] - position[2];
  const bool alongY = std::abs(dy) > 0.99 * std::sqrt(dx * dx + dy * dy + dz * dz);
  camera->SetViewUp(0.0, alongY ? 0.0 : 1.0, alongY ? 1.0 : 0.0);
  camera->SetViewAngle(viewAngle);
  return camera;
}

/// Several volumes (grid + property each, array "s" as point data) and a camera.
struct StabilityScene
{
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> Grids;
  std::vector<vtkSmartPointer<vtkVolumeProperty>> Properties;
  vtkSmartPointer<vtkCamera> Camera;
  int Size = 48;
  /// The near and far planes; both 0: reset to the volumes' bounds.
  double ClippingRange[2] = { 0.0, 0.0 };
  /// Clipping planes of every volume (vtkAbstractMapper's; none if null).
  vtkSmartPointer<vtkPlaneCollection> ClippingPlanes;
  /// Shaded volumes with point normals (the interpolated vertex gradients).
  bool PointNormals = false;

  void Add(vtkUnstructuredGrid* grid, vtkVolumeProperty* property)
  {
    this->Grids.emplace_back(grid);
    this->Properties.emplace_back(property);
  }
};

/// Sets the scene's clipping range on the camera, or resets it to the bounds.
inline void ApplyClippingRange(const StabilityScene& scene)
{
  if (scene.ClippingRange[1] > 0.0)
  {
    scene.Camera->SetClippingRange(scene.ClippingRange[0], scene.ClippingRange[1]);
    return;
  }
  double bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  for (const auto& grid : scene.Grids)
  {
    double b[6];
    grid->GetBounds(b);
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] = std::min(bounds[2 * i], b[2 * i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], b[2 * i + 1]);
    }
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(scene.Camera);
  renderer->ResetCameraClippingRange(bounds);
}

/// The exact image (float RGBA over black) of the scene.
inline std::vector<float> ReferenceImage(const StabilityScene& scene)
{
  ApplyClippingRange(scene);
  vtkNew<vtkStochasticReferenceRenderer> reference;
  for (std::size_t v = 0; v < scene.Grids.size(); ++v)
  {
    const int index = reference->AddVolume(scene.Grids[v], "s",
      vtkStochasticReferenceRenderer::PointData, 0, scene.Properties[v], nullptr);
    reference->SetVolumeClippingPlanes(index, scene.ClippingPlanes);
    reference->SetVolumePointNormals(index, scene.PointNormals);
  }
  reference->SetCamera(scene.Camera);
  reference->SetSize(scene.Size, scene.Size);
  reference->SetBackground(0.0, 0.0, 0.0);
  reference->Update();
  auto* rgba =
    vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!rgba)
  {
    return {};
  }
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

/// The scene's volumes through mapper (one port each; a multi-volume for
/// several), with the scene's clipping planes and point-normal setting.
inline vtkSmartPointer<vtkVolume> AddSceneVolumes(
  const StabilityScene& scene, vtkTetrahedraVolumeMapper* mapper, vtkRenderer* renderer)
{
  vtkSmartPointer<vtkVolume> volume;
  if (scene.Grids.size() == 1)
  {
    mapper->SetInputData(scene.Grids[0]);
    volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetProperty(scene.Properties[0]);
  }
  else
  {
    auto multi = vtkSmartPointer<vtkStochasticMultiVolume>::New();
    for (std::size_t v = 0; v < scene.Grids.size(); ++v)
    {
      mapper->SetInputDataObject(static_cast<int>(v), scene.Grids[v]);
      vtkNew<vtkVolume> part;
      part->SetProperty(scene.Properties[v]);
      multi->SetVolume(part, static_cast<int>(v));
    }
    volume = multi;
  }
  mapper->SetClippingPlanes(scene.ClippingPlanes);
  mapper->SetPointNormals(scene.PointNormals);
  volume->SetMapper(mapper);
  renderer->AddVolume(volume);
  return volume;
}

/// The mapper's mean image (float RGBA over black) after LR repetitions;
/// configure, if given, sees the mapper before the render, inspect after it.
/// The estimator StochasticImage sets before its configure (-1:
/// stratified-coverage); RunNamedCase's "estimator NAME" sets it.
inline int& EstimatorOverride()
{
  static int estimator = -1;
  return estimator;
}

inline std::vector<float> StochasticImage(const StabilityScene& scene, int repetitions,
  unsigned int seed, int depthMode = vtkStochasticTetrahedraMapper::Sampled,
  const std::function<void(vtkStochasticTetrahedraMapper*)>& configure = nullptr,
  const std::function<void(vtkStochasticTetrahedraMapper*)>& inspect = nullptr)
{
  ApplyClippingRange(scene);
  vtkSmartPointer<vtkRenderWindow> window = NewRenderWindow();
  window->SetSize(scene.Size, scene.Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetActiveCamera(scene.Camera); // a camera given: no reset, its range is kept
  window->AddRenderer(renderer);
  vtkNew<vtkStochasticTetrahedraMapper> mapper;
  mapper->SetRepetitionCount(repetitions);
  mapper->SetMaximumRepetitionCount(repetitions);
  mapper->SetSeed(seed);
  mapper->SetDepthMode(depthMode);
  // Named, never the mapper's default: a change of the default must not change
  // what the tests that name no estimator check.
  mapper->SetEstimator(EstimatorOverride() >= 0 ? EstimatorOverride()
                                                : vtkStochasticTetrahedraMapper::StratifiedCoverage);
  AddSceneVolumes(scene, mapper, renderer);
  if (configure)
  {
    configure(mapper);
  }
  window->Render();
  if (inspect)
  {
    inspect(mapper); // while the context is current
  }
  vtkNew<vtkImageData> mean;
  if (!mapper->GetLastImage(mean))
  {
    return {};
  }
  auto* rgba = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars());
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

/// The exact CPU mapper's image (float RGBA over black) of the scene.
inline std::vector<float> ExactImage(const StabilityScene& scene)
{
  ApplyClippingRange(scene);
  vtkSmartPointer<vtkRenderWindow> window = NewRenderWindow();
  window->SetSize(scene.Size, scene.Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetActiveCamera(scene.Camera);
  window->AddRenderer(renderer);
  vtkNew<vtkExactTetrahedraMapper> mapper;
  AddSceneVolumes(scene, mapper, renderer);
  window->Render();
  vtkNew<vtkImageData> image;
  if (!mapper->GetLastImage(image))
  {
    return {};
  }
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

/// Every value finite and in [0, 1] (what a float buffer holding NaN/inf fails).
inline bool AllFiniteInUnitRange(const std::vector<float>& image)
{
  for (float v : image)
  {
    if (!std::isfinite(v) || v < -1e-6f || v > 1.0f + 1e-5f)
    {
      return false;
    }
  }
  return !image.empty();
}

/// Root mean square difference of two RGBA images over R, G, B.
inline double ColourRMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = double(a[i + c]) - double(b[i + c]);
      sum += d * d;
      ++n;
    }
  }
  return n ? std::sqrt(sum / n) : 1e300;
}

/// Largest alpha of an RGBA image: a scene must show something to test anything.
inline double MaximumAlpha(const std::vector<float>& image)
{
  double maximum = 0.0;
  for (std::size_t i = 3; i < image.size(); i += 4)
  {
    maximum = std::max(maximum, double(image[i]));
  }
  return maximum;
}

/// What a case measured against the reference.
struct Measurement
{
  bool Finite = false;       // both mapper runs: no NaN/inf, values in [0, 1]
  double ReferenceAlpha = 0; // the reference's largest alpha
  double Bias = 1e300;       // largest channel's bias floor (EstimateBias)
  double Upper = 1e300;      // ... and its 2-sigma upper bound
  double Noise = 0;          // largest channel's RMS noise at this LR
  int Outliers = -1;         // pixels off by more than 5 sigma + 2/255 (left out of Bias)
  std::vector<float> Reference, First;
};

/// The scene by the reference and by the mapper with two seeds at LR.
inline Measurement Measure(const StabilityScene& scene, int repetitions)
{
  Measurement m;
  m.Reference = ReferenceImage(scene);
  m.First = StochasticImage(scene, repetitions, 1);
  const std::vector<float> second = StochasticImage(scene, repetitions, 2);
  m.Finite = AllFiniteInUnitRange(m.First) && AllFiniteInUnitRange(second);
  if (m.Reference.empty() || m.First.size() != m.Reference.size() ||
    second.size() != m.Reference.size())
  {
    return m;
  }
  m.ReferenceAlpha = MaximumAlpha(m.Reference);
  if (!m.Finite)
  {
    return m;
  }
  if (std::getenv("SPT_STABILITY_DEBUG")) // where the largest difference is
  {
    double signedAlpha = 0.0, worst = 0.0;
    std::size_t worstPixel = 0;
    for (std::size_t p = 0; p < m.Reference.size() / 4; ++p)
    {
      const double d = 0.5 * (m.First[4 * p + 3] + second[4 * p + 3]) - m.Reference[4 * p + 3];
      signedAlpha += d;
      if (std::abs(d) > worst)
      {
        worst = std::abs(d);
        worstPixel = p;
      }
    }
    std::printf("debug: mean alpha difference %.5f, worst %.4f at pixel (%d, %d): ref %.4f\n",
      signedAlpha / (m.Reference.size() / 4), worst, int(worstPixel % scene.Size),
      int(worstPixel / scene.Size), m.Reference[4 * worstPixel + 3]);
  }
  // Where the volume is: pixels the reference or either run covers (the
  // background, exact in both, would dilute a local defect).
  const std::size_t pixels = m.Reference.size() / 4;
  std::vector<unsigned char> drawn(pixels, 0);
  m.Outliers = 0;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    drawn[p] = m.Reference[4 * p + 3] > 0.0f || m.First[4 * p + 3] > 0.0f || second[4 * p + 3] > 0.0f;
    // A pixel's colour per repetition lies in [0, 1] with mean ~ the
    // reference's, so its variance is at most r (1 - r): the mean of 2 LR
    // repetitions is within 5 sigma of it but for 1 pixel in ~10^6.
    for (int c = 0; c < 3; ++c)
    {
      const double r = m.Reference[4 * p + c];
      const double sigma = std::sqrt(std::max(r * (1.0 - r), 1e-4) / (2.0 * repetitions));
      const double mean = 0.5 * (double(m.First[4 * p + c]) + double(second[4 * p + c]));
      if (std::abs(mean - r) > 5.0 * sigma + 2.0 / 255.0)
      {
        ++m.Outliers; // counted (and asserted) on its own, not in the bias
        drawn[p] = 0;
        break;
      }
    }
  }
  const BiasEstimate estimate = EstimateBias(m.First, second, m.Reference.data(), drawn);
  m.Bias = m.Upper = m.Noise = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    m.Bias = std::max(m.Bias, estimate.Floor[c]);
    m.Upper = std::max(m.Upper, estimate.Upper[c]);
    m.Noise = std::max(m.Noise, estimate.Noise[c]);
  }
  return m;
}

/// A colour ramp over [0, 1]: blue, green, red.
const std::vector<std::array<double, 4>> ColourRamp = { { 0.0, 0.1, 0.2, 1.0 },
  { 0.5, 0.1, 1.0, 0.2 }, { 1.0, 1.0, 0.2, 0.1 } };

/// The table's header row (what CheckMeasurement prints).
inline void PrintMeasurementHeader()
{
  std::printf("| %-48s | %8s | %8s | %8s | %8s | %8s | %s |\n", "case", "bias", "2s upper",
    "noise", "tol", "outliers", "finite");
}

/// Prints a measurement as a row and asserts it: finite, something shown,
/// bias floor (over the pixels the volume covers) below tolerance, and at
/// most allowedOutliers pixels beyond 5 sigma + 2/255 of the reference.
inline void CheckMeasurement(Expectations& expect, const std::string& name, const Measurement& m,
  double tolerance, int allowedOutliers = 0)
{
  std::printf("| %-48s | %8.5f | %8.5f | %8.5f | %8.5f | %8d | %s |\n", name.c_str(),
    std::min(m.Bias, 9.99999), std::min(m.Upper, 9.99999), m.Noise, tolerance, m.Outliers,
    m.Finite ? "yes" : "NO");
  expect(m.Finite, (name + ": a finite float ensemble in [0, 1]").c_str());
  expect(m.ReferenceAlpha > 0.05, (name + ": a reference that shows something").c_str());
  expect(m.Bias <= tolerance, (name + ": bias floor within tolerance").c_str());
  expect(m.Outliers >= 0 && m.Outliers <= allowedOutliers,
    (name + ": no pixel beyond 5 sigma + 2/255 of the reference").c_str());
}

/// A test's main: runs the case argv[1] names, or fails naming the cases there are.
inline int RunNamedCase(int argc, char* argv[], const char* test,
  const std::map<std::string, void (*)()>& cases, const Expectations& expect)
{
  const auto found = argc >= 2 ? cases.find(argv[1]) : cases.end();
  if (found == cases.end())
  {
    std::cerr << "ERROR: usage: " << test << " CASE, CASE one of:";
    for (const auto& entry : cases)
    {
      std::cerr << " " << entry.first;
    }
    std::cerr << "\n";
    return EXIT_FAILURE;
  }
  if (argc >= 4 && std::string(argv[2]) == "estimator")
  {
    EstimatorOverride() = vtkStochasticTetrahedraMapper::GetEstimatorFromName(argv[3]);
    if (EstimatorOverride() < 0)
    {
      std::cerr << "ERROR: unknown estimator " << argv[3] << "\n";
      return EXIT_FAILURE;
    }
    std::printf("estimator (where a case names none): %s\n", argv[3]);
  }
  found->second();
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}
}

#endif
