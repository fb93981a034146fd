// Numerical stability on stiff and extreme cases (issue "Numerical stability
// on stiff and extreme cases, and bad input"):
//   TestStochasticStability CASE
// Each case builds synthetic volumes (spt::test::Box: boxes of six
// tetrahedra with an analytic scalar), renders them with the mapper (Exact
// depths, two seeds at LR) and with vtkStochasticReferenceRenderer, and
// asserts, per case:
//  - the float ensemble holds no NaN/inf and stays in [0, 1];
//  - the reference shows something (a case of an empty image tests nothing);
//  - the bias floor (spt::test::EstimateBias, what remains as LR -> infinity,
//    largest of R, G, B) is below the case's stated tolerance.
// Cases that compare two mapper images with the same seed (scale invariance,
// continuity sweeps) assert the difference directly. Every row is printed so
// docs/stability.md's table comes from a run: ctest -R Stability -V.
// The shading and clipping cases also render with the exact CPU mapper
// (vtkExactTetrahedraMapper), which must agree with the reference to 1e-4 per
// pixel and channel, and check a closed form where there is one.
#include "sptStabilityScenes.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkMath.h"
#include "vtkPlane.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>

namespace
{
using spt::test::Box;
using spt::test::Property;
using spt::test::StabilityScene;

spt::test::Expectations Expect;

const auto& Ramp = spt::test::ColourRamp;

void Check(const std::string& name, const spt::test::Measurement& m, double tolerance)
{
  spt::test::CheckMeasurement(Expect, name, m, tolerance);
}

void PrintHeader()
{
  spt::test::PrintMeasurementHeader();
}

/// The unit cube, scalar = x, seen obliquely.
StabilityScene Cube(vtkVolumeProperty* property, int n = 1)
{
  StabilityScene scene;
  scene.Add(Box({ 0, 1, 0, 1, 0, 1 }, [](double x, double, double) { return x; }, n), property);
  scene.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
  return scene;
}

// 1. Stiff media: opacity 0.999999 and 1 over unit distances down to 1e-6
//    (sigma L up to 1.4e7): every ray stops at its entry, coloured there.
//    And a step of opacity 0 -> 1 inside the cells: the particle sits on the
//    iso-surface s = 0.5 whatever sigma is.
void Stiff()
{
  PrintHeader();
  for (double opacity : { 0.999999, 1.0 })
  {
    for (double unit : { 1.0, 1e-3, 1e-6 })
    {
      auto property = Property({ { 0.0, opacity }, { 1.0, opacity } }, Ramp, unit);
      char name[96];
      std::snprintf(name, sizeof(name), "stiff: opacity %.6g, unit distance %g", opacity, unit);
      Check(name, spt::test::Measure(Cube(property), 64), 2.0 / 255);
    }
  }
  for (double unit : { 1e-2, 1e-6 })
  {
    auto property =
      Property({ { 0.0, 0.0 }, { 0.5, 0.0 }, { 0.5, 1.0 }, { 1.0, 1.0 } }, Ramp, unit);
    char name[96];
    std::snprintf(name, sizeof(name), "stiff: step 0 -> 1 at s = 0.5, unit %g", unit);
    Check(name, spt::test::Measure(Cube(property, 2), 64), 2.0 / 255);
  }
}

// 1b. Thin and thick cells in one mesh: four slabs side by side, 1e-6, 1e-4,
//     1e-2 and 1 of the mesh's size D = 1000 thick along the view, each
//     with the extinction that gives it optical depth ~1 (a thin slab of a
//     stiff medium), seen nearly face on from 2.5 D.
void ThinThick()
{
  PrintHeader();
  const double size = 1000.0;
  const double thickness[4] = { 1e-6, 1e-4, 1e-2, 1.0 };
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> slabs;
  std::vector<std::array<double, 2>> opacity;
  const double unit = 1.0;
  for (int i = 0; i < 4; ++i)
  {
    const double h = thickness[i] * size;
    const double x0 = -0.5 * size + 0.25 * size * i;
    const double value = i / 3.0; // its own scalar, its own colour
    // Two cells across each slab's thickness (n = 2): neighbours with their
    // own vertex 0 must still add up to the slab.
    slabs.push_back(Box({ x0, x0 + 0.25 * size, -0.5 * size, 0.5 * size, -h, 0.0 },
      [value](double, double, double) { return value; }, 2));
    // tau = h sigma = 0.7 + 0.3 i: opacity over unit distance 1 - exp(-tau / h).
    const double a = -std::expm1(-(0.7 + 0.3 * i) / h * unit);
    opacity.push_back({ value - 0.01, a });
    opacity.push_back({ value + 0.01, a });
  }
  auto property = Property(opacity, Ramp, unit);
  StabilityScene scene;
  scene.Add(spt::test::Append(slabs), property);
  scene.Camera = spt::test::Camera({ 0.3 * size, 0.2 * size, 2.5 * size }, { 0, 0, 0 });
  Check("thin and thick cells (1e-6 .. 1 of the size 1e3)", spt::test::Measure(scene, 256),
    2.0 / 255);
}

// 2. Near-constant scalars: the cube with s = 0.5 + d z, seen along -z, for
//    d = 10^-k down to 1e-12 and exactly 0, with a second volume in its back
//    half (so the particle's depth shows in the image, not only tau). With
//    one seed the random numbers are the same for every d, so neighbouring
//    images may differ only by the model's own change, O(d): no jump at the
//    switch between the difference quotient and its limit (docs/model.md
//    section 5).
void NearConstant()
{
  PrintHeader();
  auto property = Property({ { 0.0, 0.0 }, { 1.0, 0.9 } }, Ramp, 0.5);
  auto white = Property({ { 0.0, 0.6 }, { 1.0, 0.6 } }, { { 0.0, 1.0, 1.0, 1.0 } }, 0.2);
  std::vector<double> steps;
  for (int k = 0; k <= 12; ++k)
  {
    steps.push_back(std::pow(10.0, -k));
  }
  steps.push_back(0.0);
  std::vector<float> previous;
  double largestJump = 0.0;
  for (double d : steps)
  {
    StabilityScene scene;
    // The scalar range must stay [0, 1] (the table's): two far corners pin it.
    scene.Add(spt::test::Append({ Box({ 0, 1, 0, 1, 0, 1 },
                                    [d](double, double, double z) { return 0.5 + d * (z - 0.5); }),
                Box({ 5, 6, 5, 6, 0, 1 }, [](double x, double, double) { return x - 5.0; }) }),
      property);
    // A second volume in the back half: which particle is nearer depends on
    // where the first volume's particle lies (w*), so the sweep tests the
    // particle depth's continuity too.
    scene.Add(Box({ 0, 1, 0, 1, 0, 0.5 }, [](double, double, double) { return 0.5; }), white);
    scene.Camera = spt::test::Camera({ 0.5, 0.5, 4.0 }, { 0.5, 0.5, 0.5 }, 20.0);
    scene.Size = 32;
    const spt::test::Measurement m = spt::test::Measure(scene, 512);
    char name[96];
    std::snprintf(name, sizeof(name), "near-constant: s_b - s_f = %g", d);
    Check(name, m, 2.0 / 255);
    if (!previous.empty() && d < 1e-3)
    {
      // Same seed, same fragments: what changes is tau and w*, by O(d).
      const double jump = spt::test::ColourRMSE(previous, m.First);
      std::printf("  RMSE to the previous d (same seed): %.3g\n", jump);
      largestJump = std::max(largestJump, jump);
    }
    previous = m.First;
  }
  std::printf("largest RMSE between neighbouring d (d < 1e-3, one seed): %.3g (tolerance 1e-3)\n",
    largestJump);
  Expect(largestJump <= 1e-3, "no jump through the quotient/limit switch");
}

// 3. Transfer functions: a zero-opacity gap (with steps at both ends), a
//    step (two nodes at one scalar), a single node (constant opacity) and a
//    peak 1e-4 of the range wide, narrower than one table entry (1/4095):
//    the cumulative table S is exact at its entries, so a segment across the
//    peak gets its optical depth right; only where in the entry the particle
//    lies is interpolated (colour error ~ entry width x colour slope).
void TransferFunctions()
{
  PrintHeader();
  const double w = 5e-5;
  const struct
  {
    const char* Name;
    std::vector<std::array<double, 2>> Opacity;
    double Unit;
  } shapes[] = {
    { "tf: zero-opacity gap 0.3 .. 0.7, steps at both ends",
      { { 0, 0.8 }, { 0.3, 0.8 }, { 0.3, 0 }, { 0.7, 0 }, { 0.7, 0.8 }, { 1, 0.8 } }, 0.5 },
    { "tf: step 0 -> 0.9 at s = 0.5", { { 0, 0 }, { 0.5, 0 }, { 0.5, 0.9 }, { 1, 0.9 } }, 0.5 },
    { "tf: a single node (opacity 0.4)", { { 0.5, 0.4 } }, 0.5 },
    { "tf: peak 1e-4 wide at s = 0.5", { { 0, 0 }, { 0.5 - w, 0 }, { 0.5, 1 }, { 0.5 + w, 0 }, { 1, 0 } },
      1e-4 },
  };
  for (const auto& shape : shapes)
  {
    auto property = Property(shape.Opacity, Ramp, shape.Unit);
    StabilityScene scene = Cube(property, 2);
    // The peak: one pixel, whose ray enters the mesh inside the peak, gets
    // S interpolated linearly within the peak's entry (docs/stability.md).
    const bool peak = shape.Unit < 1e-3;
    spt::test::CheckMeasurement(Expect, shape.Name, spt::test::Measure(scene, 256), 2.0 / 255,
      peak ? 1 : 0);
  }
}

/// Largest |a - b| over every value; 1e300 unless both are finite and of one size.
double LargestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.empty() || a.size() != b.size())
  {
    return 1e300;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i]))
    {
      return 1e300;
    }
    largest = std::max(largest, double(std::abs(a[i] - b[i])));
  }
  return largest;
}

