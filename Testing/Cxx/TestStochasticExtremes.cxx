// Extreme geometry, cameras and sizes (issue "Numerical stability on stiff
// and extreme cases, and bad input", cases 4-6):
//   TestStochasticExtremes CASE      (geometry | camera | scale)
// Asserted as in TestStochasticStability (finite ensemble, something shown,
// bias floor against the exact reference below tolerance), plus, where a
// closed form says two images are the same (a translated or scaled copy of a
// scene with the same seed), their RMSE. ctest -R Extremes -V prints the rows.
#include "sptStabilityScenes.h"

#include "vtkCellArray.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtk_glew.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace
{
using spt::test::Box;
using spt::test::Property;
using spt::test::StabilityScene;

spt::test::Expectations Expect;

void Check(const std::string& name, const spt::test::Measurement& m, double tolerance)
{
  spt::test::CheckMeasurement(Expect, name, m, tolerance);
}

/// Asserts that two mapper images (same seed) are the same picture.
void CheckSame(const std::string& name, const std::vector<float>& a, const std::vector<float>& b,
  double tolerance)
{
  const double rmse = spt::test::ColourRMSE(a, b);
  std::printf("| %-48s | RMSE to the untransformed image %.3g (tol %.3g) |\n", name.c_str(), rmse,
    tolerance);
  Expect(spt::test::AllFiniteInUnitRange(a) && spt::test::MaximumAlpha(a) > 0.05,
    (name + ": a finite, non-empty image").c_str());
  Expect(rmse <= tolerance, (name + ": the same image as untransformed").c_str());
}

vtkSmartPointer<vtkVolumeProperty> Medium(double unit)
{
  return Property({ { 0.0, 0.1 }, { 1.0, 0.7 } }, spt::test::ColourRamp, unit);
}

/// Scalar = x.
double AlongX(double x, double, double)
{
  return x;
}

/// grid with every point mapped by x -> scale * x + offset (in double).
vtkSmartPointer<vtkUnstructuredGrid> Moved(vtkUnstructuredGrid* grid, double scale, double offset)
{
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->DeepCopy(grid);
  vtkPoints* points = out->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    for (double& c : x)
    {
      c = scale * c + offset;
    }
    points->SetPoint(p, x);
  }
  return out;
}

/// The scene with its grids, camera and unit distance mapped by x -> scale x + offset.
StabilityScene MovedScene(const StabilityScene& scene, double scale, double offset)
{
  StabilityScene moved;
  for (std::size_t v = 0; v < scene.Grids.size(); ++v)
  {
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    property->DeepCopy(scene.Properties[v]);
    property->SetScalarOpacityUnitDistance(scene.Properties[v]->GetScalarOpacityUnitDistance() * scale);
    moved.Add(Moved(scene.Grids[v], scale, offset), property);
  }
  const double* p = scene.Camera->GetPosition();
  const double* f = scene.Camera->GetFocalPoint();
  moved.Camera = spt::test::Camera({ scale * p[0] + offset, scale * p[1] + offset,
                                     scale * p[2] + offset },
    { scale * f[0] + offset, scale * f[1] + offset, scale * f[2] + offset },
    scene.Camera->GetViewAngle());
  moved.Camera->SetParallelProjection(scene.Camera->GetParallelProjection());
  moved.Camera->SetParallelScale(scene.Camera->GetParallelScale() * scale);
  moved.Size = scene.Size;
  return moved;
}

