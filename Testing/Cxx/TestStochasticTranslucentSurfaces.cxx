// Translucent actors in the mapper's stochastic buffer, against
// the closed forms of the reference's tests (TestReferenceSurfaces.cxx),
// with every estimator:
// - a plane of opacity 0.4 in the middle of a homogeneous slab;
// - two crossed planes in the slab (both orders along the rays);
// - a closed cube around the slab (two crossings per ray);
// - per-vertex colours through the actor's lookup table times its opacity
//   (the slab transparent: surfaces are drawn with no cell drawn).
// 32 x 32 pixels, parallel camera, LR 256, fixed seed. Over the 256 pixels
// inside the slab each channel's mean must match the closed form within
// four standard errors of that mean (from the pixels' spread; the pixels'
// numbers are independent) plus 2e-3 (float and table rounding); each
// pixel's RMS error must fall below 0.08 (about 3 x the plain estimator's
// noise at LR 256).
// And the API: counts, PrintSelf, the warnings for lighting and for an actor
// also in the renderer, an actor with no polydata (an error, the rest still
// drawn), an invisible actor (not drawn).
#include "sptMapperView.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace
{
spt::test::Expectations Expect;
const int Size = 32;
const int Repetitions = 256;
using Color = std::array<double, 3>;
const Color Red = { 1.0, 0.1, 0.0 }, Blue = { 0.0, 0.3, 1.0 }, Green = { 0.1, 0.9, 0.2 };

vtkSmartPointer<vtkUnstructuredGrid> Slab()
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 2; ++k)
  {
    points->InsertNextPoint(0, 0, k);
    points->InsertNextPoint(1, 0, k);
    points->InsertNextPoint(1, 1, k);
    points->InsertNextPoint(0, 1, k);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const vtkIdType hexahedron[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (int i = 0; i < 8; ++i)
  {
    s->InsertNextValue(0.5);
  }
  grid->GetPointData()->SetScalars(s);
  return grid;
}

/// An unlit actor of one colour and opacity showing surface.
vtkSmartPointer<vtkActor> Surface(vtkPolyData* surface, const Color& c, double opacity)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(c[0], c[1], c[2]);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->LightingOff();
  return actor;
}

/// The plane z = z0 + slope (x - 0.5) over [-1, 2]^2.
vtkSmartPointer<vtkPolyData> Plane(double z0, double slope = 0.0)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, z0 - 1.5 * slope);
  plane->SetPoint1(2.0, -1.0, z0 + 1.5 * slope);
  plane->SetPoint2(-1.0, 2.0, z0 - 1.5 * slope);
  plane->Update();
  return plane->GetOutput();
}

struct Layer
{
  double Alpha;
  Color C;
};

/// Front-to-back compositing of layers: premultiplied RGB and coverage.
std::array<double, 4> Composite(const std::vector<Layer>& layers)
{
  std::array<double, 4> out = { 0, 0, 0, 0 };
  double t = 1.0;
  for (const Layer& layer : layers)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c] += t * layer.Alpha * layer.C[c];
    }
    t *= 1.0 - layer.Alpha;
  }
  out[3] = 1.0 - t;
  return out;
}

/// The slab's medium over a length: opacity 0.5 per unit 0.8, red.
Layer Medium(double length)
{
  return { 1.0 - std::pow(1.0 - 0.5, length / 0.8), Red };
}

/// The slab seen from above with the actors in the mapper's buffer.
struct SurfaceView
{
  vtkSmartPointer<vtkStochasticTetrahedraMapper> Mapper =
    vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(vtkStochasticTetrahedraMapper::New());
  vtkSmartPointer<vtkRenderWindow> Window = spt::test::NewRenderWindow();
  vtkNew<vtkRenderer> Renderer;

  SurfaceView(int estimator, const std::vector<vtkSmartPointer<vtkActor>>& actors)
  {
    this->Mapper->SetInputData(Slab());
    this->Mapper->SetEstimator(estimator);
    this->Mapper->SetRepetitionCount(Repetitions);
    this->Mapper->SetSeed(16);
    for (const auto& actor : actors)
    {
      this->Mapper->AddTranslucentActor(actor);
    }
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.5);
    opacity->AddPoint(1.0, 0.5);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, Red[0], Red[1], Red[2]);
    color->AddRGBPoint(1.0, Red[0], Red[1], Red[2]);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(this->Mapper);
    volume->GetProperty()->SetScalarOpacity(opacity);
    volume->GetProperty()->SetColor(color);
    volume->GetProperty()->SetScalarOpacityUnitDistance(0.8);
    this->Renderer->AddVolume(volume);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.5, 0.5, 10.0);
    camera->SetFocalPoint(0.5, 0.5, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1.0);
    camera->SetClippingRange(1.0, 20.0);
    this->Window->SetSize(Size, Size);
    this->Window->AddRenderer(this->Renderer);
  }

  std::vector<float> Render()
  {
    this->Window->Render();
    return spt::test::EnsembleOf(this->Mapper);
  }
};

