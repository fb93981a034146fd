// The exact mapper (vtkExactTetrahedraMapper, drawn into a small offscreen
// window) and the reference renderer (vtkStochasticReferenceRenderer)
// against closed forms of the emission-absorption integral (docs/model.md
// sections 1 and 2), through the whole mesh path: a parallelepiped of 4 x 4 x 4
// sheared cubes (384 tetrahedra sharing faces, or 64 hexahedra that the mesh
// builder splits), a globally linear point scalar, and rays from VTK's
// camera. Nothing of the code under test computes the expected values: each
// pixel's ray is built here from the camera's parameters and clipped to the
// parallelepiped's six planes, and its integral is one of
//   constant opacity a and colour c:   C = c (1 - (1 - a)^(L / u))
//   opacity linear along the ray:      tau = (G(a1) - G(a0)) / (u da/dt),
//                                      G(a) = (1 - a) ln(1 - a) + a, C = c (1 - exp(-tau))
//   colour linear along the ray:       C = c0 (1 - e^(-sigma L)) + c' (1 - e^(-sigma L) (1 + sigma L)) / sigma
// The parallel camera's pixel centres lie on the lattice's 1/4 grid, and the
// shear (x + k/2, y + k/4, k) tilts every face off the view direction, so
// that rays cross shared faces, edges and vertices transversally (never in a
// face's plane, where the integral would have no unique value); the
// perspective camera sits inside the volume, where rays start at the near
// plane. Per pixel, every channel (RGB and alpha of the float image; RGB of
// the 8-bit window) must be within the stated tolerance; the same
// comparison against the closed form off by 1 % must fail (printed margin),
// so the tolerance can see a 1 % error in the integral.
#include "../Cxx/sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStochasticReferenceRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

constexpr int Cells = 4;          // cubes per side
constexpr double ShearX = 0.5;    // x += ShearX k
constexpr double ShearY = 0.25;   // y += ShearY k
constexpr double FloatTolerance = 1e-4;     // per channel, float image
constexpr double WindowTolerance = 1.0 / 255; // per channel, 8-bit window (rounding)