/// Largest |RGB / alpha - colour| over the pixels with alpha > 1e-2 (1e300
/// if none): where every particle has one colour, the pixel's colour over
/// its coverage is that colour for every renderer and estimator.
double ColourOverCoverageError(const std::vector<float>& image, const std::array<double, 3>& colour)
{
  double worst = -1.0;
  for (std::size_t p = 0; p + 3 < image.size(); p += 4)
  {
    if (!(image[p + 3] > 1e-2f))
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double error = std::abs(image[p + c] / image[p + 3] - colour[c]);
      worst = std::max(worst, std::isfinite(error) ? error : 1e300);
    }
  }
  return worst < 0.0 ? 1e300 : worst;
}

/// The exact mapper's image of the scene against the reference (1e-4 per
/// value), printed and asserted; returns the exact mapper's image.
std::vector<float> CheckExactMapper(
  const std::string& name, const StabilityScene& scene, const std::vector<float>& reference)
{
  const std::vector<float> exact = spt::test::ExactImage(scene);
  const double difference = LargestDifference(exact, reference);
  std::printf("  exact mapper against the reference: largest difference %.2e (tolerance 1e-4)\n",
    std::min(difference, 9.99));
  Expect(difference <= 1e-4, (name + ": the exact mapper agrees with the reference").c_str());
  return exact;
}

