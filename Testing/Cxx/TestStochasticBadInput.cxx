// Bad input to the mapper, as a VTK user meets it (issue "Numerical
// stability on stiff and extreme cases, and bad input", "Bad input"): each
// case renders and checks the message the mapper gives (through an error
// observer, so the test sees exactly what a user's observer would), that
// nothing crashes, and that what can still be drawn is drawn right:
//  - an empty grid, a grid of points without cells, a missing array,
//    quadratic and polyhedral cells: an error naming the problem, no image;
//  - NaN and inf scalars: one warning with the count of cells left out (the
//    reference's count), however often it renders; the rest as the reference;
//  - integer, unsigned char and 64-bit scalars: the image of the same values
//    as doubles; 64-bit values 1e12 + [0, 10]: the same too (scalars are
//    uploaded relative to their range);
//  - all-constant scalars: as the reference;
//  - a property without a scalar opacity function: a warning that VTK's
//    default (opaque) is used, and an image;
//  - opacity nodes below 0 and above 1: a warning, and the image of the
//    clamped function.
#include "sptStabilityScenes.h"

#include "vtkCellArray.h"
#include "vtkIntArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>

namespace
{
using spt::test::Box;
using spt::test::Property;
using spt::test::StabilityScene;

spt::test::Expectations Expect;

/// How often text occurs in messages.
int Count(const std::string& messages, const std::string& text)
{
  int n = 0;
  for (std::size_t at = messages.find(text); at != std::string::npos;
       at = messages.find(text, at + text.size()))
  {
    ++n;
  }
  return n;
}

/// One mapper in its own window, its messages caught.
struct Observed
{
  vtkSmartPointer<vtkRenderWindow> Window = spt::test::NewRenderWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkStochasticTetrahedraMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkTest::ErrorObserver> Messages;

  Observed(vtkDataObject* input, vtkVolumeProperty* property)
  {
    this->Window->SetSize(32, 32);
    this->Window->AddRenderer(this->Renderer);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Messages);
    this->Mapper->AddObserver(vtkCommand::WarningEvent, this->Messages);
    this->Mapper->SetInputDataObject(input);
    this->Mapper->SetRepetitionCount(16);
    this->Mapper->SetSeed(5);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetActiveCamera(spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 }));
    this->Renderer->ResetCameraClippingRange(0, 1, 0, 1, 0, 1);
  }

  std::vector<float> Render()
  {
    this->Window->Render();
    vtkNew<vtkImageData> mean;
    if (!this->Mapper->GetLastImage(mean))
    {
      return {};
    }
    auto* rgba = vtkFloatArray::SafeDownCast(mean->GetPointData()->GetScalars());
    return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
  }
};

vtkSmartPointer<vtkVolumeProperty> Medium()
{
  return Property({ { 0.0, 0.1 }, { 1.0, 0.7 } }, spt::test::ColourRamp, 0.5);
}

/// An input the mapper must refuse with an error containing expected.
void Refused(const char* what, vtkDataObject* input, const std::string& expected)
{
  Observed view(input, Medium());
  const std::vector<float> image = view.Render();
  const std::string errors = view.Messages->GetErrorMessage();
  std::printf("%s: %s\n", what, errors.c_str());
  Expect(errors.find(expected) != std::string::npos,
    (std::string(what) + ": an error saying '" + expected + "'").c_str());
  Expect(view.Mapper->GetNumberOfDrawnCells() == 0, (std::string(what) + ": nothing drawn").c_str());
}

/// The cube with its "s" replaced by array (same values, another type).
vtkSmartPointer<vtkUnstructuredGrid> WithArray(vtkUnstructuredGrid* cube, vtkDataArray* array)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(cube);
  vtkNew<vtkPointData> data;
  grid->GetPointData()->ShallowCopy(data);
  array->SetName("s");
  grid->GetPointData()->SetScalars(array);
  return grid;
}
}

