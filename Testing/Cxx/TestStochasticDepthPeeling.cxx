// The project's mappers inside VTK's dual depth peeling of volumes
// (docs/depth-peeling.md): a renderer with UseDepthPeeling(1) and
// UseDepthPeelingForVolumes(1), a translucent actor in the renderer (the
// Density 2.0 isosurface of bluntfin at opacity 0.4, which makes
// vtkDualDepthPeelingPass call the volume inside its peel) and an opaque
// sphere, and bluntfin drawn by the stochastic mapper (16 repetitions, fixed
// seed) or by the exact mapper. The peel must give the image of the same
// scene with UseDepthPeelingForVolumes(0): the volume over the translucent
// surfaces over the opaque scene. Per channel (0-255), over the whole window,
// the largest difference must be at most 3 and the RMS difference at most
// 0.5 (the volume goes through the peel's 8-bit front layer once more than
// without the peel: one rounding, at most 1 per channel, is expected).
// Each image is checked on two frames in a row (the second frame must draw
// the volume again, once). A third case shifts the renderer's viewport off
// the window's origin (the peel's buffers start at the viewport).
// Teeth: the same scene without the volume, and without the translucent
// actors, must fail that check by four times its bound at least (largest
// difference > 12), so a volume that is not drawn, or a surface that is
// lost, fails.
#include "sptTestSupport.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourFilter.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkStochasticTetrahedraMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
spt::test::Expectations Expect;
const int Width = 72, Height = 64;
int Argc = 0;
char** Argv = nullptr;

struct Difference
{
  int Largest = 0;
  double RMS = 0.0;
};

Difference Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  Difference d;
  if (a.size() != b.size() || a.empty())
  {
    d.Largest = 256;
    return d;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const int e = std::abs(int(a[i]) - int(b[i]));
    d.Largest = std::max(d.Largest, e);
    sum += double(e) * e;
  }
  d.RMS = std::sqrt(sum / a.size());
  return d;
}

/// The window's RGB pixels of the frame just rendered.
std::vector<unsigned char> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff();
  capture->Update();
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(capture->GetOutput()->GetPointData()->GetScalars());
  std::vector<unsigned char> rgb;
  const int components = scalars->GetNumberOfComponents();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb.push_back(static_cast<unsigned char>(scalars->GetValue(components * i + c)));
    }
  }
  return rgb;
}

struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window = spt::test::NewRenderWindow();
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkVolume> Volume;
  vtkNew<vtkActor> Surface;
  vtkNew<vtkActor> Sphere;
  vtkNew<vtkActor> Ball;

  Scene(vtkUnstructuredGrid* grid, vtkPolyData* isosurface, vtkUnstructuredGridVolumeMapper* mapper,
    bool shiftedViewport)
  {
    // bluntfin's Density as the shipped bluntfin-isosurface scene shows it.
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.19, 0.1, 0.1, 0.9);
    color->AddRGBPoint(1.2, 0.1, 0.8, 1.0);
    color->AddRGBPoint(2.5, 1.0, 1.0, 0.2);
    color->AddRGBPoint(4.98, 1.0, 0.1, 0.0);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.19, 0.0);
    opacity->AddPoint(1.0, 0.05);
    opacity->AddPoint(2.0, 0.3);
    opacity->AddPoint(4.98, 0.95);
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(color);
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(0.5);
    mapper->SetInputData(grid);
    this->Volume = vtkSmartPointer<vtkVolume>::New();
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(property);
    this->Renderer = vtkSmartPointer<vtkRenderer>::New();
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.1, 0.1, 0.15);

    vtkNew<vtkPolyDataMapper> surfaceMapper;
    surfaceMapper->SetInputData(isosurface);
    surfaceMapper->ScalarVisibilityOff();
    this->Surface->SetMapper(surfaceMapper);
    this->Surface->GetProperty()->SetColor(0.95, 0.85, 0.3);
    this->Surface->GetProperty()->SetOpacity(0.4);
    this->Renderer->AddActor(this->Surface);

    // An opaque sphere through the volume: its depth must still end the rays.
    double bounds[6];
    grid->GetBounds(bounds);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.5 * (bounds[0] + bounds[1]), bounds[2] + 0.7 * (bounds[3] - bounds[2]),
      0.5 * (bounds[4] + bounds[5]));
    sphere->SetRadius(0.12 * (bounds[1] - bounds[0]));
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> sphereMapper;
    sphereMapper->SetInputConnection(sphere->GetOutputPort());
    this->Sphere->SetMapper(sphereMapper);
    this->Sphere->GetProperty()->SetColor(0.6, 0.6, 0.7);
    this->Renderer->AddActor(this->Sphere);

    // A second translucent actor, a ball half in the volume, where the
    // isosurface (deep in the medium) shows little.
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(bounds[0] + 0.3 * (bounds[1] - bounds[0]),
      bounds[2] + 0.3 * (bounds[3] - bounds[2]), bounds[4] + 0.8 * (bounds[5] - bounds[4]));
    ball->SetRadius(0.15 * (bounds[1] - bounds[0]));
    ball->SetThetaResolution(24);
    ball->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ball->GetOutputPort());
    this->Ball->SetMapper(ballMapper);
    this->Ball->GetProperty()->SetColor(1.0, 0.3, 0.9);
    this->Ball->GetProperty()->SetOpacity(0.4);
    this->Renderer->AddActor(this->Ball);

    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(40);
    this->Renderer->GetActiveCamera()->Elevation(25);
    this->Renderer->GetActiveCamera()->Zoom(1.3);
    this->Renderer->UseDepthPeelingOn();
    this->Renderer->SetMaximumNumberOfPeels(8);
    this->Renderer->SetOcclusionRatio(0.0);
    this->Renderer->ResetCameraClippingRange();
    this->Window->SetMultiSamples(0);
    this->Window->AlphaBitPlanesOn();
    if (shiftedViewport)
    {
      this->Window->SetSize(Width + 40, Height);
      this->Renderer->SetViewport(40.0 / (Width + 40), 0.0, 1.0, 1.0);
    }
    else
    {
      this->Window->SetSize(Width, Height);
    }
    this->Window->AddRenderer(this->Renderer);
  }

  /// Two frames rendered in a row; the pixels of both.
  std::vector<unsigned char> Render(bool peelVolumes, std::vector<unsigned char>* second = nullptr)
  {
    this->Renderer->SetUseDepthPeelingForVolumes(peelVolumes);
    this->Window->Render();
    std::vector<unsigned char> first = Pixels(this->Window);
    if (second)
    {
      this->Window->Render();
      *second = Pixels(this->Window);
    }
    return first;
  }
};