Vec Add(const Vec& a, const Vec& b, double s = 1.0)
{
  return { a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
Vec Normalized(const Vec& a)
{
  const double n = std::sqrt(Dot(a, a));
  return { a[0] / n, a[1] / n, a[2] / n };
}

Vec LatticePoint(int i, int j, int k)
{
  return { i + ShearX * k, j + ShearY * k, double(k) };
}

/// The scalar, linear in world coordinates (so linear in every cell, whatever the split).
const Vec ScalarGradient = { 0.04, 0.03, 0.15 };
constexpr double ScalarOffset = 0.1;
double ScalarAt(const Vec& p)
{
  return ScalarOffset + Dot(ScalarGradient, p);
}

/// The sheared cubes as tetrahedra (Freudenthal's six per cube, conforming
/// across cubes) or as hexahedra; points shared through the lattice index.
vtkSmartPointer<vtkUnstructuredGrid> Parallelepiped(bool hexahedra)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  auto id = [](int i, int j, int k) { return vtkIdType((k * (Cells + 1) + j) * (Cells + 1) + i); };
  for (int k = 0; k <= Cells; ++k)
  {
    for (int j = 0; j <= Cells; ++j)
    {
      for (int i = 0; i <= Cells; ++i)
      {
        const Vec p = LatticePoint(i, j, k);
        points->InsertNextPoint(p.data());
        scalars->InsertNextValue(ScalarAt(p));
      }
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < Cells; ++k)
  {
    for (int j = 0; j < Cells; ++j)
    {
      for (int i = 0; i < Cells; ++i)
      {
        if (hexahedra)
        {
          const vtkIdType hexahedron[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
            id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
            id(i, j + 1, k + 1) };
          grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
          continue;
        }
        for (const auto& order : permutations)
        {
          int c[3] = { i, j, k };
          vtkIdType tetrahedron[4];
          tetrahedron[0] = id(c[0], c[1], c[2]);
          for (int step = 0; step < 3; ++step)
          {
            ++c[order[step]];
            tetrahedron[step + 1] = id(c[0], c[1], c[2]);
          }
          grid->InsertNextCell(VTK_TETRA, 4, tetrahedron);
        }
      }
    }
  }
  grid->GetPointData()->SetScalars(scalars);
  return grid;
}

/// [t0, t1] of origin + t direction inside the parallelepiped (t0 >= 0,
/// t1 <= tEnd); false when the ray misses it. Six half-spaces: 0 <= x - ShearX z
/// <= Cells, 0 <= y - ShearY z <= Cells, 0 <= z <= Cells.
bool ClipToParallelepiped(const Vec& origin, const Vec& direction, double tEnd, double& t0, double& t1)
{
  const Vec normals[3] = { { 1, 0, -ShearX }, { 0, 1, -ShearY }, { 0, 0, 1 } };
  t0 = 0.0;
  t1 = tEnd;
  for (const Vec& n : normals)
  {
    const double start = Dot(n, origin), rate = Dot(n, direction);
    if (rate == 0.0)
    {
      if (start < 0.0 || start > Cells)
      {
        return false;
      }
      continue;
    }
    double a = (0.0 - start) / rate, b = (Cells - start) / rate;
    if (a > b)
    {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t1 > t0;
}

/// One scene: the transfer functions (two nodes each, over [0, 1.2]: linear)
/// and the closed form of a ray's premultiplied RGBA.
struct Medium
{
  std::string Name;
  double Opacity0, Opacity1; // a at s = 0 and s = 1.2
  Vec Color0, Color1;        // c at s = 0 and s = 1.2
  double UnitDistance;
};
constexpr double ScalarHigh = 1.2;

/// G(a) = (1 - a) ln(1 - a) + a, whose derivative is -ln(1 - a): the
/// optical depth of an opacity linear along the ray is a difference of G.
double G(double a)
{
  return (1.0 - a) * std::log1p(-a) + a;
}

/// Premultiplied RGBA of the ray over [t0, t1] (black behind).
std::array<double, 4> ClosedForm(const Medium& m, const Vec& origin, const Vec& direction, double t0, double t1)
{
  std::array<double, 4> rgba = { 0, 0, 0, 0 };
  const double length = t1 - t0;
  if (!(length > 0.0))
  {
    return rgba;
  }
  const double s0 = ScalarAt(Add(origin, direction, t0));
  const double dsdt = Dot(ScalarGradient, direction);
  const double opacitySlope = (m.Opacity1 - m.Opacity0) / ScalarHigh; // da/ds
  if (opacitySlope != 0.0)
  {
    // Opacity linear along the ray, colour constant.
    const double a0 = m.Opacity0 + opacitySlope * s0;
    const double a1 = a0 + opacitySlope * dsdt * length;
    const double dadt = opacitySlope * dsdt;
    const double integral = std::abs(dadt * length) > 1e-7 ? (G(a1) - G(a0)) / dadt
                                                            : -std::log1p(-0.5 * (a0 + a1)) * length;
    const double alpha = -std::expm1(-integral / m.UnitDistance);
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] = m.Color0[c] * alpha;
    }
    rgba[3] = alpha;
    return rgba;
  }
  // Opacity constant, colour linear along the ray.
  const double sigma = -std::log1p(-m.Opacity0) / m.UnitDistance;
  const double alpha = -std::expm1(-sigma * length);
  const double moment = (alpha - sigma * length * std::exp(-sigma * length)) / sigma;
  for (int c = 0; c < 3; ++c)
  {
    const double slope = (m.Color1[c] - m.Color0[c]) / ScalarHigh; // dc/ds
    const double start = m.Color0[c] + slope * s0;
    rgba[c] = start * alpha + slope * dsdt * moment;
  }
  rgba[3] = alpha;
  return rgba;
}

vtkSmartPointer<vtkVolumeProperty> PropertyOf(const Medium& m)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, m.Opacity0);
  opacity->AddPoint(ScalarHigh, m.Opacity1);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, m.Color0[0], m.Color0[1], m.Color0[2]);
  color->AddRGBPoint(ScalarHigh, m.Color1[0], m.Color1[1], m.Color1[2]);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(m.UnitDistance);
  return property;
}