/// A shaded case: the mapper against the reference, the exact mapper against
/// the reference, and the colour over coverage (one colour everywhere: the
/// scene's colour is constant) against the closed form, in all three.
void CheckShaded(const std::string& name, const StabilityScene& scene,
  const std::array<double, 3>& shaded, int repetitions)
{
  const spt::test::Measurement m = spt::test::Measure(scene, repetitions);
  Check(name, m, 2.0 / 255);
  const std::vector<float> exact = CheckExactMapper(name, scene, m.Reference);
  const double errors[3] = { ColourOverCoverageError(m.Reference, shaded),
    ColourOverCoverageError(exact, shaded), ColourOverCoverageError(m.First, shaded) };
  std::printf("  colour / coverage against the closed form (%.5f, %.5f, %.5f): reference %.2e, "
              "exact mapper %.2e, stochastic mapper %.2e (tolerance 1e-4)\n",
    shaded[0], shaded[1], shaded[2], std::min(errors[0], 9.99), std::min(errors[1], 9.99),
    std::min(errors[2], 9.99));
  Expect(errors[0] <= 1e-4 && errors[1] <= 1e-4 && errors[2] <= 1e-4,
    (name + ": the shaded colour's closed form in every renderer").c_str());
}

/// A volume property of one colour and opacity over [0, high], shaded with
/// ambient 0.2, diffuse 0.5, specular 0.3, power 2, and a gradient-opacity
/// function through (0, m0) and (10, m10), clamped beyond.
vtkSmartPointer<vtkVolumeProperty> ShadedProperty(
  const std::array<double, 3>& colour, double high, double unit, double m0, double m10)
{
  auto property = Property({ { 0.0, 0.6 }, { high, 0.6 } },
    { { 0.0, colour[0], colour[1], colour[2] }, { high, colour[0], colour[1], colour[2] } }, unit);
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.5);
  property->SetSpecular(0.3);
  property->SetSpecularPower(2.0);
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, m0);
  gradientOpacity->AddPoint(10.0, m10);
  property->SetGradientOpacity(gradientOpacity);
  return property;
}

