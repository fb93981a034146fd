// Shading and gradient opacity through the stochastic mapper, with every
// estimator, against closed forms (docs/model.md section 8), on slabs whose
// scalar is linear in z, seen from above with a parallel camera (the
// headlight is +z):
// - shaded: every particle has the colour min(1, c (a + d diffuse) + s d^p),
//   so the pixel's colour over its coverage is that colour for every
//   estimator (to float rounding); the analytic-coverage estimators also get
//   the coverage exactly, the others within 5 sigma of the binomial noise;
// - gradient opacity on two slabs of gradient magnitudes 2 and 6: the
//   coverage is 1 - exp(-sigma (m(2) L1 + m(6) L2));
// - what the scene does not need is left out: no SPT_SHADE or
//   SPT_GRADIENT_OPACITY define without them, each only with its own feature,
//   and no GPU memory or cell upload for them (cell normals come from the
//   cells' texels);
//   a shaded scene with the identity coefficients (ambient 1, the rest 0)
//   draws the unshaded image (to float rounding);
// - stability: zero gradients (no normal: c (ambient + diffuse)) and huge
//   ones (1e30 per unit length: the normal is still found), with cell and
//   with point normals;
// - a renderer with a second light: one warning;
// - PointNormals on the linear slab: the same colour with every estimator
//   (every vertex gradient is the cells'), no warning.
#include "sptMapperView.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkLight.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace
{
using Mapper = vtkStochasticTetrahedraMapper;
spt::test::Expectations Expect;
constexpr int Size = 16;

/// Hexahedra stacked in z over [0,1]^2 (layer boundaries z), scalar field(z).
vtkSmartPointer<vtkUnstructuredGrid> Layers(
  const std::vector<double>& z, const std::function<double(double)>& field)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (double zk : z)
  {
    const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (const auto& c : corners)
    {
      points->InsertNextPoint(c[0], c[1], zk);
      s->InsertNextValue(field(zk));
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  for (vtkIdType k = 0; k + 1 < static_cast<vtkIdType>(z.size()); ++k)
  {
    const vtkIdType hexahedron[8] = { 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3, 4 * k + 4,
      4 * k + 5, 4 * k + 6, 4 * k + 7 };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  }
  grid->GetPointData()->SetScalars(s);
  return grid;
}

struct View
{
  vtkSmartPointer<Mapper> Stochastic = vtkSmartPointer<Mapper>::Take(Mapper::New());
  vtkSmartPointer<vtkRenderWindow> Window = spt::test::NewRenderWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  View(vtkUnstructuredGrid* grid, double a, double u, const double rgb[3], double s1)
  {
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, a);
    opacity->AddPoint(s1, a);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, rgb[0], rgb[1], rgb[2]);
    color->AddRGBPoint(s1, rgb[0], rgb[1], rgb[2]);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetColor(color);
    this->Property->SetScalarOpacityUnitDistance(u);
    this->Stochastic->SetInputData(grid);
    this->Volume->SetMapper(this->Stochastic);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.5, 0.5, 10.0);
    camera->SetFocalPoint(0.5, 0.5, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5);
    camera->SetClippingRange(1.0, 20.0);
    this->Window->SetSize(Size, Size);
    this->Window->AddRenderer(this->Renderer);
  }

  std::vector<float> Render(int estimator, int repetitions)
  {
    this->Stochastic->SetEstimator(estimator);
    this->Stochastic->SetRepetitionCount(repetitions);
    this->Stochastic->SetSeed(3);
    this->Window->Render();
    return spt::test::EnsembleOf(this->Stochastic);
  }

  bool Has(const char* define)
  {
    auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(this->Stochastic);
    return gl && gl->GetShaderDefines().find(define) != std::string::npos;
  }
};

/**
 * Checks the ensemble mean against colour rgb over coverage alpha: the
 * colour per covered pixel to 2e-5 (every particle has that colour), the mean
 * coverage to 2e-5 for the analytic-coverage estimators, else to 5 sigma of
 * the mean of Size^2 binomial pixels.
 */
