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
#include "sptStabilityScenes.h"

#include "vtkCellArray.h"
#include "vtkMath.h"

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
}

int TestStochasticStability(int argc, char* argv[])
{
  return spt::test::RunNamedCase(argc, argv, "TestStochasticStability",
    { { "stiff", Stiff }, { "thin-thick", ThinThick }, { "near-constant", NearConstant },
      { "transfer-functions", TransferFunctions } },
    Expect);
}