/// rgb as a PPM file in the test's output folder (-T), to look at.
void Save(const std::string& name, const std::vector<unsigned char>& rgb, int width)
{
  char* folder = vtkTestUtilities::GetArgOrEnvOrDefault("-T", Argc, Argv, "", "");
  const std::string path = std::string(folder) + "/TestStochasticDepthPeeling-" + name + ".ppm";
  delete[] folder;
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    return;
  }
  const int height = static_cast<int>(rgb.size() / (3 * width));
  std::fprintf(file, "P6\n%d %d\n255\n", width, height);
  for (int y = height - 1; y >= 0; --y) // PPM rows run top down
  {
    std::fwrite(rgb.data() + 3 * width * y, 1, 3 * width, file);
  }
  std::fclose(file);
}

void Report(const std::string& what, const Difference& d)
{
  std::printf("%-52s largest %3d  RMS %7.3f\n", what.c_str(), d.Largest, d.RMS);
}

/// The case of one mapper: the peeled image against the unpeeled one.
void Check(const std::string& name, vtkUnstructuredGrid* grid, vtkPolyData* isosurface,
  vtkUnstructuredGridVolumeMapper* mapper, bool shiftedViewport, bool controls)
{
  Scene scene(grid, isosurface, mapper, shiftedViewport);
  std::vector<unsigned char> expectedSecond, peeledSecond;
  const std::vector<unsigned char> expected = scene.Render(false, &expectedSecond);
  const std::vector<unsigned char> peeled = scene.Render(true, &peeledSecond);
  const Difference first = Compare(peeled, expected);
  const Difference second = Compare(peeledSecond, expectedSecond);
  const int width = shiftedViewport ? Width + 40 : Width;
  std::string file = name.substr(0, name.find(','));
  file += shiftedViewport ? "-shifted" : "";
  Save(file + "-unpeeled", expected, width);
  Save(file + "-peeled", peeled, width);
  Report(name + ": peeled against unpeeled, frame 1", first);
  Report(name + ": peeled against unpeeled, frame 2", second);
  Expect(first.Largest <= 3 && first.RMS <= 0.5,
    (name + ": the peeled image to be the unpeeled one (largest <= 3, RMS <= 0.5)").c_str());
  Expect(second.Largest <= 3 && second.RMS <= 0.5,
    (name + ": the second peeled frame to be the unpeeled one (largest <= 3, RMS <= 0.5)").c_str());
  if (!controls)
  {
    return;
  }
  // The expectation depends on the volume and on the surface.
  scene.Volume->VisibilityOff();
  const Difference noVolume = Compare(scene.Render(true), expected);
  scene.Volume->VisibilityOn();
  scene.Surface->VisibilityOff();
  scene.Ball->VisibilityOff();
  const Difference noSurface = Compare(scene.Render(true), expected);
  scene.Surface->VisibilityOn();
  scene.Ball->VisibilityOn();
  Report(name + ": control, without the volume", noVolume);
  Report(name + ": control, without the translucent actors", noSurface);
  Expect(noVolume.Largest > 12,
    (name + ": the image without the volume to differ (largest > 12)").c_str());
  Expect(noSurface.Largest > 12,
    (name + ": the image without the translucent actors to differ (largest > 12)").c_str());
}
}

int TestStochasticDepthPeeling(int argc, char* argv[])
{
  Argc = argc;
  Argv = argv;
  vtkSmartPointer<vtkUnstructuredGrid> grid = spt::test::ReadDataset(argc, argv, "bluntfin.vtu");
  if (!grid)
  {
    return EXIT_FAILURE;
  }
  grid->GetPointData()->SetActiveScalars("Density");
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 2.0);
  contour->Update();
  vtkPolyData* isosurface = contour->GetOutput();
  Expect(isosurface->GetNumberOfCells() > 100, "an isosurface of Density 2.0");

  auto stochastic = vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(
    vtkStochasticTetrahedraMapper::New());
  stochastic->SetRepetitionCount(4);
  stochastic->SetSeed(3);
  stochastic->ProgressiveRefinementOff(); // every frame the same 16 repetitions
  Check("stochastic", grid, isosurface, stochastic, false, true);

  auto shifted = vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(
    vtkStochasticTetrahedraMapper::New());
  shifted->SetRepetitionCount(4);
  shifted->SetSeed(3);
  shifted->ProgressiveRefinementOff();
  Check("stochastic, viewport off the origin", grid, isosurface, shifted, true, false);

  vtkNew<vtkExactTetrahedraMapper> exact;
  Check("exact", grid, isosurface, exact, false, true);

  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