void Check(const std::vector<float>& mean, const double rgb[3], double alpha, int estimator,
  int repetitions, const std::string& what, double exactTolerance = 2e-5)
{
  if (mean.size() != 4u * Size * Size)
  {
    Expect(false, (what + ": an ensemble").c_str());
    return;
  }
  double worstColor = 0.0, coverage = 0.0;
  int covered = 0;
  for (int p = 0; p < Size * Size; ++p)
  {
    const float* pixel = &mean[4 * p];
    coverage += pixel[3];
    if (pixel[3] > 0.0f)
    {
      ++covered;
      for (int c = 0; c < 3; ++c)
      {
        worstColor = std::max(worstColor, std::abs(pixel[c] / pixel[3] - rgb[c]));
      }
    }
  }
  coverage /= Size * Size;
  const bool analytic = Mapper::UsesAnalyticCoverage(estimator);
  const double sigma = std::sqrt(alpha * (1.0 - alpha) / (repetitions * Size * Size));
  const double coverageTolerance = analytic ? exactTolerance : 5.0 * sigma;
  std::cout << what << " " << Mapper::GetEstimatorName(estimator) << ": colour error "
            << worstColor << ", coverage " << coverage << " (exact " << alpha << ", tolerance "
            << coverageTolerance << ")\n";
  Expect(covered > Size * Size / 2, (what + ": pixels covered").c_str());
  Expect(worstColor <= 2e-5, (what + ": the shaded colour").c_str());
  Expect(std::abs(coverage - alpha) <= coverageTolerance, (what + ": the coverage").c_str());
}
}

