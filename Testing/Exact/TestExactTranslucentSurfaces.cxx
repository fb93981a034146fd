// vtkExactTetrahedraMapper with translucent actors (AddTranslucentActor) on a
// scene file with translucent surfaces, against the exact reference:
//   TestExactTranslucentSurfaces SCENE.json SIZE
// The scene's surfaces below opacity 1 go to the mapper, the opaque ones to
// the renderer. Every pixel's premultiplied colour (plus what lies behind it)
// and coverage must agree with vtkStochasticReferenceRenderer's to 1e-4; the
// same mapper without the actors (and with them hidden) must miss the
// reference by more than 2/255 somewhere (the check sees the surfaces). Also
// the API: counts, removal, PrintSelf.
#include "../Cxx/sptStochasticRun.h"
#include "../Cxx/sptTestSupport.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkExactTetrahedraMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStochasticScene.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace
{
/// Largest difference of the mapper's last image (over behind) from exact; -1 without an image.
double LargestDifference(vtkExactTetrahedraMapper* mapper, const std::vector<float>& exact,
  const std::vector<float>& behind, int size)
{
  vtkNew<vtkImageData> image;
  auto* rgba = mapper->GetLastImage(image)
    ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars())
    : nullptr;
  if (!rgba || rgba->GetNumberOfValues() != 4 * size * size ||
    exact.size() != static_cast<std::size_t>(4 * size * size) || behind.size() != exact.size())
  {
    return -1.0;
  }
  const float* ours = rgba->GetPointer(0);
  double largest = 0.0;
  for (int p = 0; p < size * size; ++p)
  {
    const double alpha = ours[4 * p + 3];
    for (int c = 0; c < 4; ++c)
    {
      const double value = c < 3 ? ours[4 * p + c] + (1.0 - alpha) * behind[4 * p + c] : alpha;
      largest = std::max(largest, std::abs(value - exact[4 * p + c]));
    }
  }
  return largest;
}
}

int TestExactTranslucentSurfaces(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "ERROR: usage: TestExactTranslucentSurfaces SCENE.json SIZE\n";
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
  spt::test::Expectations expect;

  vtkNew<vtkRenderer> renderer;
  double background[3];
  scene->GetBackground(background);
  renderer->SetBackground(background);
  vtkNew<vtkCamera> camera;
  scene->ConfigureCamera(camera);
  renderer->SetActiveCamera(camera);
  scene->AddSurfaceActors(renderer, vtkStochasticScene::OpaqueSurfaces);
  vtkNew<vtkExactTetrahedraMapper> mapper;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (int i = 0; i < scene->GetNumberOfSurfaces(); ++i)
  {
    if (scene->GetSurfaceOpacity(i) < 1.0)
    {
      actors.push_back(vtkSmartPointer<vtkActor>::Take(scene->NewSurfaceActor(i)));
      mapper->AddTranslucentActor(actors.back());
      mapper->AddTranslucentActor(actors.back()); // once only
    }
  }
  expect(!actors.empty(), "the scene to have translucent surfaces");
  expect(mapper->GetNumberOfTranslucentActors() == static_cast<int>(actors.size()),
    "each actor held once");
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

  const std::vector<float> exact = spt::test::RenderReference(scene, camera, size);
  const std::vector<float> behind =
    spt::test::RenderReference(scene, camera, size, spt::test::SurfacesOnly);
  const double with = LargestDifference(mapper, exact, behind, size);
  std::cout << "exact mapper with its translucent actors vs reference: largest difference "
            << with << "\n";
  expect(with >= 0.0 && with < 1e-4, "every pixel within 1e-4 of the reference");

  // The surfaces are seen: hidden, or removed, the image misses the reference.
  for (vtkActor* actor : actors)
  {
    actor->VisibilityOff();
  }
  window->Render();
  const double hidden = LargestDifference(mapper, exact, behind, size);
  for (vtkActor* actor : actors)
  {
    actor->VisibilityOn();
  }
  window->Render();
  const double shownAgain = LargestDifference(mapper, exact, behind, size);
  mapper->RemoveTranslucentActor(actors.front());
  mapper->RemoveAllTranslucentActors();
  expect(mapper->GetNumberOfTranslucentActors() == 0, "no actor after RemoveAllTranslucentActors");
  window->Render();
  const double without = LargestDifference(mapper, exact, behind, size);
  std::cout << "control: actors hidden " << hidden << ", shown again " << shownAgain
            << ", removed " << without << " (must exceed 2/255 = " << 2.0 / 255 << ")\n";
  expect(hidden > 2.0 / 255, "hidden actors: the image misses the reference by more than 2/255");
  expect(shownAgain >= 0.0 && shownAgain < 1e-4, "shown again: the reference again");
  expect(without > 2.0 / 255, "no actors: the image misses the reference by more than 2/255");
  std::ostringstream printed;
  mapper->Print(printed);
  expect(printed.str().find("TranslucentActors: 0") != std::string::npos,
    "PrintSelf names the translucent actors");
  return expect.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