double PixelCentre(int i)
{
  return -0.5 + 2.0 * (i + 0.5) / Size;
}

/**
 * Compares image with expected(x) over the pixels inside the slab (0.03
 * from its edges) for which expected gives a value (side selects a subset).
 */
template <typename Expected>
void Check(const std::vector<float>& image, Expected expected, const std::string& what)
{
  if (image.size() != std::size_t(4 * Size * Size))
  {
    Expect(false, (what + ": an ensemble image").c_str());
    return;
  }
  double sum[4] = { 0, 0, 0, 0 }, sumSquares[4] = { 0, 0, 0, 0 }, squaredError = 0.0;
  int count = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const double x = PixelCentre(i), y = PixelCentre(j);
      if (!(x > 0.03 && x < 0.97 && y > 0.03 && y < 0.97))
      {
        continue;
      }
      const std::array<double, 4> e = expected(x);
      for (int c = 0; c < 4; ++c)
      {
        const double d = image[4 * (Size * j + i) + c] - e[c];
        sum[c] += d;
        sumSquares[c] += d * d;
        squaredError += c < 3 ? d * d : 0.0;
      }
      ++count;
    }
  }
  const double rms = std::sqrt(squaredError / (3.0 * count));
  std::printf("%-48s pixels %3d  RMS %.4f  mean error R %+.4f G %+.4f B %+.4f A %+.4f\n",
    what.c_str(), count, rms, sum[0] / count, sum[1] / count, sum[2] / count, sum[3] / count);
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

struct WarningCounter
{
  int Warnings = 0;
  int Errors = 0;
  std::string Text;
  static void Count(vtkObject*, unsigned long event, void* client, void* data)
  {
    auto* self = static_cast<WarningCounter*>(client);
    (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)++;
    self->Text += static_cast<const char*>(data);
  }
};
}