// 4. Geometry.
void Geometry()
{
  spt::test::PrintMeasurementHeader();
  // Degenerate cells added to a cube: four coplanar nodes (a face's corners),
  // repeated nodes, and a copy of the cube with its own, coincident points;
  // the reference leaves zero-volume cells out by the same rule
  // (spt::TetrahedronHasVolume).
  {
    auto cube = Box({ 0, 1, 0, 1, 0, 1 }, AlongX, 2);
    const vtkIdType coplanar[4] = { 0, 1, 3, 4 };   // z = 0: (0,0), (.5,0), (0,.5), (.5,.5)
    const vtkIdType repeated[4] = { 5, 5, 13, 22 };
    const vtkIdType collinear[4] = { 0, 1, 2, 13 }; // three nodes on one edge
    cube->InsertNextCell(VTK_TETRA, 4, coplanar);
    cube->InsertNextCell(VTK_TETRA, 4, repeated);
    cube->InsertNextCell(VTK_TETRA, 4, collinear);
    StabilityScene scene;
    scene.Add(cube, Medium(0.5));
    scene.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
    Check("degenerate: zero-volume and repeated-node cells", spt::test::Measure(scene, 256),
      2.0 / 255);

    StabilityScene coincident;
    coincident.Add(spt::test::Append({ Box({ 0, 0.5, 0, 1, 0, 1 }, AlongX, 2),
                     Box({ 0.5, 1, 0, 1, 0, 1 }, AlongX, 2) }),
      Medium(0.5));
    coincident.Camera = scene.Camera;
    Check("coincident points (two halves, unmerged)", spt::test::Measure(coincident, 256),
      2.0 / 255);
  }
  // Inverted winding: every cell's first two nodes swapped (spx is so).
  {
    auto cube = Box({ 0, 1, 0, 1, 0, 1 }, AlongX, 2);
    auto inverted = vtkSmartPointer<vtkUnstructuredGrid>::New();
    inverted->SetPoints(cube->GetPoints());
    inverted->GetPointData()->ShallowCopy(cube->GetPointData());
    for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      cube->GetCellPoints(c, npts, ids);
      const vtkIdType swapped[4] = { ids[1], ids[0], ids[2], ids[3] };
      inverted->InsertNextCell(VTK_TETRA, 4, swapped);
    }
    StabilityScene scene;
    scene.Add(inverted, Medium(0.5));
    scene.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
    Check("inverted winding (every cell)", spt::test::Measure(scene, 256), 2.0 / 255);
  }
  // A sliver: a flat tetrahedron 1e-6 of its base high, of a medium that
  // gives it optical depth ~0.7 across.
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.3, 0.3, 1e-6 } };
    vtkNew<vtkDoubleArray> s;
    s->SetName("s");
    for (const auto& corner : corners)
    {
      points->InsertNextPoint(corner);
      s->InsertNextValue(corner[0]);
    }
    grid->SetPoints(points);
    grid->GetPointData()->AddArray(s);
    grid->GetPointData()->SetActiveScalars("s");
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    StabilityScene scene;
    scene.Add(grid, Property({ { 0.0, 0.75 }, { 1.0, 0.75 } }, spt::test::ColourRamp, 1e-6));
    scene.Camera = spt::test::Camera({ 0.4, 0.3, 2.0 }, { 0.35, 0.35, 0.0 });
    // One pixel at its rim, where it tapers to nothing, is beyond float's
    // resolution of its thickness (docs/stability.md).
    spt::test::CheckMeasurement(Expect, "sliver 1e-6 of its size thick",
      spt::test::Measure(scene, 256), 2.0 / 255, 1);
  }
  // Huge offsets, tiny and huge meshes: the same scene translated by 1e6
  // (cells 1e-2), or scaled by 1e-6 and 1e6 (unit distance scaled too), is
  // the same picture; with the same seed, the same image.
  {
    StabilityScene small;
    small.Add(Box({ 0, 0.04, 0, 0.04, 0, 0.04 }, [](double x, double, double) { return 25 * x; }, 4),
      Medium(0.02));
    small.Camera = spt::test::Camera({ 0.09, 0.07, 0.12 }, { 0.02, 0.02, 0.02 });
    const std::vector<float> home = spt::test::StochasticImage(small, 64, 1);
    CheckSame("offset 1e6, cells 1e-2",
      spt::test::StochasticImage(MovedScene(small, 1.0, 1e6), 64, 1), home, 2e-3);
    Check("offset 1e6, cells 1e-2 (against the reference)",
      spt::test::Measure(MovedScene(small, 1.0, 1e6), 256), 2.0 / 255);
    for (double scale : { 1e-6 / 0.04, 1e6 / 0.04 })
    {
      char name[96];
      std::snprintf(name, sizeof(name), "mesh bounds %.0e", 0.04 * scale);
      CheckSame(name, spt::test::StochasticImage(MovedScene(small, scale, 0.0), 64, 1), home, 2e-3);
    }
  }
}