// 4. Shading and gradient opacity at the ends of the gradient's range
//    (docs/model.md section 8), with cell normals and with point normals (the
//    stochastic mapper draws those with cell normals and warns; on these
//    linear fields both give the same image):
//    - zero gradients: a constant scalar, where the normal is undefined; the
//      model's convention is c (ambient + diffuse), no specular term, and the
//      gradient opacity at |g| = 0;
//    - huge gradients: the scalar's range 1e30 over a cube 1e-3 wide
//      (|g| = 1e33, whose square overflows a float): the normal is still
//      found, d = |n . l| for the headlight l, and the gradient opacity is
//      its last node's.
void Shading()
{
  PrintHeader();
  const std::array<double, 3> colour = { 0.2, 0.5, 0.9 };
  for (bool pointNormals : { false, true })
  {
    const char* normals = pointNormals ? "point normals" : "cell normals";
    {
      StabilityScene scene;
      scene.Add(Box({ 0, 1, 0, 1, 0, 1 }, [](double, double, double) { return 0.5; }, 2),
        ShadedProperty(colour, 1.0, 0.5, 0.5, 1.0));
      scene.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
      scene.PointNormals = pointNormals;
      const std::array<double, 3> shaded = { colour[0] * 0.7, colour[1] * 0.7, colour[2] * 0.7 };
      CheckShaded(std::string("shade: zero gradient, ") + normals, scene, shaded, 256);
    }
    {
      const double width = 1e-3, range = 1e30;
      StabilityScene scene;
      scene.Add(Box({ 0, width, 0, width, 0, width },
                  [=](double x, double, double) { return range * (x / width); }, 2),
        ShadedProperty(colour, range, 0.5 * width, 1.0, 0.4));
      const std::array<double, 3> eye = { 2.2 * width, 1.7 * width, 3.1 * width },
                                  focal = { 0.5 * width, 0.5 * width, 0.5 * width };
      scene.Camera = spt::test::Camera(eye, focal);
      scene.PointNormals = pointNormals;
      // The normal is x; the headlight points from the focal point to the eye.
      const double d = (eye[0] - focal[0]) /
        std::sqrt(std::pow(eye[0] - focal[0], 2) + std::pow(eye[1] - focal[1], 2) +
          std::pow(eye[2] - focal[2], 2));
      std::array<double, 3> shaded;
      for (int c = 0; c < 3; ++c)
      {
        shaded[c] = colour[c] * (0.2 + 0.5 * d) + 0.3 * d * d;
      }
      CheckShaded(std::string("shade: huge gradient (1e33), ") + normals, scene, shaded, 256);
    }
  }
}

/// Planes from (origin, normal) pairs.
vtkSmartPointer<vtkPlaneCollection> Planes(
  const std::vector<std::array<std::array<double, 3>, 2>>& specs)
{
  auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
  for (const auto& spec : specs)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(spec[0].data());
    plane->SetNormal(spec[1].data());
    planes->AddItem(plane);
  }
  return planes;
}

/// What a frame of a mapper whose planes keep nothing shows.
struct EmptyFrame
{
  double Largest = 1e300;   // the mapper's float image: largest value (NaN: 1e300)
  int PixelsOff = -1;       // window pixels that differ from the background's frame
  int Errors = 0, Warnings = 0;
};