/// The ray VTK's camera casts through the centre of pixel (i, j) of a
/// width x height image, from the near plane to the far one, built from the
/// camera's parameters (not its matrices).
void PixelRay(vtkCamera* camera, int width, int height, int i, int j, Vec& origin, Vec& direction,
  double& tEnd)
{
  Vec position, focal, up;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  camera->GetViewUp(up.data());
  const Vec forward = Normalized(Add(focal, position, -1.0));
  const Vec right = Normalized(Cross(forward, up));
  const Vec trueUp = Cross(right, forward);
  const double aspect = double(width) / height;
  const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
  double clip[2];
  camera->GetClippingRange(clip);
  if (camera->GetParallelProjection())
  {
    const double scale = camera->GetParallelScale();
    const Vec lateral = Add(Add(position, right, x * scale * aspect), trueUp, y * scale);
    origin = Add(lateral, forward, clip[0]);
    direction = forward;
    tEnd = clip[1] - clip[0];
    return;
  }
  const double halfHeight = std::tan(0.5 * camera->GetViewAngle() * M_PI / 180.0);
  const Vec through = Add(Add(forward, right, x * halfHeight * aspect), trueUp, y * halfHeight);
  // The near plane is at depth clip[0] along forward; through has unit depth.
  origin = Add(position, through, clip[0]);
  const Vec far = Add(position, through, clip[1]);
  const Vec span = Add(far, origin, -1.0);
  tEnd = std::sqrt(Dot(span, span));
  direction = Normalized(span);
}

/// What one image got against the closed form: the largest difference
/// per channel, and against the closed form off by 1 %; and 1 % of the
/// largest colour (what a 1 % error in the integral moves at most).
struct Agreement
{
  double Largest = 0.0;
  double LargestOffByOnePercent = 1e30;
  double OnePercent = 0.0;
  int CoveredPixels = 0;
  int Pixel[2] = { -1, -1 };
};

/// image(i, j, c) for c in 0..channels-1; expected premultiplied RGBA per pixel.
Agreement Compare(const std::function<double(int, int, int)>& image, int channels,
  const std::vector<std::array<double, 4>>& expected, int width, int height)
{
  Agreement result;
  double largestOff = 0.0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::array<double, 4>& e = expected[static_cast<std::size_t>(j) * width + i];
      result.CoveredPixels += e[3] > 0.0 ? 1 : 0;
      for (int c = 0; c < channels; ++c)
      {
        const double value = image(i, j, c);
        const double difference = std::abs(value - e[c]);
        if (!(difference <= result.Largest))
        {
          result.Largest = difference;
          result.Pixel[0] = i;
          result.Pixel[1] = j;
        }
        // The colour integral off by 1 % (alpha as it is).
        largestOff = std::max(largestOff, std::abs(value - (c < 3 ? 1.01 : 1.0) * e[c]));
        result.OnePercent = std::max(result.OnePercent, c < 3 ? 0.01 * e[c] : 0.0);
      }
    }
  }
  result.LargestOffByOnePercent = largestOff;
  return result;
}

struct Case
{
  std::string Name;
  Medium Material;
  bool Hexahedra;
  bool Inside; // perspective camera inside the volume, else parallel from above
};