/// A cube of 2^3 x 6 cells, scalar = x; the camera inside or around it.
StabilityScene CubeSeenFrom(const std::array<double, 3>& eye, const std::array<double, 3>& focal,
  double viewAngle = 30.0, double nearPlane = 0.0)
{
  StabilityScene scene;
  scene.Add(Box({ 0, 1, 0, 1, 0, 1 }, AlongX, 2), Medium(0.5));
  scene.Camera = spt::test::Camera(eye, focal, viewAngle);
  if (nearPlane > 0.0)
  {
    scene.ClippingRange[0] = nearPlane;
    scene.ClippingRange[1] = 20.0;
  }
  return scene;
}

// 5. Camera.
void Cameras()
{
  spt::test::PrintMeasurementHeader();
  // The cube's centre (0.5, 0.5, 0.5) is a mesh vertex; (0.5, 0.2, 0.3) lies
  // on the interior face x = 0.5; (0.5, 0.5, 1) on the boundary face z = 1.
  Check("camera exactly on a vertex (inside)",
    spt::test::Measure(CubeSeenFrom({ 0.5, 0.5, 0.5 }, { 1.5, 0.8, 0.7 }, 60.0, 1e-3), 256),
    2.0 / 255);
  Check("camera on an interior face",
    spt::test::Measure(CubeSeenFrom({ 0.5, 0.2, 0.3 }, { 0.9, 0.9, 0.9 }, 60.0, 1e-3), 256),
    2.0 / 255);
  Check("camera on a boundary face",
    spt::test::Measure(CubeSeenFrom({ 0.5, 0.5, 1.0 }, { 0.4, 0.45, 0.0 }, 60.0, 1e-3), 256),
    2.0 / 255);
  // The near plane through the middle of the cube: it cuts every cell there.
  Check("near plane cutting many cells",
    spt::test::Measure(CubeSeenFrom({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 }, 30.0, 3.4), 256),
    2.0 / 255);
  Check("view angle 1 degree",
    spt::test::Measure(CubeSeenFrom({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 }, 1.0), 256), 2.0 / 255);
  Check("view angle 150 degrees, close",
    spt::test::Measure(CubeSeenFrom({ 1.2, 1.1, 1.3 }, { 0.5, 0.5, 0.5 }, 150.0), 1024), 2.0 / 255);
  Check("grazing: the eye in the cells' diagonal planes",
    spt::test::Measure(CubeSeenFrom({ 3.0, 3.0, 3.0 }, { 0.5, 0.5, 0.5 }, 30.0), 256), 2.0 / 255);
  // Parallel projection of a mesh 1e6 across (parallel scale 7e5).
  StabilityScene parallel = CubeSeenFrom({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
  parallel.Camera->ParallelProjectionOn();
  parallel.Camera->SetParallelScale(0.7);
  Check("parallel projection, parallel scale 7e5",
    spt::test::Measure(MovedScene(parallel, 1e6, 0.0), 256), 2.0 / 255);
}

// 6. Scale: eight overlapping volumes; LR = 1 and 4096; a mesh in several
//    upload batches; a 4096 x 4096 image.
void Scale()
{
  spt::test::PrintMeasurementHeader();
  {
    StabilityScene eight;
    for (int v = 0; v < 8; ++v)
    {
      const double o = 0.08 * v;
      const double hue = v / 7.0;
      eight.Add(Box({ o, o + 1, o, o + 1, -o, 1 - o }, AlongX, 2),
        Property({ { 0.0, 0.05 }, { 1.0, 0.3 } },
          { { 0.0, hue, 0.3, 1.0 - hue }, { 1.0, 1.0 - hue, 0.8, hue } }, 1.0));
    }
    eight.Camera = spt::test::Camera({ 2.8, 2.3, 3.4 }, { 0.8, 0.8, 0.5 });
    Check("8 overlapping volumes", spt::test::Measure(eight, 256), 2.0 / 255);
  }
  StabilityScene cube = CubeSeenFrom({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
  {
    // LR = 1 with the plain estimator: one exact sample; each pixel is a
    // particle's colour or nothing, so the image's mean alpha is a sum of
    // Bernoulli variables: it must match the reference's within 4 standard
    // deviations.
    const std::vector<float> reference = spt::test::ReferenceImage(cube);
    const std::vector<float> once = spt::test::StochasticImage(cube, 1, 7,
      vtkStochasticTetrahedraMapper::Sampled,
      [](vtkStochasticTetrahedraMapper* mapper) { mapper->SetEstimatorToPlain(); });
    double expected = 0.0, variance = 0.0, observed = 0.0;
    bool binary = spt::test::AllFiniteInUnitRange(once);
    for (std::size_t p = 3; p < reference.size() && p < once.size(); p += 4)
    {
      expected += reference[p];
      variance += reference[p] * (1.0 - reference[p]);
      observed += once[p];
      binary &= once[p] == 0.0f || once[p] == 1.0f;
    }
    std::printf("| %-48s | covered %.0f, expected %.1f +- %.1f |\n", "LR = 1", observed, expected,
      std::sqrt(variance));
    Expect(binary, "LR = 1: every pixel a particle or nothing (alpha 0 or 1)");
    Expect(std::abs(observed - expected) <= 4.0 * std::sqrt(variance) + 1.0,
      "LR = 1: the covered pixels to match the reference's alpha sum within 4 sigma");
    // The analytic-coverage estimators at LR = 1: alpha is 1 - exp(-tau) of the
    // coverage pass, exact with no repetition at all, so every pixel's alpha
    // equals the reference's to float rounding (1e-4 allowed).
    for (int estimator : { vtkStochasticTetrahedraMapper::Coverage,
           vtkStochasticTetrahedraMapper::StratifiedCoverage })
    {
      const std::vector<float> exactAlpha = spt::test::StochasticImage(cube, 1, 7,
        vtkStochasticTetrahedraMapper::Sampled,
        [estimator](vtkStochasticTetrahedraMapper* mapper) { mapper->SetEstimator(estimator); });
      double largest = exactAlpha.size() == reference.size() ? 0.0 : 1.0;
      for (std::size_t p = 3; p < reference.size() && p < exactAlpha.size(); p += 4)
      {
        largest = std::max(largest, double(std::abs(exactAlpha[p] - reference[p])));
      }
      const std::string name = std::string("LR = 1, ") +
        vtkStochasticTetrahedraMapper::GetEstimatorName(estimator) + ": alpha vs reference";
      std::printf("| %-48s | largest difference %.2e (accepted 1e-4) |\n", name.c_str(), largest);
      Expect(spt::test::AllFiniteInUnitRange(exactAlpha) && largest <= 1e-4,
        "LR = 1: analytic coverage to give the reference's alpha in every pixel");
    }
  }
  {
    StabilityScene small = cube;
    small.Size = 16;
    const spt::test::Measurement m = spt::test::Measure(small, 4096);
    Check("LR = 4096 (16 x 16)", m, 1.0 / 255);
    // Nothing stalls: 16 times the repetitions must bring the noise down by
    // sqrt(16) = 4 (accepted: more than 3), as a float sum does and an 8-bit
    // one (stuck at 1/255 steps) would not.
    const spt::test::Measurement early = spt::test::Measure(small, 256);
    std::printf("| %-48s | noise %.5f at LR 256, %.5f at LR 4096: ratio %.2f (accepted > 3) |\n",
      "LR = 4096 against LR = 256", early.Noise, m.Noise, early.Noise / m.Noise);
    Expect(m.Noise > 0.0 && early.Noise > 3.0 * m.Noise,
      "LR = 4096: the noise to fall as 1/sqrt(LR) from LR = 256");
  }
  {
    // A mesh in several upload batches (MaximumCellsPerBatch = 50 for 384
    // cells: 8 texture buffers, 8 draws) is the same image, same seed, as in
    // one: the cells keep one numbering.
    StabilityScene fine = cube;
    fine.Grids[0] = Box({ 0, 1, 0, 1, 0, 1 }, AlongX, 4);
    int batches = 0;
    GLint texels = 0;
    auto inspect = [&](vtkStochasticTetrahedraMapper* mapper) {
      batches = vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper)->GetNumberOfCellBatches();
      glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    };
    const std::vector<float> whole = spt::test::StochasticImage(fine, 16, 4, 0, nullptr, inspect);
    std::printf("one batch: %d (this context's texture buffers hold %d cells)\n", batches,
      int(texels / 4));
    Expect(batches == 1, "one batch by default");
    const std::vector<float> split = spt::test::StochasticImage(fine, 16, 4, 0,
      [](vtkStochasticTetrahedraMapper* mapper) {
        vtkOpenGLStochasticTetrahedraMapper::SafeDownCast(mapper)->SetMaximumCellsPerBatch(50);
      },
      inspect);
    const double rmse = spt::test::ColourRMSE(whole, split);
    std::printf("| %-48s | %d batches, RMSE to one batch %.3g (tol 1e-6) |\n",
      "384 cells in batches of at most 50", batches, rmse);
    Expect(batches == 8, "384 cells in 8 batches of at most 50");
    Expect(rmse <= 1e-6 && spt::test::MaximumAlpha(split) > 0.05,
      "the batched mesh to render the same image");
  }
  {
    // 4096 x 4096, LR 2, the cube filling the view: the mean of each 64 x 64
    // block against the reference at 64 x 64 (the image is smooth there, so
    // a block's mean is its centre's value to second order).
    StabilityScene big = CubeSeenFrom({ 0.5, 0.5, 3.0 }, { 0.5, 0.5, 0.5 }, 20.0);
    big.Size = 64;
    const std::vector<float> reference = spt::test::ReferenceImage(big);
    big.Size = 4096;
    const std::vector<float> image = spt::test::StochasticImage(big, 2, 3);
    std::vector<float> blocks(64 * 64 * 4, 0.0f);
    for (int y = 0; y < 4096 && image.size() == 4096u * 4096u * 4u; ++y)
    {
      for (int x = 0; x < 4096; ++x)
      {
        for (int c = 0; c < 4; ++c)
        {
          blocks[4 * ((y / 64) * 64 + x / 64) + c] += image[4 * (std::size_t(y) * 4096 + x) + c] / 4096.0f;
        }
      }
    }
    const double rmse = spt::test::ColourRMSE(blocks, reference);
    std::printf("| %-48s | block means against the reference: RMSE %.4f (tol %.4f) |\n",
      "4096 x 4096 image, LR 2", rmse, 2.0 / 255);
    Expect(spt::test::AllFiniteInUnitRange(image), "4096 x 4096: a finite image");
    Expect(rmse <= 2.0 / 255, "4096 x 4096: block means to match the reference");
  }
}
}

int TestStochasticExtremes(int argc, char* argv[])
{
  return spt::test::RunNamedCase(argc, argv, "TestStochasticExtremes",
    { { "geometry", Geometry }, { "camera", Cameras }, { "scale", Scale } }, Expect);
}