/// The scene through mapper over a grey-blue background: the window's pixels
/// against a frame with the volume hidden (the background as GL draws it).
EmptyFrame RenderEmpty(const StabilityScene& scene, vtkTetrahedraVolumeMapper* mapper)
{
  EmptyFrame out;
  spt::test::ApplyClippingRange(scene);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(scene.Size, scene.Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.3, 0.4);
  renderer->SetActiveCamera(scene.Camera);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkVolume> volume = spt::test::AddSceneVolumes(scene, mapper, renderer);
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&out);
  counter->SetCallback([](vtkObject*, unsigned long event, void* client, void*) {
    auto* frame = static_cast<EmptyFrame*>(client);
    ++(event == vtkCommand::ErrorEvent ? frame->Errors : frame->Warnings);
  });
  mapper->AddObserver(vtkCommand::ErrorEvent, counter);
  mapper->AddObserver(vtkCommand::WarningEvent, counter);
  const int last = scene.Size - 1;
  volume->VisibilityOff();
  window->Render();
  vtkNew<vtkUnsignedCharArray> background, frame;
  window->GetPixelData(0, 0, last, last, 0, background);
  volume->VisibilityOn();
  window->Render();
  window->GetPixelData(0, 0, last, last, 0, frame);
  out.PixelsOff = 0;
  for (vtkIdType p = 0; p < frame->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < frame->GetNumberOfComponents(); ++c)
    {
      if (frame->GetComponent(p, c) != background->GetComponent(p, c))
      {
        ++out.PixelsOff;
        break;
      }
    }
  }
  vtkNew<vtkImageData> image;
  if (mapper->GetLastImage(image))
  {
    auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    out.Largest = 0.0;
    for (vtkIdType i = 0; rgba && i < rgba->GetNumberOfValues(); ++i)
    {
      const float v = rgba->GetValue(i);
      out.Largest = std::isfinite(v) ? std::max(out.Largest, double(std::abs(v))) : 1e300;
    }
  }
  return out;
}