int RunCase(const Case& test)
{
  int failures = 0;
  const bool inside = test.Inside;
  const int width = inside ? 24 : 29, height = inside ? 20 : 25;
  vtkNew<vtkCamera> camera;
  if (inside)
  {
    camera->SetPosition(3.2, 2.6, 2.3); // inside: x - z/2 = 2.05, y - z/4 = 2.025
    camera->SetFocalPoint(2.4, 1.9, 0.4);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(70.0);
    camera->SetClippingRange(0.05, 50.0);
  }
  else
  {
    // Pixel centres at x = -0.5 + i / 4, y = -0.5 + j / 4: the lattice's
    // vertices (x = i + k/2, y = j + k/4) lie on rays.
    camera->SetPosition(3.0, 2.5, 20.0);
    camera->SetFocalPoint(3.0, 2.5, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.25 * height / 2.0);
    camera->SetClippingRange(1.0, 40.0);
  }
  vtkSmartPointer<vtkUnstructuredGrid> grid = Parallelepiped(test.Hexahedra);
  vtkSmartPointer<vtkVolumeProperty> property = PropertyOf(test.Material);

  // The exact mapper in a window.
  vtkNew<vtkExactTetrahedraMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetInteractivePixelSize(1);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetActiveCamera(camera);
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  double clip[2];
  camera->GetClippingRange(clip);
  if (clip[0] != (inside ? 0.05 : 1.0))
  {
    std::cerr << "ERROR: " << test.Name << ": the renderer changed the clipping range\n";
    ++failures;
  }

  // The closed form per pixel.
  std::vector<std::array<double, 4>> expected(static_cast<std::size_t>(width) * height);
  int throughVertices = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      Vec origin, direction;
      double tEnd, t0, t1;
      PixelRay(camera, width, height, i, j, origin, direction, tEnd);
      std::array<double, 4>& e = expected[static_cast<std::size_t>(j) * width + i];
      e = { 0, 0, 0, 0 };
      if (ClipToParallelepiped(origin, direction, tEnd, t0, t1))
      {
        e = ClosedForm(test.Material, origin, direction, t0, t1);
      }
      if (!inside && e[3] > 0.0)
      {
        // x = -0.5 + i/4 and y = -0.5 + j/4 hit vertex (i', j', k) where
        // x - k/2 and y - k/4 are integers for some k in 0..Cells.
        for (int k = 0; k <= Cells; ++k)
        {
          const double u = -0.5 + 0.25 * i - ShearX * k, v = -0.5 + 0.25 * j - ShearY * k;
          if (u == std::floor(u) && v == std::floor(v) && u >= 0 && u <= Cells && v >= 0 &&
            v <= Cells)
          {
            ++throughVertices;
            break;
          }
        }
      }
    }
  }

  std::vector<float> mapperImage;
  {
    vtkNew<vtkImageData> image;
    if (!mapper->GetLastImage(image) || image->GetDimensions()[0] != width ||
      image->GetDimensions()[1] != height)
    {
      std::cerr << "ERROR: " << test.Name << ": the exact mapper gave no " << width << " x "
                << height << " image\n";
      return failures + 1;
    }
    auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    mapperImage.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * width * height);
  }
  vtkNew<vtkFloatArray> windowPixels;
  window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, windowPixels);

  vtkNew<vtkStochasticReferenceRenderer> reference;
  reference->AddVolume(grid, "s", vtkStochasticReferenceRenderer::PointData, -1, property, nullptr);
  reference->SetCamera(camera);
  reference->SetSize(width, height);
  reference->Update();
  auto* referenceRGBA =
    vtkFloatArray::SafeDownCast(reference->GetOutput()->GetPointData()->GetArray("RGBA"));
  if (!referenceRGBA || referenceRGBA->GetNumberOfTuples() != vtkIdType(width) * height)
  {
    std::cerr << "ERROR: " << test.Name << ": the reference gave no image\n";
    return failures + 1;
  }

  struct Checked
  {
    const char* What;
    std::function<double(int, int, int)> Image;
    int Channels;
    double Tolerance;
  };
  const float* ref = referenceRGBA->GetPointer(0);
  const float* win = windowPixels->GetPointer(0);
  const Checked checks[] = {
    { "exact mapper, float image", [&](int i, int j, int c) { return double(mapperImage[4 * (j * width + i) + c]); }, 4, FloatTolerance },
    { "exact mapper, 8-bit window", [&](int i, int j, int c) { return double(win[4 * (j * width + i) + c]); }, 3, WindowTolerance },
    { "reference renderer", [&](int i, int j, int c) { return double(ref[4 * (j * width + i) + c]); }, 4, FloatTolerance },
  };
  for (const Checked& check : checks)
  {
    const Agreement a = Compare(check.Image, check.Channels, expected, width, height);
    const bool ok = a.Largest <= check.Tolerance;
    const bool sees = a.LargestOffByOnePercent > check.Tolerance;
    // Whether the case can tell 1 % at all (a property of the case, not of the image).
    const bool bright = a.OnePercent > 10.0 * check.Tolerance;
    std::printf("%-26s %-24s %d x %d, %d covered pixels%s: largest difference %.2e at (%d, %d) "
                "(tolerance %.1e, margin %.0f); against the colour off by 1 %%: %.2e (%s)\n",
      test.Name.c_str(), check.What, width, height, a.CoveredPixels,
      inside ? "" : (", " + std::to_string(throughVertices) + " rays through vertices").c_str(),
      a.Largest, a.Pixel[0], a.Pixel[1], check.Tolerance,
      check.Tolerance / std::max(a.Largest, 1e-300), a.LargestOffByOnePercent,
      sees ? "fails" : "passes");
    if (!ok)
    {
      std::cerr << "ERROR: " << test.Name << ", " << check.What << ": differs from the closed form by "
                << a.Largest << " at pixel (" << a.Pixel[0] << ", " << a.Pixel[1]
                << "), more than " << check.Tolerance << "\n";
      ++failures;
    }
    // The float images must see 1 %; the 8-bit window is a check of the draw only.
    if (check.Tolerance == FloatTolerance && !bright)
    {
      std::cerr << "ERROR: " << test.Name << ", " << check.What << ": 1 % of its brightest colour is "
                << a.OnePercent << ", under 10 times the tolerance: the case is too faint\n";
      ++failures;
    }
    if (a.CoveredPixels < width * height / 3)
    {
      std::cerr << "ERROR: " << test.Name << ": only " << a.CoveredPixels << " pixels covered\n";
      ++failures;
    }
  }
  if (!inside && throughVertices < 20)
  {
    std::cerr << "ERROR: " << test.Name << ": only " << throughVertices << " rays through vertices\n";
    ++failures;
  }
  return failures;
}
}

int TestExactClosedForms(int, char*[])
{
  const Medium constant = { "constant", 0.3, 0.3, { 0.9, 0.5, 0.2 }, { 0.9, 0.5, 0.2 }, 1.2 };
  const Medium linearOpacity = { "linear opacity", 0.05, 0.85, { 0.3, 0.8, 0.6 },
    { 0.3, 0.8, 0.6 }, 1.0 };
  const Medium linearColor = { "linear colour", 0.4, 0.4, { 0.1, 0.9, 0.2 }, { 0.9, 0.1, 0.7 }, 1.5 };
  const Case cases[] = {
    { "constant, tetrahedra", constant, false, false },
    { "constant, hexahedra", constant, true, false },
    { "linear opacity, tetra", linearOpacity, false, false },
    { "linear colour, hexahedra", linearColor, true, false },
    { "linear colour, tetra", linearColor, false, false },
    { "inside, linear opacity", linearOpacity, false, true },
    { "inside, linear colour", linearColor, true, true },
  };
  int failures = 0;
  for (const Case& test : cases)
  {
    failures += RunCase(test);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