int TestStochasticShading(int, char*[])
{
  const double a = 0.4, u = 0.5, rgb[3] = { 0.2, 0.5, 0.9 };
  const int repetitions = 16;
  // Shaded slab, s = 2 z: d = 1. And tilted by a transform: rotated 40 degrees
  // about x, seen from the same camera, the normal makes d = cos 40.
  {
    auto grid = Layers({ 0.0, 1.0 }, [](double z) { return 2.0 * z; });
    View view(grid, a, u, rgb, 3.0);
    view.Render(Mapper::StratifiedCoverage, 1);
    Expect(!view.Has("SPT_SHADE") && !view.Has("SPT_GRADIENT_OPACITY"),
      "no shading define in an unshaded scene");
    const std::vector<float> unshaded = view.Render(Mapper::StratifiedCoverage, 4);
    auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(view.Stochastic);
    const vtkIdType bytes = gl ? gl->GetGPUMemoryInBytes() : -1;
    const vtkIdType cellUploads = gl ? gl->GetNumberOfCellUploads() : -1;
    // Identity coefficients: the shaded program draws the same image.
    view.Property->ShadeOn();
    view.Property->SetAmbient(1.0);
    view.Property->SetDiffuse(0.0);
    view.Property->SetSpecular(0.0);
    const std::vector<float> identity = view.Render(Mapper::StratifiedCoverage, 4);
    // Cell normals come from the cells' texels already on the GPU: no
    // normal or gradient buffer, no new upload of the cells.
    std::cout << "GPU bytes unshaded " << bytes << ", shaded "
              << (gl ? gl->GetGPUMemoryInBytes() : -1) << "\n";
    Expect(gl && gl->GetGPUMemoryInBytes() == bytes, "no GPU memory for shading");
    Expect(gl && gl->GetNumberOfCellUploads() == cellUploads, "no cell upload for shading");
    Expect(view.Has("SPT_SHADE") && !view.Has("SPT_GRADIENT_OPACITY"), "SPT_SHADE alone");
    double identityDifference = identity.size() == unshaded.size() && !identity.empty() ? 0.0 : 1.0;
    for (std::size_t i = 0; i < identity.size() && i < unshaded.size(); ++i)
    {
      identityDifference = std::max(identityDifference, double(std::abs(identity[i] - unshaded[i])));
    }
    std::cout << "identity shading: largest difference " << identityDifference << "\n";
    Expect(identityDifference <= 1e-6, "identity shading: the unshaded image to float rounding");

    view.Property->SetAmbient(0.15);
    view.Property->SetDiffuse(0.55);
    view.Property->SetSpecular(0.3);
    view.Property->SetSpecularPower(7.0);
    const double alpha = 1.0 - std::pow(1.0 - a, 1.0 / u);
    for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
    {
      double shaded[3];
      for (int c = 0; c < 3; ++c)
      {
        shaded[c] = std::min(1.0, rgb[c] * 0.7 + 0.3);
      }
      Check(view.Render(e, repetitions), shaded, alpha, e, repetitions, "facing slab");
    }
    // Lights other than the one headlight: one warning, not one per frame.
    vtkNew<vtkCallbackCommand> counter;
    int warnings = 0;
    counter->SetClientData(&warnings);
    counter->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
    view.Stochastic->AddObserver(vtkCommand::WarningEvent, counter);
    view.Render(Mapper::StratifiedCoverage, 1);
    Expect(warnings == 0, "no warning under the default headlight");
    vtkNew<vtkLight> second;
    second->SetLightTypeToSceneLight();
    view.Renderer->AddLight(second);
    view.Render(Mapper::StratifiedCoverage, 1);
    view.Render(Mapper::StratifiedCoverage, 2);
    std::cout << "warnings with a second light: " << warnings << "\n";
    Expect(warnings == 1, "one warning for a second light");
    view.Renderer->RemoveLight(second);
    // Point normals on a linear field: every vertex gradient is the cells'
    // one, so every estimator draws the same facing colour, without a warning.
    view.Stochastic->PointNormalsOn();
    double facing[3];
    for (int c = 0; c < 3; ++c)
    {
      facing[c] = std::min(1.0, rgb[c] * 0.7 + 0.3);
    }
    for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
    {
      Check(view.Render(e, repetitions), facing, alpha, e, repetitions, "point normals");
    }
    std::cout << "warnings with point normals: " << warnings << "\n";
    Expect(warnings == 1 && view.Has("SPT_POINT_NORMALS"), "point normals: drawn, no warning");
    view.Stochastic->PointNormalsOff();

    // The clamp: coefficients over 1, the blue channel saturates.
    view.Property->SetAmbient(0.5);
    view.Property->SetDiffuse(0.6);
    view.Property->SetSpecular(0.4);
    const double clamped[3] = { 0.2 * 1.1 + 0.4, 0.5 * 1.1 + 0.4, 1.0 };
    for (int e : { int(Mapper::Plain), int(Mapper::TrackLength) })
    {
      Check(view.Render(e, repetitions), clamped, alpha, e, repetitions, "clamped slab");
    }
  }
  {
    // Tilted gradient: s = 2 z in a slab rotated 40 degrees about x by the
    // volume's matrix (world gradient tilted): d = cos 40. The slab is thin
    // enough and wide enough that the central pixels cross it fully, on
    // 1 / cos 40 of its thickness.
    auto grid = Layers({ 0.0, 0.25 }, [](double z) { return 2.0 * z; });
    View view(grid, a, u, rgb, 1.0);
    view.Volume->SetOrigin(0.5, 0.5, 0.125);
    view.Volume->RotateX(40.0);
    view.Property->ShadeOn();
    view.Property->SetAmbient(0.15);
    view.Property->SetDiffuse(0.55);
    view.Property->SetSpecular(0.3);
    view.Property->SetSpecularPower(7.0);
    const double d = std::cos(40.0 * vtkMath::Pi() / 180.0);
    double shaded[3];
    for (int c = 0; c < 3; ++c)
    {
      shaded[c] = rgb[c] * (0.15 + 0.55 * d) + 0.3 * std::pow(d, 7.0);
    }
    const std::vector<float> mean = view.Render(Mapper::TrackLength, repetitions);
    double worst = 0.0;
    for (int p = 0; p < Size * Size && mean.size() == 4u * Size * Size; ++p)
    {
      if (mean[4 * p + 3] > 0.0f)
      {
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(mean[4 * p + c] / mean[4 * p + 3] - shaded[c]));
        }
      }
    }
    std::cout << "tilted slab: colour error " << worst << "\n";
    Expect(!mean.empty() && worst <= 2e-5, "the tilted slab's shaded colour");
  }
  {
    // Stability: a constant scalar has no gradient (c (ambient + diffuse));
    // a huge one (1e30 per unit) still has its normal (d = 1), and a
    // gradient-opacity function evaluated there takes its last node.
    // (A constant scalar takes the tables' constant-scalar limit, whose
    // optical depth is good to about 1e-4 relative: docs/model.md section 5.)
    const struct
    {
      double Slope;
      double Factor; // of c, with no specular term for the constant field
      double Offset;
      const char* What;
      double Tolerance;
    } cases[] = { { 0.0, 0.7, 0.0, "zero gradient", 1e-4 },
      { 1e30, 0.7, 0.3, "huge gradient", 2e-5 } };
    for (const auto& c : cases)
    {
      const double slope = c.Slope;
      auto grid = Layers({ 0.0, 1.0 }, [slope](double z) { return 1.0 + slope * z; });
      View view(grid, a, u, rgb, 1.0 + std::max(slope, 1.0));
      view.Property->ShadeOn();
      view.Property->SetAmbient(0.2);
      view.Property->SetDiffuse(0.5);
      view.Property->SetSpecular(0.3);
      vtkNew<vtkPiecewiseFunction> gradientOpacity;
      gradientOpacity->AddPoint(0.0, 1.0);
      gradientOpacity->AddPoint(10.0, 1.0);
      view.Property->SetGradientOpacity(gradientOpacity);
      double shaded[3];
      for (int k = 0; k < 3; ++k)
      {
        shaded[k] = rgb[k] * c.Factor + c.Offset;
      }
      const double alpha = 1.0 - std::pow(1.0 - a, 1.0 / u);
      for (int normals = 0; normals < 2; ++normals) // cell, then point normals
      {
        view.Stochastic->SetPointNormals(normals);
        const std::string what = std::string(c.What) + (normals ? ", point normals" : "");
        for (int e : { int(Mapper::Plain), int(Mapper::TrackLength) })
        {
          Check(view.Render(e, repetitions), shaded, alpha, e, repetitions, what,
            c.Tolerance);
        }
      }
    }
  }
  {
    // Gradient opacity: |g| = 2 on [0, 0.5], 6 on [0.5, 1].
    auto grid = Layers(
      { 0.0, 0.5, 1.0 }, [](double z) { return z <= 0.5 ? 2.0 * z : 1.0 + 6.0 * (z - 0.5); });
    View view(grid, 0.5, 0.25, rgb, 4.0);
    vtkNew<vtkPiecewiseFunction> gradientOpacity;
    gradientOpacity->AddPoint(0.0, 1.0);
    gradientOpacity->AddPoint(4.0, 0.6); // m(2) = 0.8
    gradientOpacity->AddPoint(8.0, 0.0); // m(6) = 0.3
    view.Property->SetGradientOpacity(gradientOpacity);
    const double sigma = -std::log(0.5) / 0.25;
    const double alpha = 1.0 - std::exp(-sigma * (0.8 * 0.5 + 0.3 * 0.5));
    for (int e = 0; e < Mapper::NumberOfEstimators; ++e)
    {
      Check(view.Render(e, repetitions), rgb, alpha, e, repetitions, "gradient opacity");
    }
    Expect(view.Has("SPT_GRADIENT_OPACITY") && !view.Has("SPT_SHADE"),
      "SPT_GRADIENT_OPACITY alone");
    view.Property->DisableGradientOpacityOn();
    Check(view.Render(Mapper::StratifiedCoverage, 4), rgb, 1.0 - std::exp(-sigma),
      Mapper::StratifiedCoverage, 4, "gradient opacity disabled");
    Expect(!view.Has("SPT_GRADIENT_OPACITY"), "no SPT_GRADIENT_OPACITY once disabled");
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