int TestStochasticTranslucentSurfaces(int, char*[])
{
  using Mapper = vtkStochasticTetrahedraMapper;
  for (int estimator = 0; estimator < Mapper::NumberOfEstimators; ++estimator)
  {
    const std::string name = Mapper::GetEstimatorName(estimator);
    {
      SurfaceView view(estimator, { Surface(Plane(0.5), Blue, 0.4) });
      Check(view.Render(),
        [](double) { return Composite({ Medium(0.5), { 0.4, Blue }, Medium(0.5) }); },
        name + ": plane in the middle of the slab");
    }
    {
      const double slope = 0.3;
      SurfaceView view(
        estimator, { Surface(Plane(0.5, slope), Blue, 0.35), Surface(Plane(0.5, -slope), Green, 0.6) });
      Check(view.Render(),
        [&](double x) {
          const double z1 = 0.5 + slope * (x - 0.5), z2 = 0.5 - slope * (x - 0.5);
          const Layer first = { 0.35, Blue }, second = { 0.6, Green };
          const bool firstInFront = z1 > z2;
          const double zFront = std::max(z1, z2), zBack = std::min(z1, z2);
          return Composite({ Medium(1.0 - zFront), firstInFront ? first : second,
            Medium(zFront - zBack), firstInFront ? second : first, Medium(zBack) });
        },
        name + ": two crossed planes");
    }
    {
      vtkNew<vtkCubeSource> cube;
      cube->SetCenter(0.5, 0.5, 0.5);
      cube->SetXLength(1.5);
      cube->SetYLength(1.5);
      cube->SetZLength(1.5);
      cube->Update();
      SurfaceView view(estimator, { Surface(cube->GetOutput(), Green, 0.3) });
      Check(view.Render(),
        [](double) { return Composite({ { 0.3, Green }, Medium(1.0), { 0.3, Green } }); },
        name + ": closed surface around the slab");
    }
  }

  // Colours through the actor's lookup table (point scalars 0 at x = -1, 1 at
  // x = 2, red to blue), times the property's opacity, interpolated across
  // the plane; the slab made transparent (no cell drawn, the surface still is).
  {
    vtkSmartPointer<vtkPolyData> plane = Plane(0.5);
    vtkNew<vtkDoubleArray> scalars;
    for (vtkIdType p = 0; p < plane->GetNumberOfPoints(); ++p)
    {
      scalars->InsertNextValue((plane->GetPoint(p)[0] + 1.0) / 3.0);
    }
    plane->GetPointData()->SetScalars(scalars);
    vtkNew<vtkColorTransferFunction> lookup;
    lookup->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
    lookup->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(plane);
    mapper->SetLookupTable(lookup);
    mapper->SetScalarRange(0.0, 1.0);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetOpacity(0.4);
    actor->GetProperty()->LightingOff();
    SurfaceView view(Mapper::StratifiedCoverage, { actor.GetPointer() });
    vtkVolumeCollection* volumes = view.Renderer->GetVolumes();
    volumes->InitTraversal();
    volumes->GetNextVolume()->GetProperty()->GetScalarOpacity()->RemoveAllPoints();
    volumes->InitTraversal();
    volumes->GetNextVolume()->GetProperty()->GetScalarOpacity()->AddPoint(0.0, 0.0);
    Check(view.Render(),
      [](double x) {
        const double t = (x + 1.0) / 3.0;
        return std::array<double, 4>{ { 0.4 * (1.0 - t), 0.0, 0.4 * t, 0.4 } };
      },
      "per-vertex colours through the lookup table");
    Expect(view.Mapper->GetNumberOfDrawnCells() == 0, "the transparent slab to draw no cell");
  }

  // The API.
  {
    vtkSmartPointer<vtkActor> plane = Surface(Plane(0.5), Blue, 0.4);
    SurfaceView view(Mapper::StratifiedCoverage, { plane });
    auto* gl = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(view.Mapper);
    Expect(gl != nullptr, "the OpenGL mapper");
    if (!gl)
    {
      return EXIT_FAILURE;
    }
    view.Mapper->AddTranslucentActor(plane); // once only
    Expect(view.Mapper->GetNumberOfTranslucentActors() == 1, "an actor added twice counted once");
    std::ostringstream printed;
    view.Mapper->Print(printed);
    Expect(printed.str().find("TranslucentActors: 1") != std::string::npos,
      "PrintSelf to count the translucent actors");
    WarningCounter counter;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(WarningCounter::Count);
    observer->SetClientData(&counter);
    view.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    view.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    view.Mapper->SetRepetitionCount(2);
    view.Render();
    Expect(counter.Warnings == 0 && counter.Errors == 0, "no warning for a flat actor");
    Expect(gl->GetNumberOfDrawnTriangles() == 2, "the plane's two triangles drawn");

    // Lighting on (VTK's default) and the actor in the renderer too: one
    // warning each, once.
    plane->GetProperty()->LightingOn();
    view.Renderer->AddActor(plane);
    view.Render();
    view.Render();
    Expect(counter.Warnings == 0, "warnings only for a new actor (this one was seen)");
    vtkSmartPointer<vtkActor> lit = Surface(Plane(0.2), Green, 0.5);
    lit->GetProperty()->LightingOn();
    view.Mapper->AddTranslucentActor(lit);
    view.Renderer->AddActor(lit);
    view.Render();
    view.Render();
    Expect(counter.Warnings == 2, "one warning for lighting, one for an actor drawn twice");
    Expect(counter.Text.find("lighting") != std::string::npos, "the warning to name lighting");
    Expect(counter.Text.find("in the renderer too") != std::string::npos,
      "the warning to name the renderer");
    view.Renderer->RemoveActor(plane);
    view.Renderer->RemoveActor(lit);

    // No polydata: an error naming it, the other actors still drawn.
    vtkNew<vtkActor> empty;
    view.Mapper->AddTranslucentActor(empty);
    view.Render();
    Expect(counter.Errors == 1 && counter.Text.find("no mapper") != std::string::npos,
      "an error for an actor without a mapper");
    Expect(gl->GetNumberOfDrawnTriangles() == 4, "the other actors still drawn");
    view.Mapper->RemoveTranslucentActor(empty);

    // Invisible: not drawn; removed: not drawn.
    lit->VisibilityOff();
    view.Render();
    Expect(gl->GetNumberOfDrawnTriangles() == 2, "an invisible actor left out");
    view.Mapper->RemoveAllTranslucentActors();
    Expect(view.Mapper->GetNumberOfTranslucentActors() == 0, "RemoveAllTranslucentActors");
    const vtkIdType draws = gl->GetNumberOfSurfaceDraws();
    view.Render();
    Expect(gl->GetNumberOfSurfaceDraws() == draws, "no surface draw without translucent actors");
    view.Mapper->ReleaseGraphicsResources(view.Window);
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