// 5. Clipping planes at the mesh's vertices (docs/model.md section 9):
//    - a plane through a vertex exactly (oblique, through the cube's centre
//      vertex and two others), the centre pixel's ray (odd image size)
//      through that vertex: mapper and exact mapper against the reference;
//    - a plane along interior faces (x >= 0.5, through nine vertices): the
//      same as the half box without a plane (reference and exact mapper
//      against the half box's reference), and the mapper against both;
//    - planes that keep nothing: one touching the cube at its corner only
//      (a single point kept), two whose half-spaces do not meet, one beyond
//      the mesh: the reference's image is empty, and each mapper (the
//      stochastic one with every estimator) draws the background, its float
//      image empty, with no error and no warning. The control: the same
//      check on a plane that keeps everything must see the volume.
void Clipping()
{
  PrintHeader();
  auto property = Property({ { 0.0, 0.6 }, { 1.0, 0.6 } }, Ramp, 0.5);
  const auto ramp = [](double x, double, double) { return x; };
  {
    StabilityScene scene = Cube(property, 2);
    scene.Size = 49;
    scene.ClippingPlanes = Planes({ { { { 0.5, 0.5, 0.5 }, { 1.0, 2.0, 3.0 } } } });
    const std::string name = "clip: a plane through a vertex";
    const spt::test::Measurement m = spt::test::Measure(scene, 256);
    Check(name, m, 2.0 / 255);
    CheckExactMapper(name, scene, m.Reference);
  }
  {
    StabilityScene scene = Cube(property, 2);
    scene.ClippingPlanes = Planes({ { { { 0.5, 0.0, 0.0 }, { 1.0, 0.0, 0.0 } } } });
    StabilityScene half;
    half.Add(Box({ 0.5, 1, 0, 1, 0, 1 }, ramp, 1), property);
    half.Camera = scene.Camera;
    half.ClippingRange[0] = 0.5; // one camera range for both (the cube's bounds reset it)
    half.ClippingRange[1] = 10.0;
    scene.ClippingRange[0] = 0.5;
    scene.ClippingRange[1] = 10.0;
    const std::string name = "clip: a plane along interior faces";
    const std::vector<float> halfReference = spt::test::ReferenceImage(half);
    const spt::test::Measurement m = spt::test::Measure(scene, 256);
    Check(name, m, 2.0 / 255);
    const double toHalf = LargestDifference(m.Reference, halfReference);
    std::printf("  reference against the half box's: largest difference %.2e (tolerance 1e-5)\n",
      std::min(toHalf, 9.99));
    Expect(toHalf <= 1e-5, (name + ": the reference draws the half box").c_str());
    CheckExactMapper(name, scene, halfReference);
  }
  {
    StabilityScene scene = Cube(property, 2);
    scene.ClippingPlanes = Planes({ { { { 0, 0, -1 }, { 0, 0, 1 } } } });
    vtkNew<vtkExactTetrahedraMapper> exact;
    vtkNew<vtkStochasticTetrahedraMapper> stochastic;
    stochastic->SetRepetitionCount(4);
    for (vtkTetrahedraVolumeMapper* mapper : { static_cast<vtkTetrahedraVolumeMapper*>(exact),
           static_cast<vtkTetrahedraVolumeMapper*>(stochastic) })
    {
      const EmptyFrame frame = RenderEmpty(scene, mapper);
      std::printf("control, a plane that keeps everything (%s): largest float value %.2f, %d "
                  "pixels off the background\n",
        mapper->GetClassName(), std::min(frame.Largest, 9.99), frame.PixelsOff);
      Expect(frame.Largest > 0.05 && frame.PixelsOff > 0,
        "control: the empty-frame check sees a volume that is drawn");
    }
  }
  const struct
  {
    const char* Name;
    std::vector<std::array<std::array<double, 3>, 2>> Planes;
  } empty[] = {
    { "clip: a plane touching the corner only", { { { { 1, 1, 1 }, { 1, 1, 1 } } } } },
    { "clip: two planes that do not meet",
      { { { { 0.6, 0, 0 }, { 1, 0, 0 } } }, { { { 0.4, 0, 0 }, { -1, 0, 0 } } } } },
    { "clip: a plane beyond the mesh", { { { { 0, 0, 2 }, { 0, 0, 1 } } } } },
  };
  for (const auto& c : empty)
  {
    StabilityScene scene = Cube(property, 2);
    scene.ClippingPlanes = Planes(c.Planes);
    const std::vector<float> reference = spt::test::ReferenceImage(scene);
    double largest = reference.empty() ? 1e300 : 0.0;
    for (float v : reference)
    {
      largest = std::isfinite(v) ? std::max(largest, double(std::abs(v))) : 1e300;
    }
    std::printf("%s: the reference's largest value %.2e\n", c.Name, std::min(largest, 9.99));
    Expect(largest == 0.0, (std::string(c.Name) + ": an empty reference image").c_str());
    std::vector<std::pair<std::string, vtkSmartPointer<vtkTetrahedraVolumeMapper>>> mappers;
    mappers.emplace_back("exact mapper", vtkSmartPointer<vtkExactTetrahedraMapper>::New());
    for (int e = 0; e < vtkStochasticTetrahedraMapper::NumberOfEstimators; ++e)
    {
      auto stochastic = vtkSmartPointer<vtkStochasticTetrahedraMapper>::Take(
        vtkStochasticTetrahedraMapper::New());
      stochastic->SetEstimator(e);
      stochastic->SetRepetitionCount(4);
      stochastic->SetSeed(1);
      mappers.emplace_back(vtkStochasticTetrahedraMapper::GetEstimatorName(e), stochastic);
    }
    for (const auto& entry : mappers)
    {
      const EmptyFrame frame = RenderEmpty(scene, entry.second);
      std::printf("  %-20s: largest float value %.2e, %d pixels off the background, %d errors, "
                  "%d warnings\n",
        entry.first.c_str(), std::min(frame.Largest, 9.99), frame.PixelsOff, frame.Errors,
        frame.Warnings);
      Expect(frame.Largest <= 1e-6 && frame.PixelsOff == 0 && frame.Errors == 0 &&
          frame.Warnings == 0,
        (std::string(c.Name) + ", " + entry.first +
          ": the background, an empty float image, no error, no warning")
          .c_str());
    }
  }
}
}

int TestStochasticStability(int argc, char* argv[])
{
  return spt::test::RunNamedCase(argc, argv, "TestStochasticStability",
    { { "stiff", Stiff }, { "thin-thick", ThinThick }, { "near-constant", NearConstant },
      { "transfer-functions", TransferFunctions }, { "shading", Shading },
      { "clipping", Clipping } },
    Expect);
}