int TestStochasticBadInput(int, char*[])
{
  auto cube = Box({ 0, 1, 0, 1, 0, 1 }, [](double x, double, double) { return x; }, 2);

  // Refused, with a message.
  vtkNew<vtkUnstructuredGrid> empty;
  Refused("empty grid", empty, "the grid has no cells");
  auto pointsOnly = vtkSmartPointer<vtkUnstructuredGrid>::New();
  pointsOnly->SetPoints(cube->GetPoints());
  pointsOnly->GetPointData()->ShallowCopy(cube->GetPointData());
  Refused("points without cells", pointsOnly, "the grid has no cells");
  {
    Observed view(cube, Medium());
    view.Mapper->SelectInputScalarArray(0, "pressure", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    view.Render();
    const std::string errors = view.Messages->GetErrorMessage();
    std::printf("missing array: %s\n", errors.c_str());
    Expect(errors.find("no point array named 'pressure'; the grid has: 's' (point)") !=
        std::string::npos,
      "missing array: an error naming it and the arrays there are");
  }
  {
    auto quadratic = vtkSmartPointer<vtkUnstructuredGrid>::New();
    quadratic->DeepCopy(cube);
    const vtkIdType ids[10] = { 0, 1, 3, 9, 0, 1, 3, 9, 0, 1 };
    quadratic->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids);
    Refused("quadratic cells", quadratic, "unsupported cell type(s): vtkQuadraticTetra");

    auto polyhedral = vtkSmartPointer<vtkUnstructuredGrid>::New();
    polyhedral->DeepCopy(cube);
    // A tetrahedron as a polyhedron: four points, four triangular faces.
    const vtkIdType points[4] = { 0, 1, 3, 9 };
    const vtkIdType faces[16] = { 3, 0, 1, 3, 3, 0, 1, 9, 3, 0, 3, 9, 3, 1, 3, 9 };
    polyhedral->InsertNextCell(VTK_POLYHEDRON, 4, points, 4, faces);
    Refused("polyhedral cells", polyhedral, "unsupported cell type(s): vtkPolyhedron");
  }

  // NaN and inf: left out, one warning with the count.
  {
    auto poisoned = vtkSmartPointer<vtkUnstructuredGrid>::New();
    poisoned->DeepCopy(cube);
    auto* s = vtkDoubleArray::SafeDownCast(poisoned->GetPointData()->GetArray("s"));
    s->SetValue(13, std::nan(""));
    s->SetValue(0, std::numeric_limits<double>::infinity());
    StabilityScene scene;
    scene.Add(poisoned, Medium());
    scene.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
    spt::test::ApplyClippingRange(scene);
    vtkNew<vtkStochasticReferenceRenderer> reference;
    reference->AddVolume(poisoned, "s", vtkStochasticReferenceRenderer::PointData, 0, Medium(),
      nullptr);
    reference->SetCamera(scene.Camera);
    reference->SetSize(8, 8);
    reference->Update();
    const std::string count = std::to_string(reference->GetNumberOfSkippedCells());
    Observed view(poisoned, Medium());
    view.Render();
    view.Renderer->GetActiveCamera()->Azimuth(10);
    view.Render();
    view.Render();
    const std::string warnings = view.Messages->GetWarningMessage();
    std::printf("NaN and inf (%s cells, by the reference): %s\n", count.c_str(), warnings.c_str());
    Expect(reference->GetNumberOfSkippedCells() > 0 &&
        Count(warnings, count + " cells touch NaN or infinite scalars") == 1,
      "NaN/inf: exactly one warning, with the reference's count, over three renders");
    Expect(!view.Messages->GetError(), "NaN/inf: no error (the other cells are drawn)");
    spt::test::CheckMeasurement(Expect, "NaN/inf: the other cells", spt::test::Measure(scene, 256),
      2.0 / 255);
  }

  // Other scalar types: the same values give the same image.
  {
    auto tenths = Box({ 0, 1, 0, 1, 0, 1 }, [](double x, double, double) { return std::round(10 * x); }, 2);
    auto property = Property({ { 0.0, 0.1 }, { 10.0, 0.7 } },
      { { 0.0, 0.1, 0.2, 1.0 }, { 10.0, 1.0, 0.2, 0.1 } }, 0.5);
    Observed asDouble(tenths, property);
    const std::vector<float> expected = asDouble.Render();
    vtkDataArray* values = tenths->GetPointData()->GetArray("s");
    vtkNew<vtkIntArray> ints;
    vtkNew<vtkUnsignedCharArray> bytes;
    vtkNew<vtkTypeInt64Array> longs;
    for (vtkDataArray* array : { static_cast<vtkDataArray*>(ints), static_cast<vtkDataArray*>(bytes),
           static_cast<vtkDataArray*>(longs) })
    {
      array->DeepCopy(values);
      Observed typed(WithArray(tenths, array), property);
      const double rmse = spt::test::ColourRMSE(typed.Render(), expected);
      std::printf("%s scalars: RMSE to double %.3g\n", array->GetClassName(), rmse);
      Expect(rmse < 1e-6 && !typed.Messages->GetError(),
        (std::string(array->GetClassName()) + ": the image of the same values as double").c_str());
    }
    vtkNew<vtkTypeInt64Array> offset;
    offset->SetNumberOfTuples(values->GetNumberOfTuples());
    const vtkTypeInt64 base = 1000000000000LL;
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      offset->SetValue(i, base + static_cast<vtkTypeInt64>(values->GetTuple1(i)));
    }
    auto shifted = Property({ { base + 0.0, 0.1 }, { base + 10.0, 0.7 } },
      { { base + 0.0, 0.1, 0.2, 1.0 }, { base + 10.0, 1.0, 0.2, 0.1 } }, 0.5);
    Observed large(WithArray(tenths, offset), shifted);
    const double rmse = spt::test::ColourRMSE(large.Render(), expected);
    std::printf("64-bit scalars 1e12 + [0, 10]: RMSE to [0, 10] as double %.3g\n", rmse);
    Expect(rmse < 1e-3, "64-bit scalars 1e12 + [0, 10]: the image of [0, 10]");
  }

  // All-constant scalars: a zero range is still a medium.
  {
    StabilityScene constant;
    constant.Add(Box({ 0, 1, 0, 1, 0, 1 }, [](double, double, double) { return 0.5; }, 2), Medium());
    constant.Camera = spt::test::Camera({ 2.2, 1.7, 3.1 }, { 0.5, 0.5, 0.5 });
    spt::test::CheckMeasurement(Expect, "all-constant scalars", spt::test::Measure(constant, 256),
      2.0 / 255);
  }

  // No scalar opacity function: VTK's default, said so.
  {
    vtkNew<vtkVolumeProperty> bare;
    Observed view(cube, bare);
    const std::vector<float> image = view.Render();
    const std::string warnings = view.Messages->GetWarningMessage();
    std::printf("no transfer function: %s\n", warnings.c_str());
    Expect(warnings.find("no scalar opacity function") != std::string::npos,
      "no transfer function: a warning that VTK's default is used");
    Expect(spt::test::MaximumAlpha(image) > 0.5, "no transfer function: an image all the same");
  }

  // Opacity below 0 and above 1: clamped, said so.
  {
    auto beyond = Property({ { 0.0, -0.5 }, { 1.0, 1.5 } }, spt::test::ColourRamp, 0.5);
    auto clamped = Property({ { 0.0, 0.0 }, { 0.25, 0.0 }, { 0.75, 1.0 }, { 1.0, 1.0 } },
      spt::test::ColourRamp, 0.5);
    Observed out(cube, beyond), in(cube, clamped);
    const double rmse = spt::test::ColourRMSE(out.Render(), in.Render());
    const std::string warnings = out.Messages->GetWarningMessage();
    std::printf("opacity in [-0.5, 1.5]: %s; RMSE to the clamped function %.3g\n",
      warnings.c_str(), rmse);
    Expect(warnings.find("outside [0, 1]") != std::string::npos,
      "opacity outside [0, 1]: a warning that it is clamped");
    Expect(rmse < 1e-3, "opacity outside [0, 1]: the image of the clamped function");
  }
  return Expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
