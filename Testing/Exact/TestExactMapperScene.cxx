// Regression baseline of vtkExactTetrahedraMapper on a scene file
// (vtkRegressionTestImage), and its float image against the exact reference:
//   TestExactMapperScene SCENE.json SIZE  (-D, -T, -V from the driver)
// Every pixel's premultiplied colour (plus what lies behind it) and
// coverage must agree with vtkStochasticReferenceRenderer's to 1e-4.
#include "../Cxx/sptStochasticRun.h"
#include "../Cxx/sptTestSupport.h"

#include "vtkCamera.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"
#include "vtkStochasticScene.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>

int TestExactMapperScene(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "ERROR: usage: TestExactMapperScene SCENE.json SIZE\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkStochasticScene> scene;
  if (!scene->ReadFile(argv[1]))
  {
    std::cerr << "ERROR: " << scene->GetErrorMessage() << "\n";
    return EXIT_FAILURE;
  }
  const int size = std::atoi(argv[2]);
  scene->SetSize(size, size);

  vtkNew<vtkRenderer> renderer;
  double background[3];
  scene->GetBackground(background);
  renderer->SetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  renderer->SetActiveCamera(camera);
  scene->AddSurfaceActors(renderer);
  vtkNew<vtkExactTetrahedraMapper> mapper;
  auto volume = vtkSmartPointer<vtkVolume>::Take(scene->GetNumberOfVolumes() > 1
      ? scene->NewMultiVolume(mapper)
      : scene->NewVolume(0, mapper));
  renderer->AddVolume(volume);

  vtkSmartPointer<vtkRenderWindow> window = spt::test::NewRenderWindow();
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  window->Render();

  // The float image against the reference, whose RGB has what lies behind
  // (the surfaces' colour or the background: the reference of the surfaces alone).
  spt::test::Expectations expect;
  const std::vector<float> exact = spt::test::RenderReference(scene, camera, size);
  const std::vector<float> behind =
    spt::test::RenderReference(scene, camera, size, spt::test::SurfacesOnly);
  vtkNew<vtkImageData> image;
  expect(mapper->GetLastImage(image), "an image after the first render");
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  double largest = 0.0, squares = 0.0;
  int covered = 0;
  if (rgba && exact.size() == static_cast<std::size_t>(4 * size * size) &&
    behind.size() == exact.size() &&
    rgba->GetNumberOfValues() == 4 * size * size)
  {
    const float* ours = rgba->GetPointer(0);
    for (int p = 0; p < size * size; ++p)
    {
      const double alpha = ours[4 * p + 3];
      covered += alpha > 1e-3;
      for (int c = 0; c < 4; ++c)
      {
        const double value = c < 3 ? ours[4 * p + c] + (1.0 - alpha) * behind[4 * p + c] : alpha;
        const double difference = std::abs(value - exact[4 * p + c]);
        largest = std::max(largest, difference);
        squares += difference * difference;
      }
    }
  }
  else
  {
    expect(false, "a float image of the window's size and the reference's");
  }
  const double rmse = std::sqrt(squares / (4.0 * size * size));
  std::cout << "exact mapper vs reference: largest difference " << largest << ", RMSE " << rmse
            << ", covered pixels " << covered << ", cells " << mapper->GetNumberOfCells()
            << ", host bytes per cell "
            << double(mapper->GetHostMemoryInBytes()) / std::max<vtkIdType>(1, mapper->GetNumberOfCells())
            << "\n";
  expect(covered > size * size / 20, "the volume to cover at least 5 % of the pixels");
  expect(largest < 1e-4, "every pixel within 1e-4 of the reference");

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::FAILED)
  {
    ++expect.Failures;
  }
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
