// The random numbers of the mapper's own draw equal Module/sptRandom.h's, bit
// for bit: with RandomNumberMode on, every fragment of the particle pass
// writes (u, cell, repetition, 1) in place of its particle, at its own depth;
// four repetitions of a block of 48 tetrahedra are summed as usual and read
// back (GetLastImage, the mean), and each covered pixel must hold
// (u0 + u1 + u2 + u3) / 4 of the C++ numbers for its pixel, the cell the
// draw reports, repetitions 0 to 3 and the seed (high bit set: the uniform's
// int-to-uint conversion), summed in the same order in float: equal bits.
// For the plain estimator (fragmentUniform) and the stratified one
// (stratifiedUniform). The comparison can fail: the C++ numbers of the seed
// + 1 must differ on almost every pixel. And the mode is a define of its
// own: off, the shader's defines do not hold it.
#include "sptRandom.h"
#include "sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLStochasticTetrahedraMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 32;
constexpr int Height = 24;
constexpr int Repetitions = 4; // a power of two: the mean's 1/4 is exact
constexpr std::uint32_t Seed = 0x9E3779B9u;

std::uint32_t Bits(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// A 2 x 2 x 2 block of unit cubes, six tetrahedra each, tilted so that
/// many cells show; a point scalar that the opacity keeps visible.
vtkSmartPointer<vtkUnstructuredGrid> Block()
{
  const int n = 2;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("s");
  auto id = [n](int i, int j, int k) { return vtkIdType((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        points->InsertNextPoint(i + 0.3 * k, j + 0.2 * k, k);
        scalars->InsertNextValue(0.25 * (i + j + k));
      }
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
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

/// The C++ mean of the four repetitions' numbers, summed in the draw's order.
float ExpectedMean(bool stratified, std::uint32_t x, std::uint32_t y, std::uint32_t cell,
  std::uint32_t seed)
{
  float sum = 0.0f;
  for (std::uint32_t r = 0; r < std::uint32_t(Repetitions); ++r)
  {
    sum += stratified ? spt::stratifiedUniform(x, y, cell, r, seed)
                      : spt::fragmentUniform(x, y, cell, r, seed);
  }
  return sum * (1.0f / Repetitions);
}

int CheckEstimator(vtkRenderWindow* window, vtkOpenGLStochasticTetrahedraMapper* mapper,
  bool stratified)
{
  const char* name = stratified ? "stratified" : "plain";
  int failures = 0;
  stratified ? mapper->SetEstimatorToStratified() : mapper->SetEstimatorToPlain();
  mapper->RandomNumberModeOn();
  window->Render();
  const std::string defines = mapper->GetShaderDefines();
  if (defines.find("#define SPT_RANDOM_NUMBERS_OUT") == std::string::npos ||
    (defines.find("#define SPT_STRATIFIED") != std::string::npos) != stratified)
  {
    std::cerr << "ERROR: " << name << ": the defines do not ask for the numbers:\n" << defines;
    ++failures;
  }
  if (mapper->GetAccumulatedRepetitionCount() != Repetitions)
  {
    std::cerr << "ERROR: " << name << ": " << mapper->GetAccumulatedRepetitionCount()
              << " repetitions accumulated, expected " << Repetitions << "\n";
    return failures + 1;
  }
  vtkNew<vtkImageData> image;
  auto* rgba = mapper->GetLastImage(image)
    ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())
    : nullptr;
  if (!rgba || rgba->GetNumberOfTuples() != Width * Height)
  {
    std::cerr << "ERROR: " << name << ": no " << Width << " x " << Height << " image\n";
    return failures + 1;
  }
  int covered = 0, equal = 0, equalOtherSeed = 0, badWords = 0;
  std::set<std::uint32_t> cells;
  for (std::uint32_t y = 0; y < std::uint32_t(Height); ++y)
  {
    for (std::uint32_t x = 0; x < std::uint32_t(Width); ++x)
    {
      const float* p = rgba->GetPointer(4 * (y * Width + x));
      if (p[3] == 0.0f)
      {
        continue;
      }
      ++covered;
      // Every repetition drew the same front cell (the same depth each time).
      const float cell = p[1];
      if (p[3] != 1.0f || cell != std::floor(cell) || cell < 0.0f ||
        p[2] != 0.25f * (0 + 1 + 2 + 3))
      {
        ++badWords;
        continue;
      }
      cells.insert(std::uint32_t(cell));
      equal += Bits(p[0]) == Bits(ExpectedMean(stratified, x, y, std::uint32_t(cell), Seed));
      equalOtherSeed +=
        Bits(p[0]) == Bits(ExpectedMean(stratified, x, y, std::uint32_t(cell), Seed + 1));
    }
  }
  std::cout << name << ": " << covered << " covered pixels, " << cells.size()
            << " distinct cells in front; the mean of 4 numbers equal in bits to sptRandom.h's on "
            << equal << " of " << covered << " (with the seed + 1: " << equalOtherSeed
            << "); pixels with other cell or repetition words: " << badWords << "\n";
  if (covered < Width * Height / 3 || cells.size() < 8)
  {
    std::cerr << "ERROR: " << name << ": too few covered pixels or cells to test\n";
    ++failures;
  }
  if (badWords != 0 || equal != covered)
  {
    std::cerr << "ERROR: " << name << ": the draw's random numbers differ from sptRandom.h's\n";
    ++failures;
  }
  if (equalOtherSeed > covered / 100)
  {
    std::cerr << "ERROR: " << name << ": another seed's numbers agree too: the check is vacuous\n";
    ++failures;
  }
  return failures;
}
}

int TestMapperRandomNumbers(int, char*[])
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.5);
  opacity->AddPoint(2.0, 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(2.0, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);

  vtkNew<vtkOpenGLStochasticTetrahedraMapper> mapper;
  mapper->SetInputData(Block());
  mapper->SetSeed(Seed);
  mapper->SetRepetitionCount(Repetitions);
  mapper->SetMaximumRepetitionCount(Repetitions);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(1.4, 1.3, 10.0);
  camera->SetFocalPoint(1.3, 1.2, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(15.0);
  camera->SetClippingRange(1.0, 30.0);
  renderer->SetActiveCamera(camera);
  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  window->SetSize(Width, Height);
  window->AddRenderer(renderer);

  int failures = CheckEstimator(window, mapper, false);
  failures += CheckEstimator(window, mapper, true);

  // Off, the production shader: no such define.
  mapper->RandomNumberModeOff();
  window->Render();
  if (mapper->GetShaderDefines().find("SPT_RANDOM_NUMBERS_OUT") != std::string::npos)
  {
    std::cerr << "ERROR: the numbers' define stays on with RandomNumberMode off\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
